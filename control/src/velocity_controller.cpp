#include "tactex/control/velocity_controller.hpp"

#include <cmath>
#include <stdexcept>

#include "tactex/geometry/so3.hpp"

namespace tactex::control {
const robot::ParameterList<VelocityControllerOptions>& VelocityControllerOptions::parameters() {
  using robot::ValueRange;
  using O = VelocityControllerOptions;
  static const robot::ParameterList<O> list = [] {
    robot::ParameterList<O> built("VelocityControllerOptions");
    built
        .real("gain", &O::gain, "1/s", ValueRange::positive(),
              "desired object rate per radian of orientation error")
        .real("tolerance", &O::tolerance, "rad", ValueRange::positive(),
              "orientation error below which the target counts as reached")
        .real("pitch_limit_horizon", &O::pitch_limit_horizon, "s", ValueRange::positive(),
              "pitch rates that would reach a pitch limit within this time are cut");
    return built;
  }();
  return list;
}

void VelocityControllerOptions::validate() const {
  parameters().validate(*this);
}

VelocityController::VelocityController(GripperKinematics kinematics,
                                       VelocityControllerOptions options)
    : kinematics_(kinematics), options_(options) {
  options_.validate();
}

VelocityCommand VelocityController::update(const Eigen::Quaterniond& estimate,
                                           const Eigen::Quaterniond& target,
                                           const robot::JointVector& joints,
                                           double half_separation) const {
  if (!estimate.coeffs().allFinite() || !target.coeffs().allFinite()) {
    throw std::invalid_argument("VelocityController::update: orientation is not finite");
  }
  // Spatial error in the flange frame: target = Exp(error) * estimate.
  const Eigen::Vector3d error = geometry::logMap<double>(
      Eigen::Matrix3d(target.normalized().toRotationMatrix() *
                      estimate.normalized().toRotationMatrix().transpose()));
  VelocityCommand command;
  command.error = error.norm();
  if (command.error < options_.tolerance) {
    command.converged = true;
    return command;
  }
  const Eigen::Vector3d wanted_in_hand =
      geometry::rotationAboutZ(-joints[robot::kWrist]) * (options_.gain * error);
  command.rates = kinematics_.inverse(wanted_in_hand, joints, half_separation, true).rates;

  // A roller at its pitch limit cannot twist further; drop that part rather than command a
  // rate the gripper must refuse.
  const robot::JointLimits& limits = kinematics_.model().limits;
  for (robot::Side side : robot::kBothSides) {
    double& rate = command.rates.pitch[robot::index(side)];
    const double next = joints[robot::pitchJoint(side)] + rate * options_.pitch_limit_horizon;
    if (next > limits.pitch_max || next < limits.pitch_min) rate = 0.0;
  }
  command.limit_scale = kinematics_.scaleToLimits(command.rates);
  return command;
}

}  // namespace tactex::control
