// A slow, independent tactile reference: every pixel ray against every triangle, inside/outside
// by crossing parity (the fast renderer uses face orientation and an OBB-tree cull instead).
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "tactex/geometry/triangle_mesh.hpp"
#include "tactex/robot/gripper_model.hpp"

namespace tactex::sim::test {

// Ray parameters (any sign) where the line origin + s * direction crosses the mesh.
inline std::vector<double> lineCrossings(const geometry::TriangleMesh& mesh,
                                         const Eigen::Vector3d& origin,
                                         const Eigen::Vector3d& direction) {
  std::vector<double> crossings;
  for (int f = 0; f < mesh.faceCount(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f));
    const Eigen::Vector3d b = mesh.vertices.col(mesh.faces(1, f));
    const Eigen::Vector3d c = mesh.vertices.col(mesh.faces(2, f));
    const Eigen::Vector3d normal = (b - a).cross(c - a);
    const double along = normal.dot(direction);
    if (std::abs(along) < 1e-300) continue;
    const double s = normal.dot(a - origin) / along;
    const Eigen::Vector3d p = origin + s * direction;
    // Inside the triangle when p is on the inner side of all three edges.
    const bool inside = normal.dot((b - a).cross(p - a)) >= 0.0 &&
                        normal.dot((c - b).cross(p - b)) >= 0.0 &&
                        normal.dot((a - c).cross(p - c)) >= 0.0;
    if (inside) crossings.push_back(s);
  }
  return crossings;
}

// Noise-free depth map (rows x cols, row-major) of `mesh` seen by a roller.
inline std::vector<double> referenceDepths(const robot::GripperModel& model,
                                           const geometry::TriangleMesh& mesh,
                                           const Eigen::Isometry3d& roller_from_object) {
  const geometry::TriangleMesh posed = mesh.transformed(roller_from_object);
  const double r = model.roller_radius;
  const double t = model.sensor.gel_thickness;
  std::vector<double> depths(model.sensor.pixelCount(), 0.0);
  for (int row = 0; row < model.sensor.rows; ++row) {
    for (int col = 0; col < model.sensor.cols; ++col) {
      const Eigen::Vector3d origin(0.0, model.sensor.axialPosition(col), 0.0);
      const Eigen::Vector3d ray = model.pixelRay(row);
      int beyond_core = 0;
      double nearest = INFINITY;
      for (double s : lineCrossings(posed, origin, ray)) {
        if (s < r - t) continue;
        ++beyond_core;
        nearest = std::min(nearest, s);
      }
      double depth = 0.0;
      if (beyond_core % 2 == 1) {
        depth = t;  // an odd number of crossings beyond the core point: it is inside
      } else if (nearest < r) {
        depth = r - nearest;
      }
      depths[row * model.sensor.cols + col] = depth;
    }
  }
  return depths;
}

}  // namespace tactex::sim::test
