// Range checks of the kinematic world's commands and settings.
#include "kinematic_commands.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tactex::sim::kinematic {
namespace {

const char* sideName(int i) {
  return i == 0 ? "left" : "right";
}

void requireRange(double value, double low, double high, const std::string& what,
                  const char* unit) {
  if (!std::isfinite(value) || value < low || value > high) {
    throw std::invalid_argument(what + " = " + std::to_string(value) + " " + unit +
                                ", expected a finite value in [" + std::to_string(low) + ", " +
                                std::to_string(high) + "]");
  }
}

void requireRate(double value, double limit, const std::string& what) {
  requireRange(value, -limit, limit, what, "rad/s");
}

void requireTwistPart(const Eigen::Vector3d& part, double limit, const char* what,
                      const char* unit) {
  if (!part.allFinite() || part.norm() > limit) {
    throw std::invalid_argument(std::string("commandFlangeTwist: ") + what + " = (" +
                                std::to_string(part.x()) + ", " + std::to_string(part.y()) + ", " +
                                std::to_string(part.z()) + ") " + unit +
                                ", expected finite with norm <= " + std::to_string(limit));
  }
}

}  // namespace

const WorldConfig& validated(const WorldConfig& config) {
  config.validate();
  (void)config.cell.requireSupport("WorldConfig.cell");
  return config;
}

const KinematicOptions& validated(const KinematicOptions& options, const WorldConfig& config) {
  options.validate();
  const double gel = config.gripper.sensor.gel_thickness;
  if (options.gel_indentation > gel) {
    throw robot::InvalidParameter("KinematicOptions.gel_indentation = " +
                                  robot::formatParameterValue(options.gel_indentation) +
                                  " m, expected at most the gel thickness " +
                                  robot::formatParameterValue(gel) + " m");
  }
  return options;
}

void requireStep(double dt) {
  requireRange(dt, 1e-9, 60.0, "step: dt", "s");
}

Commands::Commands(const WorldConfig& config, const KinematicOptions& options)
    : limits_(config.gripper.limits),
      max_speed_(options.max_flange_speed),
      max_rate_(options.max_flange_rate) {}

void Commands::setJointRates(const robot::JointRates& rates) {
  requireRate(rates.wrist, limits_.wrist_rate_max, "commandJointRates: wrist");
  for (int i = 0; i < 2; ++i) {
    requireRate(rates.pitch[i], limits_.pitch_rate_max,
                std::string("commandJointRates: pitch[") + sideName(i) + "]");
    requireRate(rates.roll[i], limits_.roll_rate_max,
                std::string("commandJointRates: roll[") + sideName(i) + "]");
  }
  rates_ = rates;
}

void Commands::setFinger(robot::Side side, double position) {
  requireRange(position, limits_.finger_min, limits_.finger_max,
               std::string("commandFingerSetpoint: ") + sideName(robot::index(side)) + " finger",
               "m");
  fingers_[robot::index(side)] = position;
}

void Commands::setFingers(double position) {
  setFinger(robot::Side::kLeft, position);
  setFinger(robot::Side::kRight, position);
}

void Commands::setFlangeTwist(const Eigen::Vector3d& linear, const Eigen::Vector3d& angular) {
  requireTwistPart(linear, max_speed_, "linear", "m/s");
  requireTwistPart(angular, max_rate_, "angular", "rad/s");
  linear_ = linear;
  angular_ = angular;
}

}  // namespace tactex::sim::kinematic
