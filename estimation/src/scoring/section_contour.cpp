#include "tactex/estimation/scoring/section_contour.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace tactex::estimation {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// A convex polygon of at most 5 corners: a triangle clipped by two parallel planes. Each
// corner carries its projected radius and angle bin (bin -1: not computed yet, for cuts).
struct SmallPolygon {
  Eigen::Vector3d corner[6];
  double radius[6];
  int bin[6];
  int count = 0;
};

// Keeps the part of `in` with sign * (z - plane) >= 0 (Sutherland-Hodgman, one plane).
SmallPolygon clipByPlane(const SmallPolygon& in, double plane, double sign) {
  SmallPolygon out;
  for (int i = 0; i < in.count; ++i) {
    const int j = (i + 1) % in.count;
    const Eigen::Vector3d& a = in.corner[i];
    const Eigen::Vector3d& b = in.corner[j];
    const double da = sign * (a.z() - plane);
    const double db = sign * (b.z() - plane);
    if (da >= 0.0) {
      out.corner[out.count] = a;
      out.radius[out.count] = in.radius[i];
      out.bin[out.count++] = in.bin[i];
    }
    if ((da > 0.0 && db < 0.0) || (da < 0.0 && db > 0.0)) {
      const double t = da / (da - db);
      Eigen::Vector3d cut = a + t * (b - a);
      cut.z() = plane;  // exactly on the plane, so both neighbouring slabs see it
      out.corner[out.count] = cut;
      out.bin[out.count++] = -1;
    }
  }
  return out;
}

}  // namespace

Eigen::Matrix2Xi uniqueEdges(const Eigen::Matrix3Xi& triangles) {
  std::vector<std::pair<int, int>> edges;
  edges.reserve(static_cast<std::size_t>(triangles.cols()) * 3);
  for (Eigen::Index f = 0; f < triangles.cols(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = triangles(k, f);
      const int b = triangles((k + 1) % 3, f);
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  Eigen::Matrix2Xi out(2, static_cast<Eigen::Index>(edges.size()));
  for (std::size_t e = 0; e < edges.size(); ++e) {
    out.col(static_cast<Eigen::Index>(e)) << edges[e].first, edges[e].second;
  }
  return out;
}

SectionContourer::SectionContourer(std::shared_ptr<const DirectionGrid> grid, int bins)
    : grid_(std::move(grid)), bins_(bins), bin_width_(kTwoPi / bins) {
  if (!grid_) throw std::invalid_argument("SectionContourer: no direction grid");
  if (bins < 16) {
    throw std::invalid_argument("SectionContourer: " + std::to_string(bins) +
                                " angle bins, expected >= 16");
  }
  edges_ = uniqueEdges(grid_->triangles());
  boundary_directions_.resize(2, bins_);
  for (int k = 0; k < bins_; ++k) {
    const double angle = (k + 0.5) * bin_width_;
    boundary_directions_.col(k) << std::cos(angle), std::sin(angle);
  }
}

int SectionContourer::binOf(double x, double y) const {
  int k = static_cast<int>(std::floor(std::atan2(y, x) / bin_width_ + 0.5)) % bins_;
  return k < 0 ? k + bins_ : k;
}

void SectionContourer::surfacePoints(const Eigen::Matrix3d& rotation,
                                     const Eigen::Ref<const Eigen::VectorXd>& radius,
                                     Eigen::Matrix3Xd& points) const {
  if (radius.size() != grid_->size()) {
    throw std::invalid_argument("SectionContourer: " + std::to_string(radius.size()) +
                                " radii for a grid of " + std::to_string(grid_->size()));
  }
  points.noalias() = rotation * grid_->directions() * radius.asDiagonal();
}

// Along a straight segment the radius is convex, so inside one bin it peaks where the segment
// enters or leaves the bin: at an endpoint or where it crosses a bin boundary ray.
void SectionContourer::addSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& q,
                                  double* row) const {
  addBinnedSegment(p, q, p.norm(), q.norm(), binOf(p.x(), p.y()), binOf(q.x(), q.y()), row);
}

void SectionContourer::addBinnedSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& q,
                                        double rp, double rq, int kp, int kq, double* row) const {
  row[kp] = std::max(row[kp], rp);
  row[kq] = std::max(row[kq], rq);
  const double area = cross2(p, q);
  // A segment on a line through the centre only has the endpoints' two angles.
  if (kp == kq || std::abs(area) <= 1e-12 * rp * rq) return;
  const bool counter_clockwise = area > 0.0;
  const Eigen::Vector2d& from = counter_clockwise ? p : q;
  const Eigen::Vector2d& to = counter_clockwise ? q : p;
  int bin = counter_clockwise ? kp : kq;
  int crossings = (counter_clockwise ? kq - kp : kp - kq) % bins_;
  if (crossings < 0) crossings += bins_;
  const Eigen::Vector2d along = to - from;
  const double longest = std::max(rp, rq);
  for (int i = 0; i < crossings; ++i) {
    // Line from + t * along meets the ray e at radius (from x to) / (e x along).
    const double denominator = cross2(boundary_directions_.col(bin), along);
    const double radius =
        denominator > 0.0 ? std::min(std::abs(area) / denominator, longest) : longest;
    const int next = bin + 1 == bins_ ? 0 : bin + 1;
    row[bin] = std::max(row[bin], radius);
    row[next] = std::max(row[next], radius);
    bin = next;
  }
}

