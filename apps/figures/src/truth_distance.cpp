#include "tactex/figures/truth_distance.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "tactex/geometry/segment_distance.hpp"

namespace tactex::figures {

namespace {

// The nearest point of a triangle is the foot of the perpendicular on its plane when that
// foot lies inside the triangle, and otherwise on one of its edges.
double triangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d normal = (b - a).cross(c - a);
  const double normal2 = normal.squaredNorm();
  if (normal2 > 0.0) {
    const double height = normal.dot(p - a) / normal2;
    const Eigen::Vector3d foot = p - height * normal;
    const bool inside = (b - a).cross(foot - a).dot(normal) >= 0.0 &&
                        (c - b).cross(foot - b).dot(normal) >= 0.0 &&
                        (a - c).cross(foot - c).dot(normal) >= 0.0;
    if (inside) return std::abs(height) * std::sqrt(normal2);
  }
  return std::min({geometry::distanceToSegment(p, a, b), geometry::distanceToSegment(p, b, c),
                   geometry::distanceToSegment(p, c, a)});
}

struct BoundingSphere {
  Eigen::Vector3d centre;
  double radius = 0.0;
};

}  // namespace

Eigen::VectorXd distanceToMesh(const Eigen::Matrix3Xd& points, const Eigen::Matrix3Xd& vertices,
                               const Eigen::Matrix3Xi& faces) {
  if (vertices.cols() == 0) throw std::invalid_argument("distanceToMesh: no vertices");
  if (faces.cols() == 0) throw std::invalid_argument("distanceToMesh: no faces");
  if (faces.minCoeff() < 0 || faces.maxCoeff() >= vertices.cols()) {
    throw std::invalid_argument("distanceToMesh: a face index is outside 0.." +
                                std::to_string(vertices.cols() - 1));
  }
  std::vector<BoundingSphere> spheres(static_cast<std::size_t>(faces.cols()));
  for (Eigen::Index f = 0; f < faces.cols(); ++f) {
    BoundingSphere& sphere = spheres[static_cast<std::size_t>(f)];
    sphere.centre =
        (vertices.col(faces(0, f)) + vertices.col(faces(1, f)) + vertices.col(faces(2, f))) / 3.0;
    for (int k = 0; k < 3; ++k) {
      sphere.radius = std::max(sphere.radius, (vertices.col(faces(k, f)) - sphere.centre).norm());
    }
  }
  Eigen::VectorXd distances(points.cols());
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Eigen::Vector3d p = points.col(i);
    // Every vertex lies on the surface, so the nearest vertex bounds the answer from above and
    // lets whole triangles be skipped by their bounding spheres.
    double best = std::sqrt((vertices.colwise() - p).colwise().squaredNorm().minCoeff());
    for (Eigen::Index f = 0; f < faces.cols(); ++f) {
      const BoundingSphere& sphere = spheres[static_cast<std::size_t>(f)];
      if ((p - sphere.centre).norm() - sphere.radius >= best) continue;
      best = std::min(best, triangleDistance(p, vertices.col(faces(0, f)),
                                             vertices.col(faces(1, f)), vertices.col(faces(2, f))));
    }
    distances[i] = best;
  }
  return distances;
}

Eigen::VectorXd distanceToPoints(const Eigen::Matrix3Xd& points, const Eigen::Matrix3Xd& truth) {
  if (truth.cols() == 0) throw std::invalid_argument("distanceToPoints: no true points");
  Eigen::VectorXd distances(points.cols());
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    distances[i] = std::sqrt((truth.colwise() - points.col(i)).colwise().squaredNorm().minCoeff());
  }
  return distances;
}

}  // namespace tactex::figures
