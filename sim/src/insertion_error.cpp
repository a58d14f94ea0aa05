#include "tactex/sim/insertion_error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "tactex/robot/polar_region.hpp"

namespace tactex::sim {

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

struct EdgeUse {
  int low;
  int high;
  int face;
};

// Unique edges, and for each the two faces that share it (-1, -1 when it has any other
// number of faces: such an edge is always treated as a silhouette).
void uniqueEdges(const Eigen::Matrix3Xi& faces, Eigen::Matrix2Xi& edges,
                 Eigen::Matrix2Xi& edge_faces) {
  std::vector<EdgeUse> uses;
  uses.reserve(static_cast<std::size_t>(faces.cols()) * 3);
  for (Eigen::Index f = 0; f < faces.cols(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = faces(k, f);
      const int b = faces((k + 1) % 3, f);
      if (a != b) uses.push_back({std::min(a, b), std::max(a, b), static_cast<int>(f)});
    }
  }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return x.low != y.low ? x.low < y.low : x.high < y.high;
  });
  std::vector<Eigen::Vector4i> unique;
  for (std::size_t first = 0; first < uses.size();) {
    std::size_t last = first + 1;
    while (last < uses.size() && uses[last].low == uses[first].low &&
           uses[last].high == uses[first].high) {
      ++last;
    }
    const bool two = last - first == 2;
    unique.emplace_back(uses[first].low, uses[first].high, two ? uses[first].face : -1,
                        two ? uses[first + 1].face : -1);
    first = last;
  }
  edges.resize(2, static_cast<Eigen::Index>(unique.size()));
  edge_faces.resize(2, static_cast<Eigen::Index>(unique.size()));
  for (std::size_t i = 0; i < unique.size(); ++i) {
    const auto e = static_cast<Eigen::Index>(i);
    edges.col(e) << unique[i][0], unique[i][1];
    edge_faces.col(e) << unique[i][2], unique[i][3];
  }
}

void requireOptions(const InsertionErrorOptions& options) {
  if (!(options.slab_width > 0.0) || !std::isfinite(options.slab_width)) {
    throw std::invalid_argument("insertion error: slab width " +
                                std::to_string(options.slab_width) + " m, expected > 0");
  }
}

}  // namespace

PolarProjector::PolarProjector(const geometry::TriangleMesh& mesh, int angle_bins)
    : bins_(angle_bins), bin_width_(kTwoPi / angle_bins) {
  if (angle_bins < 16) {
    throw std::invalid_argument("polar projector: " + std::to_string(angle_bins) +
                                " angle bins, expected at least 16");
  }
  // The silhouette shortcut needs a closed, consistently oriented surface.
  geometry::requireClosedManifold(mesh, "polar projector");
  vertices_ = mesh.vertices;
  faces_ = mesh.faces;
  uniqueEdges(faces_, edges_, edge_faces_);
  face_normals_.resize(3, faces_.cols());
  for (Eigen::Index f = 0; f < faces_.cols(); ++f) {
    const Eigen::Vector3d a = vertices_.col(faces_(0, f));
    face_normals_.col(f) = (vertices_.col(faces_(1, f)) - a).cross(vertices_.col(faces_(2, f)) - a);
  }
  facing_.resize(faces_.cols());
  boundary_directions_.resize(2, bins_);
  for (int j = 0; j < bins_; ++j) {
    const double angle = (j + 0.5) * bin_width_;
    boundary_directions_.col(j) << std::cos(angle), std::sin(angle);
  }
  rotated_.resize(3, vertices_.cols());
  vertex_radius_.resize(vertices_.cols());
  vertex_bin_.resize(vertices_.cols());
}

int PolarProjector::binOf(const Eigen::Vector2d& p) const {
  const double angle = std::atan2(p.y(), p.x());
  int k = static_cast<int>(std::floor(angle / bin_width_ + 0.5));
  k %= bins_;
  return k < 0 ? k + bins_ : k;
}