void SectionContourer::outline(const Eigen::Matrix3Xd& points, Eigen::VectorXd& contour) const {
  contour.setZero(bins_);
  for (Eigen::Index e = 0; e < edges_.cols(); ++e) {
    addSegment(points.col(edges_(0, e)).head<2>(), points.col(edges_(1, e)).head<2>(),
               contour.data());
  }
}

// Pruning for sectionScores. A piece lies inside its triangle, whose projected radius peaks at
// a corner (the radius is convex), and covers only bins its triangle's edges sweep. So in
// slab s it offers nothing below hole_min(coverage) - max corner radius; when that is not
// below best[s], a score some vertex of the slab already achieves, the piece cannot change
// the slab's score (the vertices themselves are added to the contours).
struct SectionContourer::ScorePruning {
  int bins = 0;
  std::vector<double> hole_minimum;   // sparse table: level l holds min over 2^l bins from k
  std::vector<int> vertex_bin;        // the same for every sample (radii are positive)
  std::vector<double> vertex_rho;     // |xy| of each rotated direction
  std::vector<double> triangle_hole;  // per triangle: hole minimum over its bins
  std::vector<double> vertex_radius;  // of the current sample
  std::vector<double> best;           // per slab, of the current sample

  void build(const Eigen::VectorXd& hole_radii) {
    bins = static_cast<int>(hole_radii.size());
    int levels = 1;
    while ((1 << levels) <= bins)
      ++levels;
    hole_minimum.resize(static_cast<std::size_t>(levels) * bins);
    for (int k = 0; k < bins; ++k)
      hole_minimum[k] = hole_radii[k];
    for (int l = 1; l < levels; ++l) {
      const int half = 1 << (l - 1);
      for (int k = 0; k < bins; ++k) {
        hole_minimum[static_cast<std::size_t>(l) * bins + k] =
            std::min(hole_minimum[static_cast<std::size_t>(l - 1) * bins + k],
                     hole_minimum[static_cast<std::size_t>(l - 1) * bins + (k + half) % bins]);
      }
    }
  }
  // Minimum hole radius over `count` bins from `first` (cyclic), 1 <= count <= bins.
  [[nodiscard]] double holeMinimum(int first, int count) const {
    int level = 0;
    while ((2 << level) <= count)
      ++level;
    const double* row = hole_minimum.data() + static_cast<std::size_t>(level) * bins;
    return std::min(row[first], row[(first + count - (1 << level)) % bins]);
  }
  // Hole minimum over the bins segment p-q sweeps, one spare bin either side for rounding.
  [[nodiscard]] double holeMinimumAlong(const Eigen::Vector2d& p, const Eigen::Vector2d& q, int kp,
                                        int kq) const {
    const double area = cross2(p, q);
    if (std::abs(area) <= 1e-12 * p.norm() * q.norm()) return holeMinimum(0, bins);
    const int from = area > 0.0 ? kp : kq;
    int span = (area > 0.0 ? kq - kp : kp - kq) % bins;
    if (span < 0) span += bins;
    const int count = std::min(span + 3, bins);
    return holeMinimum((from - 1 + bins) % bins, count);
  }
};

