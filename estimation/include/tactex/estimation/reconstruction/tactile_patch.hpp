// One roller's tactile map turned into 3D surface points with normals in the hand frame: the
// local cloud every later step (odometry, registration, merging) works on.
#pragma once

#include <Eigen/Core>

#include "tactex/robot/gripper_model.hpp"
#include "tactex/robot/joints.hpp"
#include "tactex/robot/sensor_frame.hpp"

namespace tactex::estimation {

struct TactilePatch {
  robot::Side side = robot::Side::kLeft;
  int count = 0;             // valid columns of points/normals; the buffers may be larger
  Eigen::Matrix3Xd points;   // hand frame, m
  Eigen::Matrix3Xd normals;  // unit, outward from the object (toward the roller's axis)
  Eigen::VectorXd depth;     // indentation of each point, m (contact-strength weights)

  [[nodiscard]] auto pointView() const { return points.leftCols(count); }
  [[nodiscard]] auto normalView() const { return normals.leftCols(count); }
  // Depth-weighted mean of the points: the best single estimate of the contact location.
  // Requires count > 0.
  [[nodiscard]] Eigen::Vector3d contactPoint() const;
  // Copy holding exactly `count` columns (for storage).
  [[nodiscard]] TactilePatch compacted() const;
};

// Back-projects the in-contact pixels of `map` through the roller pose given by `joints`.
// Saturated pixels (depth at the gel thickness) are left out: their depth is a bound, not a
// measurement. Normals come from the map's own pixel grid (central differences between valid
// neighbours). Reuses `out`'s buffers, so a steady stream does not allocate. The frame must
// have passed robot::validateSensorFrame.
void backProjectMap(const robot::GripperModel& model, robot::Side side,
                    const robot::JointVector& joints, const robot::TactileMap& map,
                    TactilePatch& out);

}  // namespace tactex::estimation
