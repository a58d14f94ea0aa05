// Closed-loop orientation control in the spirit of Roller Grasper V2: the orientation error
// between the caller's estimate (the reconstruction's tracking) and the target becomes a
// desired object angular velocity, which the inverse kinematics turns into roller and wrist
// rates, scaled into the rate limits. The object is free in the grasp here, so pitching
// twists it about the grasp axis.
#pragma once

#include <Eigen/Geometry>

#include "tactex/control/gripper_kinematics.hpp"
#include "tactex/robot/joints.hpp"
#include "tactex/robot/parameter_list.hpp"

namespace tactex::control {

struct VelocityControllerOptions {
  double gain = 4.0;                      // 1/s, desired rate per radian of error
  double tolerance = 3.0 * M_PI / 180.0;  // rad, converged below this error
  // Pitch rates that would carry a roller past its limit within this time are cut.
  double pitch_limit_horizon = 0.05;  // s

  static const robot::ParameterList<VelocityControllerOptions>& parameters();
  void validate() const;  // throws robot::InvalidParameter naming the field
};

struct VelocityCommand {
  robot::JointRates rates;  // zero once converged
  double error = 0.0;       // rad, geodesic estimate-to-target
  bool converged = false;
  double limit_scale = 1.0;  // factor the rate limits imposed on the raw command
};

class VelocityController {
 public:
  // Throws robot::InvalidParameter (a std::invalid_argument) for bad options.
  VelocityController(GripperKinematics kinematics, VelocityControllerOptions options = {});

  // One control tick. `estimate` and `target` are flange <- object; `joints` the current
  // reading; half_separation the contact half-separation (m).
  [[nodiscard]] VelocityCommand update(const Eigen::Quaterniond& estimate,
                                       const Eigen::Quaterniond& target,
                                       const robot::JointVector& joints,
                                       double half_separation) const;

  [[nodiscard]] const VelocityControllerOptions& options() const { return options_; }

 private:
  GripperKinematics kinematics_;
  VelocityControllerOptions options_;
};

}  // namespace tactex::control