void SectionContourer::sections(const Eigen::Matrix3Xd& points, double z0, double slab_width,
                                int slabs, Eigen::MatrixXd& contours) const {
  clippedContours(points, z0, slab_width, slabs, contours, nullptr);
}

void SectionContourer::sectionScores(const Eigen::Matrix3Xd& rotated_directions,
                                     const Eigen::MatrixXd& radius, double z0, double slab_width,
                                     int slabs, const Eigen::VectorXd& hole_radii,
                                     Eigen::MatrixXd& scores) const {
  const Eigen::Index n = grid_->size();
  if (hole_radii.size() != bins_ || rotated_directions.cols() != n || radius.rows() != n) {
    throw std::invalid_argument("SectionContourer: " + std::to_string(hole_radii.size()) +
                                " hole radii, " + std::to_string(rotated_directions.cols()) +
                                " directions and " + std::to_string(radius.rows()) +
                                " radii per sample, expected " + std::to_string(bins_) + ", " +
                                std::to_string(n) + " and " + std::to_string(n));
  }
  ScorePruning pruning;
  pruning.build(hole_radii);
  pruning.vertex_bin.resize(static_cast<std::size_t>(n));
  pruning.vertex_rho.resize(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    pruning.vertex_bin[i] = binOf(rotated_directions(0, i), rotated_directions(1, i));
    pruning.vertex_rho[i] = rotated_directions.col(i).head<2>().norm();
  }
  // Which bins a triangle's edges sweep does not depend on the radii either.
  const Eigen::Matrix3Xi& triangles = grid_->triangles();
  pruning.triangle_hole.resize(static_cast<std::size_t>(triangles.cols()));
  for (Eigen::Index f = 0; f < triangles.cols(); ++f) {
    double hole_low = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
      const int a = triangles(k, f);
      const int b = triangles((k + 1) % 3, f);
      hole_low = std::min(hole_low,
                          pruning.holeMinimumAlong(rotated_directions.col(a).head<2>(),
                                                   rotated_directions.col(b).head<2>(),
                                                   pruning.vertex_bin[a], pruning.vertex_bin[b]));
    }
    pruning.triangle_hole[f] = hole_low;
  }
  scores.resize(slabs, radius.cols());
  Eigen::Matrix3Xd points(3, n);
  Eigen::MatrixXd contours;
  for (Eigen::Index j = 0; j < radius.cols(); ++j) {
    for (Eigen::Index i = 0; i < n; ++i)
      points.col(i) = radius(i, j) * rotated_directions.col(i);
    clippedContours(points, z0, slab_width, slabs, contours, &pruning);
    for (int s = 0; s < slabs; ++s)
      scores(s, j) = (hole_radii - contours.col(s)).minCoeff();
  }
}

