// Distance from a point to a line segment, in the plane or in space.
#pragma once

#include <Eigen/Core>
#include <algorithm>

namespace tactex::geometry {

// |p - q| for the point q of segment [a, b] nearest to p; a degenerate segment is its end a.
template <typename Vector>
[[nodiscard]] double distanceToSegment(const Vector& p, const Vector& a, const Vector& b) {
  const Vector edge = b - a;
  const double length2 = edge.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(edge) / length2, 0.0, 1.0) : 0.0;
  return (a + t * edge - p).norm();
}

}  // namespace tactex::geometry
