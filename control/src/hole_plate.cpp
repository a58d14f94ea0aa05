#include "tactex/control/hole_plate.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace tactex::control {
namespace {

// Where the ray from the centre at angle theta leaves the rectangle of half-extents `half`.
Eigen::Vector2d rectangleExit(double theta, const Eigen::Vector2d& half) {
  const Eigen::Vector2d direction(std::cos(theta), std::sin(theta));
  const double tx = std::abs(direction.x()) > 1e-12 ? half.x() / std::abs(direction.x()) : 1e12;
  const double ty = std::abs(direction.y()) > 1e-12 ? half.y() / std::abs(direction.y()) : 1e12;
  return std::min(tx, ty) * direction;
}

}  // namespace

void HolePlate::validate() const {
  if (!(thickness > 0.0) || !std::isfinite(thickness)) {
    std::ostringstream message;
    message << "hole plate: thickness " << thickness << " m, expected > 0";
    throw std::invalid_argument(message.str());
  }
  if (!(size.x() > 0.0) || !(size.y() > 0.0) || !size.allFinite()) {
    throw std::invalid_argument("hole plate: size must be positive in x and y");
  }
  const Eigen::Vector2d half = 0.5 * size;
  for (int i = 0; i < hole.size(); ++i) {
    if (hole.radius()[i] >= 0.999 * rectangleExit(hole.theta()[i], half).norm()) {
      std::ostringstream message;
      message << "hole plate: hole sample " << i << " (radius " << hole.radius()[i]
              << " m) reaches the plate's edge";
      throw std::invalid_argument(message.str());
    }
  }
}

geometry::TriangleMesh holePlateMesh(const HolePlate& plate, double dilation) {
  plate.validate();
  const int n = plate.hole.size();
  const Eigen::Vector2d half = 0.5 * plate.size;
  // Vertex layout per sample i: inner top, outer top, inner bottom, outer bottom. The outer
  // outline cuts the rectangle's corners between samples, which only trims plate far from
  // the hole.
  std::vector<double> angles;
  std::vector<double> radii;
  for (int i = 0; i < n; ++i) {
    angles.push_back(plate.hole.theta()[i]);
    radii.push_back(plate.hole.radius()[i] + dilation);
  }
  geometry::TriangleMesh mesh;
  mesh.vertices.resize(3, 4 * n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d inner =
        radii[i] * Eigen::Vector2d(std::cos(angles[i]), std::sin(angles[i]));
    const Eigen::Vector2d outer = rectangleExit(angles[i], half);
    if (radii[i] >= outer.norm()) {
      throw std::invalid_argument("hole plate: the dilated hole reaches the plate's edge");
    }
    mesh.vertices.col(4 * i + 0) << inner, 0.0;
    mesh.vertices.col(4 * i + 1) << outer, 0.0;
    mesh.vertices.col(4 * i + 2) << inner, -plate.thickness;
    mesh.vertices.col(4 * i + 3) << outer, -plate.thickness;
  }
  std::vector<Eigen::Vector3i> faces;
  for (int i = 0; i < n; ++i) {
    const int a = 4 * i;
    const int b = 4 * ((i + 1) % n);
    // Top (+z outward), bottom (-z), hole wall (facing the axis), outer wall.
    faces.emplace_back(a + 0, a + 1, b + 1);
    faces.emplace_back(a + 0, b + 1, b + 0);
    faces.emplace_back(a + 2, b + 3, a + 3);
    faces.emplace_back(a + 2, b + 2, b + 3);
    faces.emplace_back(a + 0, b + 0, b + 2);
    faces.emplace_back(a + 0, b + 2, a + 2);
    faces.emplace_back(a + 1, a + 3, b + 3);
    faces.emplace_back(a + 1, b + 3, b + 1);
  }
  mesh.faces.resize(3, static_cast<int>(faces.size()));
  for (std::size_t f = 0; f < faces.size(); ++f)
    mesh.faces.col(static_cast<int>(f)) = faces[f];
  return mesh;
}

}  // namespace tactex::control
