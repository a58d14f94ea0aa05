// Shared helpers of the Simbody world tests: measuring how the object turned in the hand and
// what the rolling kinematics predicts for the same frames.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "tactex/robot/gripper_model.hpp"
#include "tactex/robot/roller_grasper.hpp"
#include "tactex/sim/oracle.hpp"

namespace tactex::sim::testing {

constexpr double kDegPerRad = 57.29577951308232;

// The contact half-separation d of the rolling kinematics from the true geometry: half the
// object's extent along the grasp axis within the rollers' length (where a flat face or an
// edge touches the rollers). For a box this is exact while a face lies on the rollers; as an
// edge passes, the contact leaves the grasp axis and the moving fingers add to the contact
// velocity, which this first-order model leaves out (about 1.5 % for a cube).
inline double contactHalfSeparation(const Oracle& oracle, const robot::GripperModel& model) {
  const Eigen::Matrix3Xd v = oracle.objectInHand() * oracle.objectMesh().vertices;
  double lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i < v.cols(); ++i) {
    if (std::abs(v(1, i)) > 0.5 * model.roller_length) continue;
    lo = std::min(lo, v(0, i));
    hi = std::max(hi, v(0, i));
  }
  return 0.5 * (hi - lo);
}

// The rotation increment from `before` to `after` (hand <- object) as a rotation vector in
// the hand frame.
inline Eigen::Vector3d rotationIncrement(const Eigen::Isometry3d& before,
                                         const Eigen::Isometry3d& after) {
  const Eigen::AngleAxisd step(after.linear() * before.linear().transpose());
  return step.angle() * step.axis();
}

struct TurnRecord {
  Eigen::Vector3d actual = Eigen::Vector3d::Zero();     // rad, summed rotation increments
  Eigen::Vector3d predicted = Eigen::Vector3d::Zero();  // rad, integrated kinematics
};

// Holds `rates` for `seconds` in frames of `dt` and sums, frame by frame, the object's true
// rotation in the hand and the no-slip prediction GripperModel::objectAngularVelocity gives
// with the true contact half-separation (trapezoid rule over each frame).
inline TurnRecord holdRates(robot::RollerGrasper& grasper, const Oracle& oracle,
                            const robot::JointRates& rates, double seconds, double dt,
                            bool pitch_drags_object) {
  const robot::GripperModel& model = grasper.model();
  grasper.commandJointRates(rates);
  TurnRecord record;
  const int frames = static_cast<int>(std::lround(seconds / dt));
  for (int k = 0; k < frames; ++k) {
    const Eigen::Isometry3d before = oracle.objectInHand();
    const robot::JointVector joints_before = grasper.latest().joints;
    const double d_before = contactHalfSeparation(oracle, model);
    grasper.step(dt);
    record.actual += rotationIncrement(before, oracle.objectInHand());
    const double d_after = contactHalfSeparation(oracle, model);
    const Eigen::Vector3d w0 =
        model.objectAngularVelocity(joints_before, rates, d_before, pitch_drags_object);
    const Eigen::Vector3d w1 =
        model.objectAngularVelocity(grasper.latest().joints, rates, d_after, pitch_drags_object);
    record.predicted += 0.5 * (w0 + w1) * dt;
  }
  return record;
}

}  // namespace tactex::sim::testing