void PolarProjector::rotateVertices(const Eigen::Matrix3d& world_from_object) {
  rotated_.noalias() = world_from_object * vertices_;
  for (Eigen::Index v = 0; v < rotated_.cols(); ++v) {
    const Eigen::Vector2d p = rotated_.col(v).head<2>();
    vertex_radius_[v] = p.norm();
    vertex_bin_[v] = binOf(p);
  }
}

// Raises row[k] to the largest radius the segment p-q reaches inside bin k. Along a straight
// segment the radius is convex, so inside one bin it peaks where the segment enters or leaves
// the bin: at an endpoint or on a bin boundary ray.
void PolarProjector::rasterize(const Eigen::Vector2d& p, const Eigen::Vector2d& q,
                               double* row) const {
  rasterizeKnown(p, p.norm(), binOf(p), q, q.norm(), binOf(q), row);
}

void PolarProjector::rasterizeKnown(const Eigen::Vector2d& p, double rp, int kp,
                                    const Eigen::Vector2d& q, double rq, int kq,
                                    double* row) const {
  row[kp] = std::max(row[kp], rp);
  row[kq] = std::max(row[kq], rq);
  if (kp == kq) return;
  const double c = cross2(p, q);
  // Through (or numerically at) the origin: the segment lies on one line through the
  // centre and its radius peaks at the endpoints, already counted.
  if (std::abs(c) <= 1e-12 * rp * rq) return;
  // Sweep counter-clockwise from `from` to `to`.
  const bool ccw = c > 0.0;
  const Eigen::Vector2d direction = ccw ? Eigen::Vector2d(q - p) : Eigen::Vector2d(p - q);
  const int k_from = ccw ? kp : kq;
  const int k_to = ccw ? kq : kp;
  const double numerator = std::abs(c);
  const double r_cap = std::max(rp, rq);
  int crossings = k_to - k_from;
  if (crossings < 0) crossings += bins_;
  int j = k_from;
  for (int i = 0; i < crossings; ++i) {
    const double denominator = cross2(boundary_directions_.col(j), direction);
    const double r = denominator > numerator / r_cap ? numerator / denominator : r_cap;
    const int next = j + 1 == bins_ ? 0 : j + 1;
    row[j] = std::max(row[j], r);
    row[next] = std::max(row[next], r);
    j = next;
  }
}

void PolarProjector::rasterizeVertexEdge(int a, int b, double* row) const {
  rasterizeKnown(rotated_.col(a).head<2>(), vertex_radius_[a], vertex_bin_[a],
                 rotated_.col(b).head<2>(), vertex_radius_[b], vertex_bin_[b], row);
}

void PolarProjector::outline(const Eigen::Matrix3d& world_from_object, Eigen::VectorXd& outline) {
  // The projection of a closed mesh is bounded by its silhouette edges, those between a face
  // turned up and one turned down (or side-on). Inside every bin the outermost point of the
  // projection lies on that boundary, so the silhouette alone gives the exact outline, from a
  // small fraction of the edges.
  facing_.noalias() = (world_from_object.row(2) * face_normals_).transpose();
  rotated_.noalias() = world_from_object * vertices_;
  vertex_bin_.setConstant(-1);  // polar data computed on first use
  outline.setZero(bins_);
  double* row = outline.data();
  auto prepare = [&](int v) {
    if (vertex_bin_[v] >= 0) return;
    const Eigen::Vector2d p = rotated_.col(v).head<2>();
    vertex_radius_[v] = p.norm();
    vertex_bin_[v] = binOf(p);
  };
  for (Eigen::Index e = 0; e < edges_.cols(); ++e) {
    const int f1 = edge_faces_(0, e);
    const int f2 = edge_faces_(1, e);
    if (f1 >= 0 && facing_[f1] * facing_[f2] > 0.0) continue;
    const int a = edges_(0, e);
    const int b = edges_(1, e);
    prepare(a);
    prepare(b);
    if (vertex_bin_[a] == vertex_bin_[b]) {
      // Same bin: the segment stays inside it, so the endpoints are the whole story.
      const int k = vertex_bin_[a];
      row[k] = std::max(row[k], std::max(vertex_radius_[a], vertex_radius_[b]));
    } else {
      rasterizeVertexEdge(a, b, row);
    }
  }
}

