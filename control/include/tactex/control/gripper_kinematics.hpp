// Differential kinematics of the roller grasper for the object it holds: the inverse of
// robot::GripperModel::objectAngularVelocity (desired object angular velocity -> joint rates)
// and orientation odometry (joint readings -> object orientation, integrated on SO(3)).
//
// Orientations are flange <- object (the flange stays still while the hand reorients the
// object, so it is the frame targets are given in). The hand frame turns with the wrist:
// flange <- hand = Rz(wrist). Rolling and pitch drag turn the object relative to the hand;
// the wrist turns hand and object together.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tactex/robot/gripper_model.hpp"
#include "tactex/robot/joints.hpp"

namespace tactex::control {

// How the three independent motions move the object (hand frame, rad/s per unit rate):
// column 0 the roll-rate sum roll_L + roll_R, column 1 the common pitch rate (both rollers
// pitch together), column 2 the wrist rate.
using RateJacobian = Eigen::Matrix3d;

struct InverseKinematicsOptions {
  // Singular values of the column-normalised Jacobian below this are damped; above it the
  // inverse is exact. Near pitch +-90 deg the roller axis approaches the wrist axis and the
  // smallest singular value goes to zero.
  double singular_threshold = 0.05;
  // Damping at a singular value of zero (in the same normalised units).
  double max_damping = 0.05;
};

struct InverseKinematicsResult {
  robot::JointRates rates;
  Eigen::Vector3d achieved_velocity = Eigen::Vector3d::Zero();  // forward map of `rates`
  double smallest_singular_value = 0.0;                         // of the column-normalised Jacobian
  bool damped = false;  // true when a direction was attenuated
};

class GripperKinematics {
 public:
  // Throws std::invalid_argument when the model or the options are not meaningful.
  explicit GripperKinematics(robot::GripperModel model, InverseKinematicsOptions options = {});

  [[nodiscard]] const robot::GripperModel& model() const { return model_; }

  [[nodiscard]] RateJacobian jacobian(const robot::JointVector& joints, double half_separation,
                                      bool pitch_drags_object) const;

  // Joint rates whose forward map is `object_velocity_hand` (hand frame, rad/s): both rollers
  // roll at half the roll-sum (no net slide along the approach axis), both pitch together
  // (they stay parallel). Away from singularities the forward map of the result reproduces
  // the request exactly; near pitch +-90 deg (or for the grasp axis while the object is
  // pressed) the unreachable part is damped away instead of blowing up. Rates are not
  // clipped to the limits here; callers scale them (see scaleToLimits).
  [[nodiscard]] InverseKinematicsResult inverse(const Eigen::Vector3d& object_velocity_hand,
                                                const robot::JointVector& joints,
                                                double half_separation,
                                                bool pitch_drags_object) const;

  // Scales all rates by one factor in (0, 1] so each respects model().limits; the direction of
  // the motion is kept. Returns the factor.
  double scaleToLimits(robot::JointRates& rates) const;

 private:
  robot::GripperModel model_;
  InverseKinematicsOptions options_;
};

// Dead reckoning of the object orientation from joint readings alone. It drifts when the
// object slips; the reconstruction's tracking corrects it.
class OrientationOdometry {
 public:
  explicit OrientationOdometry(robot::GripperModel model);

  // Starts from a known flange <- object orientation at the given reading.
  void reset(const Eigen::Quaterniond& object_in_flange, const robot::JointVector& joints,
             double time);

  // Integrates the forward map between the previous reading and this one. Throws
  // std::invalid_argument (state unchanged) on non-finite joints, time not increasing, or a
  // half-separation that is not positive.
  void update(const robot::JointVector& joints, double time, double half_separation,
              bool pitch_drags_object);

  [[nodiscard]] Eigen::Quaterniond objectInFlange() const;
  [[nodiscard]] Eigen::Quaterniond objectInHand() const { return object_in_hand_; }

 private:
  robot::GripperModel model_;
  Eigen::Quaterniond object_in_hand_ = Eigen::Quaterniond::Identity();
  robot::JointVector joints_ = robot::JointVector::Zero();
  double time_ = 0.0;
};

}  // namespace tactex::control
