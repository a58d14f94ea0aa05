// The hole plate as geometry: where it is, how thick, the hole's contour, and a triangle mesh
// of the plate around the hole for collision checks.
//
// Plate frame P (world <- P is `pose`): origin at the hole's centre on the top face, z along
// the plate normal (up), so insertion moves along -z; the plate occupies -thickness <= z <= 0.
#pragma once

#include <Eigen/Geometry>

#include "tactex/geometry/triangle_mesh.hpp"
#include "tactex/robot/hole_contour.hpp"

namespace tactex::control {

struct HolePlate {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // world <- plate
  double thickness = 0.01;                                 // m
  Eigen::Vector2d size{0.16, 0.16};                        // m, outer extent in x and y
  robot::HoleContour hole = robot::HoleContour::circle(0.02);

  // Throws std::invalid_argument when the thickness or size is not positive or the hole
  // reaches the plate's edge.
  void validate() const;
};

// The plate's surface in the plate frame, with the hole dilated radially by `dilation` (m):
// radial strips from each contour sample to the outer rectangle on the top and bottom faces,
// the hole's wall and the outer walls.
[[nodiscard]] geometry::TriangleMesh holePlateMesh(const HolePlate& plate, double dilation = 0.0);

}  // namespace tactex::control
