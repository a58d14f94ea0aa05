// The contact half-separation d of the rolling kinematics (object rotation = roll angle x r / d),
// predicted from the object's predicted surface before the rollers reach it: the reorientation
// planner and the velocity controller take it from here instead of from the simulator.
#pragma once

#include <Eigen/Geometry>

#include "tactex/geometry/triangle_mesh.hpp"

namespace tactex::control {

// Half the extent along the grasp axis (hand x) of `object_mesh` (object frame, e.g. the
// belief's mean surface) placed by `hand_from_object`: the rollers close on its two extreme
// points. Throws std::invalid_argument for an empty or non-finite mesh.
[[nodiscard]] double predictedHalfSeparation(const geometry::TriangleMesh& object_mesh,
                                             const Eigen::Isometry3d& hand_from_object);

}  // namespace tactex::control