double PolarProjector::sectionContours(const Eigen::Matrix3d& world_from_object, double slab_width,
                                       Eigen::MatrixXd& contours) {
  rotateVertices(world_from_object);
  const double z_min = rotated_.row(2).minCoeff();
  const double z_max = rotated_.row(2).maxCoeff();
  const int slabs = std::max(1, static_cast<int>(std::ceil((z_max - z_min) / slab_width - 1e-9)));
  // One column per slab keeps each slab's bins contiguous.
  contours.resize(bins_, slabs);
  contours.setZero();
  Eigen::MatrixXd& by_slab = contours;
  auto slabOf = [&](double z) {
    const int s = static_cast<int>(std::floor((z - z_min) / slab_width));
    return std::clamp(s, 0, slabs - 1);
  };
  auto pointAt = [&](int a, int b, double z) -> Eigen::Vector2d {
    const double za = rotated_(2, a);
    const double t = (z - za) / (rotated_(2, b) - za);
    return (rotated_.col(a).head<2>() + t * (rotated_.col(b) - rotated_.col(a)).head<2>());
  };
  // 1. Edge pieces: each silhouette edge split at the slab planes it crosses. As for the
  // outline, a slab part's projection is bounded by silhouette pieces and plane cuts only.
  facing_.noalias() = (world_from_object.row(2) * face_normals_).transpose();
  for (Eigen::Index e = 0; e < edges_.cols(); ++e) {
    const int f1 = edge_faces_(0, e);
    if (f1 >= 0 && facing_[f1] * facing_[edge_faces_(1, e)] > 0.0) continue;
    int a = edges_(0, e);
    int b = edges_(1, e);
    if (rotated_(2, a) > rotated_(2, b)) std::swap(a, b);
    const int s_low = slabOf(rotated_(2, a));
    const int s_high = slabOf(rotated_(2, b));
    if (s_low == s_high) {
      rasterizeVertexEdge(a, b, by_slab.col(s_low).data());
      continue;
    }
    Eigen::Vector2d start = rotated_.col(a).head<2>();
    int piece_slab = s_low;
    for (int s = s_low + 1; s <= s_high; ++s) {
      const double plane = z_min + s * slab_width;
      const Eigen::Vector2d cut = pointAt(a, b, plane);
      rasterize(start, cut, by_slab.col(piece_slab).data());
      start = cut;
      piece_slab = s;
    }
    rasterize(start, rotated_.col(b).head<2>(), by_slab.col(s_high).data());
  }
  // 2. Cap boundaries: where a slab plane cuts a triangle, the cut belongs to both slabs.
  for (Eigen::Index f = 0; f < faces_.cols(); ++f) {
    const int v[3] = {faces_(0, f), faces_(1, f), faces_(2, f)};
    const double z[3] = {rotated_(2, v[0]), rotated_(2, v[1]), rotated_(2, v[2])};
    const double lo = std::min({z[0], z[1], z[2]});
    const double hi = std::max({z[0], z[1], z[2]});
    for (int s = slabOf(lo) + 1; s < slabs && z_min + s * slab_width < hi; ++s) {
      const double plane = z_min + s * slab_width;
      if (plane <= lo) continue;
      Eigen::Vector2d ends[2];
      int found = 0;
      for (int k = 0; k < 3 && found < 2; ++k) {
        const int a = v[k];
        const int b = v[(k + 1) % 3];
        const double da = z[k] - plane;
        const double db = z[(k + 1) % 3] - plane;
        if (da == 0.0) {
          ends[found++] = rotated_.col(a).head<2>();
        } else if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
          ends[found++] = pointAt(a, b, plane);
        }
      }
      if (found < 2) continue;
      rasterize(ends[0], ends[1], by_slab.col(s - 1).data());
      rasterize(ends[0], ends[1], by_slab.col(s).data());
    }
  }
  return z_min;
}

