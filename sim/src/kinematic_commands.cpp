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

void requireNonNegative(double value, const std::string& what) {
  if (!std::isfinite(value) || value < 0.0) {
    throw std::invalid_argument(what + " = " + std::to_string(value) +
                                ", expected a finite value >= 0");
  }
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
  config.gripper.validate();
  (void)config.cell.requireSupport("WorldConfig.cell");
  requireRange(config.slip.fraction, 0.0, 1.0, "WorldConfig.slip.fraction", "");
  requireNonNegative(config.slip.noise_sigma, "WorldConfig.slip.noise_sigma");
  requireNonNegative(config.encoder_noise_sigma, "WorldConfig.encoder_noise_sigma");
  requireNonNegative(config.depth_noise_sigma, "WorldConfig.depth_noise_sigma");
  if (!(config.frame_period > 0.0) || !std::isfinite(config.frame_period)) {
    throw std::invalid_argument(
        "WorldConfig.frame_period = " + std::to_string(config.frame_period) + " s, expected > 0");
  }
  return config;
}

const KinematicOptions& validated(const KinematicOptions& options, const WorldConfig& config) {
  const double gel = config.gripper.sensor.gel_thickness;
  requireRange(options.gel_indentation, 1e-6, gel, "KinematicOptions.gel_indentation", "m");
  requireNonNegative(options.hang_below_axes, "KinematicOptions.hang_below_axes");
  requireNonNegative(options.max_press_travel, "KinematicOptions.max_press_travel");
  requireNonNegative(options.initial_squeeze, "KinematicOptions.initial_squeeze");
  requireNonNegative(options.initial_clearance, "KinematicOptions.initial_clearance");
  requireRange(options.max_flange_speed, 1e-6, 10.0, "KinematicOptions.max_flange_speed", "m/s");
  requireRange(options.max_flange_rate, 1e-6, 100.0, "KinematicOptions.max_flange_rate", "rad/s");
  requireRange(options.integrator_tolerance, 1e-14, 1e-3, "KinematicOptions.integrator_tolerance",
               "");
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
