#include "tactex/robot/polar_region.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "tactex/geometry/segment_distance.hpp"

namespace tactex::robot {
namespace {

constexpr double kTwoPi = 6.283185307179586;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

Eigen::Vector2d direction(double angle) {
  return {std::cos(angle), std::sin(angle)};
}

// The farthest s > 0 with s u on segment [a, b] (-1 when the ray misses it).
double rayExit(const Eigen::Vector2d& u, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d edge = b - a;
  const double denominator = cross(u, edge);
  if (std::abs(denominator) < 1e-300) return -1.0;
  const double t = cross(a, u) / denominator;
  if (t < 0.0 || t > 1.0) return -1.0;
  return cross(a, edge) / denominator;
}

Eigen::VectorXd validRadii(Eigen::VectorXd radii) {
  if (radii.size() < 3) {
    throw std::invalid_argument("polar region: " + std::to_string(radii.size()) +
                                " radii, expected at least 3");
  }
  for (Eigen::Index k = 0; k < radii.size(); ++k) {
    if (!std::isfinite(radii[k]) || radii[k] < 0.0) {
      throw std::invalid_argument("polar region: radius " + std::to_string(k) + " is " +
                                  std::to_string(radii[k]) + ", expected finite and >= 0");
    }
  }
  return radii;
}

}  // namespace

PolarRegion::PolarRegion(Eigen::VectorXd radii)
    : radii_(validRadii(std::move(radii))), step_(kTwoPi / static_cast<double>(radii_.size())) {
  vertices_.reserve(static_cast<std::size_t>(radii_.size()));
  for (Eigen::Index k = 0; k < radii_.size(); ++k)
    vertices_.emplace_back(radii_[k] * direction(step_ * static_cast<double>(k)));
}

const Eigen::Vector2d& PolarRegion::vertex(int k) const {
  const auto n = static_cast<int>(radii_.size());
  return vertices_[static_cast<std::size_t>(((k % n) + n) % n)];
}

double PolarRegion::radiusAlong(double angle) const {
  const int k = static_cast<int>(std::floor(angle / step_));
  const Eigen::Vector2d& a = vertex(k);
  const Eigen::Vector2d edge = vertex(k + 1) - a;
  const double denominator = cross(direction(angle), edge);
  if (std::abs(denominator) < 1e-300) return std::max(a.norm(), (a + edge).norm());
  return cross(a, edge) / denominator;
}

double PolarRegion::distanceTo(const Eigen::Vector2d& point) const {
  const double norm = point.norm();
  if (norm == 0.0) return 0.0;
  double angle = std::atan2(point.y(), point.x());
  if (angle < 0.0) angle += kTwoPi;
  const double boundary = radiusAlong(angle);
  if (norm <= boundary) return 0.0;
  // The boundary point on the point's own ray bounds the distance; a closer boundary point lies
  // within the angle whose sine is that bound over the point's radius.
  double nearest = norm - boundary;
  const double window = nearest >= norm ? M_PI : std::asin(nearest / norm);
  const int first = static_cast<int>(std::floor((angle - window) / step_)) - 1;
  const int last = static_cast<int>(std::ceil((angle + window) / step_)) + 1;
  const int span = std::min(last - first, static_cast<int>(radii_.size()));
  for (int j = first; j < first + span; ++j)
    nearest = std::min(nearest, geometry::distanceToSegment(point, vertex(j), vertex(j + 1)));
  return nearest;
}

Eigen::VectorXd PolarRegion::grown(double distance, int samples) const {
  if (!std::isfinite(distance) || distance < 0.0) {
    throw std::invalid_argument("polar region: grown by distance " + std::to_string(distance) +
                                " m, expected finite and >= 0");
  }
  if (samples < 3) {
    throw std::invalid_argument("polar region: grown at " + std::to_string(samples) +
                                " samples, expected at least 3");
  }
  const double ray_step = kTwoPi / samples;
  Eigen::VectorXd out(samples);
  for (int k = 0; k < samples; ++k)
    out[k] = radiusAlong(ray_step * k);
  // The grown region is the region and the capsule around every edge; a capsule's farthest
  // crossing of a ray lies on one of its end discs or one of its two sides. A capsule reaches
  // only the rays within the angle whose sine is the distance over its edge's nearest approach
  // to the centre, so each edge visits those rays alone.
  const double d2 = distance * distance;
  const double chord_floor = std::cos(0.5 * step_);
  const auto count = static_cast<int>(radii_.size());
  for (int j = 0; j < count; ++j) {
    const Eigen::Vector2d& a = vertex(j);
    const Eigen::Vector2d& b = vertex(j + 1);
    const double nearest = chord_floor * std::min(a.norm(), b.norm());
    const double reach = nearest > distance ? std::asin(distance / nearest) : M_PI;
    const int first = static_cast<int>(std::ceil((step_ * j - reach) / ray_step));
    const int last = static_cast<int>(std::floor((step_ * (j + 1) + reach) / ray_step));
    const Eigen::Vector2d edge = b - a;
    const double length = edge.norm();
    const Eigen::Vector2d side =
        length > 0.0 ? Eigen::Vector2d(distance / length * Eigen::Vector2d(edge.y(), -edge.x()))
                     : Eigen::Vector2d::Zero();
    const int span = std::min(last - first + 1, samples);
    for (int i = first; i < first + span; ++i) {
      const int k = ((i % samples) + samples) % samples;
      const Eigen::Vector2d u = direction(ray_step * k);
      double farthest = out[k];
      const double along = a.dot(u);
      const double off2 = a.squaredNorm() - along * along;
      if (off2 <= d2) farthest = std::max(farthest, along + std::sqrt(d2 - off2));
      if (length > 0.0) {
        farthest =
            std::max({farthest, rayExit(u, a + side, b + side), rayExit(u, a - side, b - side)});
      }
      out[k] = farthest;
    }
  }
  return out;
}

Eigen::VectorXd dilatePolarRegion(const Eigen::VectorXd& radii, double distance, int samples) {
  return PolarRegion(radii).grown(distance, samples);
}

}  // namespace tactex::robot