double shiftedContourScore(const Eigen::VectorXd& hole, const Eigen::VectorXd& contour, int shift,
                           double give_up_below) {
  const Eigen::Index n = hole.size();
  if (contour.size() != n) {
    throw std::invalid_argument("contour score: " + std::to_string(contour.size()) +
                                " contour bins against " + std::to_string(n) + " hole bins");
  }
  Eigen::Index s = shift % n;
  if (s < 0) s += n;
  double score = std::numeric_limits<double>::infinity();
  // Two straight runs instead of a modulo per bin: k in [s, n) reads contour[k - s], then
  // k in [0, s) reads contour[k - s + n].
  for (Eigen::Index k = s; k < n; ++k) {
    score = std::min(score, hole[k] - contour[k - s]);
    if (score <= give_up_below) return score;
  }
  for (Eigen::Index k = 0; k < s; ++k) {
    score = std::min(score, hole[k] - contour[k - s + n]);
    if (score <= give_up_below) return score;
  }
  return score;
}

double outlinePenetration(const robot::PolarRegion& hole_region, const Eigen::VectorXd& outline) {
  const Eigen::VectorXd& hole = hole_region.radii();
  const Eigen::Index n = hole.size();
  if (outline.size() != n) {
    throw std::invalid_argument("outline penetration: " + std::to_string(outline.size()) +
                                " outline bins against " + std::to_string(n) + " hole bins");
  }
  const double half_bin = M_PI / static_cast<double>(n);
  // No chord between neighbouring samples comes closer to the centre than this share of them,
  // so a bin's radius beyond it bounds the distance of its points from the hole. The bins are
  // visited from the largest bound down, and the search stops where no bound can beat the
  // deepest point found: a jammed orientation has hundreds of bins outside, few that matter.
  const double chord_floor = std::cos(2.0 * half_bin);
  std::vector<std::pair<double, Eigen::Index>> outside;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double inside =
        chord_floor * std::min({hole[(k + n - 1) % n], hole[k], hole[(k + 1) % n]});
    if (outline[k] > inside) outside.emplace_back(outline[k] - inside, k);
  }
  std::sort(outside.begin(), outside.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  double deepest = 0.0;
  for (const auto& [bound, k] : outside) {
    if (bound <= deepest) break;
    // The bin's outermost point lies somewhere in its interval: both ends bound it.
    const double radius = outline[k];
    const double centre = 2.0 * half_bin * static_cast<double>(k);
    for (const double angle : {centre - half_bin, centre + half_bin}) {
      const Eigen::Vector2d point(radius * std::cos(angle), radius * std::sin(angle));
      deepest = std::max(deepest, hole_region.distanceTo(point));
    }
  }
  return deepest;
}

InsertionErrorEvaluator::InsertionErrorEvaluator(const geometry::TriangleMesh& mesh,
                                                 const robot::HoleContour& hole,
                                                 InsertionErrorOptions options)
    : options_((requireOptions(options), options)),
      projector_(mesh, options.angle_bins),
      hole_region_(hole.resampleUniform(options.angle_bins)) {}

InsertionResult InsertionErrorEvaluator::evaluate(const Eigen::Matrix3d& world_from_object) {
  InsertionResult result;
  result.z_min = projector_.sectionContours(world_from_object, options_.slab_width, contours_);
  result.section_scores =
      -(contours_.colwise() - hole_region_.radii()).colwise().maxCoeff().transpose();
  result.orientation_score = result.section_scores.minCoeff();
  outline_ = contours_.rowwise().maxCoeff();
  result.insertion_error = outlinePenetration(hole_region_, outline_);
  return result;
}

double InsertionErrorEvaluator::orientationScore(const Eigen::Matrix3d& world_from_object) {
  projector_.outline(world_from_object, outline_);
  return (hole_region_.radii() - outline_).minCoeff();
}

double InsertionErrorEvaluator::insertionError(const Eigen::Matrix3d& world_from_object) {
  projector_.outline(world_from_object, outline_);
  return outlinePenetration(hole_region_, outline_);
}

}  // namespace tactex::sim
