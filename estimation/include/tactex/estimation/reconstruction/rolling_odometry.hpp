// Joint odometry of the grasped object from the rolling kinematics: how the object moved in
// the hand between two readings, from the roll and pitch encoders and the contact locations.
#pragma once

#include <Eigen/Geometry>
#include <array>

#include "tactex/estimation/reconstruction/tactile_patch.hpp"
#include "tactex/robot/gripper_model.hpp"
#include "tactex/robot/joints.hpp"

namespace tactex::estimation {

// Where the two rollers touch the object, in the hand frame.
struct ContactEstimate {
  std::array<Eigen::Vector3d, 2> point;  // indexed by robot::index(Side)
  std::array<bool, 2> from_tactile{false, false};
  // Half the distance between the contacts along the grasp axis: d in omega = r/(2d) sum(roll).
  double half_separation = 0.0;

  [[nodiscard]] Eigen::Vector3d midpoint() const { return 0.5 * (point[0] + point[1]); }
  // False when the rollers closed past each other's contact: nothing can be between them (a
  // dropped object, or fingers that closed on air).
  [[nodiscard]] bool holdsSomething() const { return half_separation > 0.0; }
};

// A side's contact is its patch's depth-weighted centre when the patch has at least
// `min_pixels` points; otherwise the undeformed roller surface point nearest the grasp centre
// (where the finger joints put it). A non-positive separation (rollers crossed) is returned as
// it is: see holdsSomething().
[[nodiscard]] ContactEstimate estimateContacts(const robot::GripperModel& model,
                                               const robot::JointVector& joints,
                                               const std::array<TactilePatch, 2>& patches,
                                               int min_pixels);

// Object motion in the hand frame between readings `before` and `after`:
// object_in_hand(after) = increment * object_in_hand(before). The rotation is the no-slip
// rolling rate of GripperModel::objectAngularVelocity integrated on SO(3) over the joint
// increments (constant rate between readings) about the contact midpoint; the midpoint itself
// moves with the mean surface speed of the two rollers at their contacts (nonzero only when
// the rollers turn unequally). The hand frame does not turn with the wrist relative to the
// object, so the wrist joint does not enter.
[[nodiscard]] Eigen::Isometry3d rollingIncrement(const robot::GripperModel& model,
                                                 const robot::JointVector& before,
                                                 const robot::JointVector& after,
                                                 const ContactEstimate& contacts,
                                                 bool pitch_drags_object);

}  // namespace tactex::estimation