void SectionContourer::clippedContours(const Eigen::Matrix3Xd& points, double z0, double slab_width,
                                       int slabs, Eigen::MatrixXd& contours,
                                       ScorePruning* pruning_in) const {
  if (!(slab_width > 0.0) || slabs < 1) {
    throw std::invalid_argument("SectionContourer: slab width " + std::to_string(slab_width) +
                                " and " + std::to_string(slabs) + " slabs, expected > 0 and >= 1");
  }
  contours.setZero(bins_, slabs);
  // Every mesh vertex's radius and bin once, not once per triangle and segment using it
  // (with pruning, the bins come from the rotation alone). Local buffers otherwise keep this
  // const member safe to call from several threads.
  const Eigen::Index n = points.cols();
  std::vector<double> local_radius;
  std::vector<int> local_bin;
  std::vector<double>& vertex_radius = pruning_in ? pruning_in->vertex_radius : local_radius;
  std::vector<int>& vertex_bin = pruning_in ? pruning_in->vertex_bin : local_bin;
  vertex_radius.resize(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i)
    vertex_radius[static_cast<std::size_t>(i)] = points.col(i).head<2>().norm();
  if (!pruning_in) {
    vertex_bin.resize(static_cast<std::size_t>(n));
    for (Eigen::Index i = 0; i < n; ++i)
      vertex_bin[static_cast<std::size_t>(i)] = binOf(points(0, i), points(1, i));
  }
  // Closed slabs: s touches z range [low, high] when low <= top(s) and high >= bottom(s).
  const auto firstSlab = [&](double low) {
    return std::max(0, static_cast<int>(std::ceil((low - z0) / slab_width)) - 1);
  };
  const auto lastSlab = [&](double high) {
    return std::min(slabs - 1, static_cast<int>(std::floor((high - z0) / slab_width)));
  };
  if (pruning_in) {
    // The vertices raise their slabs' contours directly and give each slab a score it reaches.
    std::vector<double>& best = pruning_in->best;
    best.assign(static_cast<std::size_t>(slabs), std::numeric_limits<double>::infinity());
    const double* hole = pruning_in->hole_minimum.data();  // level 0: the radii themselves
    for (Eigen::Index i = 0; i < n; ++i) {
      const int k = vertex_bin[static_cast<std::size_t>(i)];
      const double r = vertex_radius[static_cast<std::size_t>(i)];
      for (int s = firstSlab(points(2, i)); s <= lastSlab(points(2, i)); ++s) {
        contours(k, s) = std::max(contours(k, s), r);
        best[static_cast<std::size_t>(s)] =
            std::min(best[static_cast<std::size_t>(s)], hole[k] - r);
      }
    }
  }
  const Eigen::Matrix3Xi& triangles = grid_->triangles();
  for (Eigen::Index f = 0; f < triangles.cols(); ++f) {
    SmallPolygon triangle;
    for (int k = 0; k < 3; ++k) {
      const int v = triangles(k, f);
      triangle.corner[k] = points.col(v);
      triangle.radius[k] = vertex_radius[static_cast<std::size_t>(v)];
      triangle.bin[k] = vertex_bin[static_cast<std::size_t>(v)];
    }
    triangle.count = 3;
    const double low =
        std::min({triangle.corner[0].z(), triangle.corner[1].z(), triangle.corner[2].z()});
    const double high =
        std::max({triangle.corner[0].z(), triangle.corner[1].z(), triangle.corner[2].z()});
    const int first = firstSlab(low);
    const int last = lastSlab(high);
    // The least any piece of this triangle can score, in any slab.
    const double floor_score =
        pruning_in ? pruning_in->triangle_hole[static_cast<std::size_t>(f)] -
                         std::max({triangle.radius[0], triangle.radius[1], triangle.radius[2]})
                   : -std::numeric_limits<double>::infinity();
    for (int s = first; s <= last; ++s) {
      if (pruning_in && floor_score >= pruning_in->best[static_cast<std::size_t>(s)]) continue;
      const double bottom = z0 + s * slab_width;
      const double top = bottom + slab_width;
      SmallPolygon piece = clipByPlane(clipByPlane(triangle, bottom, 1.0), top, -1.0);
      for (int i = 0; i < piece.count; ++i) {
        if (piece.bin[i] >= 0) continue;
        piece.radius[i] = piece.corner[i].head<2>().norm();
        piece.bin[i] = binOf(piece.corner[i].x(), piece.corner[i].y());
      }
      double* row = contours.col(s).data();
      for (int i = 0; i < piece.count; ++i) {
        const int j = (i + 1) % piece.count;
        addBinnedSegment(piece.corner[i].head<2>(), piece.corner[j].head<2>(), piece.radius[i],
                         piece.radius[j], piece.bin[i], piece.bin[j], row);
      }
    }
  }
}

}  // namespace tactex::estimation
