// The contact half-separation d of the rolling kinematics (object rotation = roll angle x r / d),
// predicted from the object's predicted surface before the rollers reach it, or measured from
// the tactile maps while the rollers hold it: the reorientation planner, the plan execution
// and the velocity controller take it from here instead of from the simulator.
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "tactex/geometry/triangle_mesh.hpp"
#include "tactex/robot/gripper_model.hpp"
#include "tactex/robot/sensor_frame.hpp"

namespace tactex::control {

// Half the extent along the grasp axis (hand x) of `object_mesh` (object frame, e.g. the
// belief's mean surface) placed by `hand_from_object`: the rollers close on its two extreme
// points. Throws std::invalid_argument for an empty or non-finite mesh.
[[nodiscard]] double predictedHalfSeparation(const geometry::TriangleMesh& object_mesh,
                                             const Eigen::Isometry3d& hand_from_object);

// The lever the rolling kinematics divides by, from one reading. Each roller axis sits at
// finger_offset + finger on the grasp axis; the contact is the gel's deepest pixel, at arc
// angle phi on the roller circle and roller_radius - depth from the axis. With no slip at both
// contacts and the fingers free along the grasp axis only the roller surface speed across
// that axis, r w cos(phi), turns the object, at r (w_L cos phi_L + w_R cos phi_R) / (d_L + d_R)
// with d the contacts' distances from the grasp centre along the axis: for equal roll rates
// the lever is sum(d) / sum(cos phi). Empty when a roller has no contact pixel or the result
// is not positive.
[[nodiscard]] std::optional<double> measuredHalfSeparation(const robot::GripperModel& model,
                                                           const robot::SensorFrame& frame);

// measuredHalfSeparation's lever, and whether it is only a lower bound: when a deepest pixel
// lies on its map's first or last row around the roller, the contact may sit beyond the
// window, farther round the roller, where the lever is larger (sum(d) / sum(cos phi) grows as
// phi does).
struct MeasuredLever {
  std::optional<double> lever;  // m, as measuredHalfSeparation
  bool on_rim = false;          // a deepest pixel lies on its map's first or last row
  // The lever, when the maps measure it with both contacts inside their windows.
  [[nodiscard]] std::optional<double> trusted() const { return on_rim ? std::nullopt : lever; }
};
[[nodiscard]] MeasuredLever measureLever(const robot::GripperModel& model,
                                         const robot::SensorFrame& frame);

}  // namespace tactex::control
