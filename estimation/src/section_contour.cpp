#include "tactex/estimation/section_contour.hpp"

#include <algorithm>
#include <cmath>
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

// A convex polygon of at most 5 corners: a triangle clipped by two parallel planes.
struct SmallPolygon {
  Eigen::Vector3d corner[6];
  int count = 0;
};

// Keeps the part of `in` with sign * (z - plane) >= 0 (Sutherland-Hodgman, one plane).
SmallPolygon clipByPlane(const SmallPolygon& in, double plane, double sign) {
  SmallPolygon out;
  for (int i = 0; i < in.count; ++i) {
    const Eigen::Vector3d& a = in.corner[i];
    const Eigen::Vector3d& b = in.corner[(i + 1) % in.count];
    const double da = sign * (a.z() - plane);
    const double db = sign * (b.z() - plane);
    if (da >= 0.0) out.corner[out.count++] = a;
    if ((da > 0.0 && db < 0.0) || (da < 0.0 && db > 0.0)) {
      const double t = da / (da - db);
      Eigen::Vector3d cut = a + t * (b - a);
      cut.z() = plane;  // exactly on the plane, so both neighbouring slabs see it
      out.corner[out.count++] = cut;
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
  const double rp = p.norm();
  const double rq = q.norm();
  const int kp = binOf(p.x(), p.y());
  const int kq = binOf(q.x(), q.y());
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

void SectionContourer::sections(const Eigen::Matrix3Xd& points, double z0, double slab_width,
                                int slabs, Eigen::MatrixXd& contours) const {
  if (!(slab_width > 0.0) || slabs < 1) {
    throw std::invalid_argument("SectionContourer: slab width " + std::to_string(slab_width) +
                                " and " + std::to_string(slabs) + " slabs, expected > 0 and >= 1");
  }
  contours.setZero(bins_, slabs);
  const Eigen::Matrix3Xi& triangles = grid_->triangles();
  for (Eigen::Index f = 0; f < triangles.cols(); ++f) {
    SmallPolygon triangle;
    for (int k = 0; k < 3; ++k)
      triangle.corner[k] = points.col(triangles(k, f));
    triangle.count = 3;
    const double low =
        std::min({triangle.corner[0].z(), triangle.corner[1].z(), triangle.corner[2].z()});
    const double high =
        std::max({triangle.corner[0].z(), triangle.corner[1].z(), triangle.corner[2].z()});
    // Closed slabs: s touches the triangle when low <= top(s) and high >= bottom(s).
    const int first = std::max(0, static_cast<int>(std::ceil((low - z0) / slab_width)) - 1);
    const int last = std::min(slabs - 1, static_cast<int>(std::floor((high - z0) / slab_width)));
    for (int s = first; s <= last; ++s) {
      const double bottom = z0 + s * slab_width;
      const double top = bottom + slab_width;
      const SmallPolygon piece = clipByPlane(clipByPlane(triangle, bottom, 1.0), top, -1.0);
      double* row = contours.col(s).data();
      for (int i = 0; i < piece.count; ++i) {
        addSegment(piece.corner[i].head<2>(), piece.corner[(i + 1) % piece.count].head<2>(), row);
      }
    }
  }
}

}  // namespace tactex::estimation
