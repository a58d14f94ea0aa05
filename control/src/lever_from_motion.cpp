#include "lever_from_motion.hpp"

#include <cmath>

#include "tactex/geometry/so3.hpp"
#include "tactex/robot/gripper_model.hpp"

namespace tactex::control::detail {
namespace {

// A period whose commanded object turn at a 20 mm lever is below this (rad) tells nothing.
constexpr double kLeastTurn = 1e-3;
constexpr double kReferenceLever = 0.02;  // m, only to judge kLeastTurn
// Weighted rolling periods the fit needs.
constexpr double kLeastWeight = 2.0;

}  // namespace

LeverFromMotion::LeverFromMotion(double time_constant) : time_constant_(time_constant) {}

void LeverFromMotion::reset() {
  turn_times_command_ = 0.0;
  command_squared_ = 0.0;
  weight_ = 0.0;
}

void LeverFromMotion::observe(const Eigen::Matrix3d& before, const Eigen::Matrix3d& after,
                              double pitch, double roll_sum_change, double roller_radius,
                              double period) {
  const double keep = std::exp(-period / time_constant_);
  turn_times_command_ *= keep;
  command_squared_ *= keep;
  weight_ *= keep;
  const double command = -0.5 * roller_radius * roll_sum_change;  // m rad: turn times lever
  if (std::abs(command) / kReferenceLever < kLeastTurn) return;
  const double turn = robot::GripperModel::rollerAxis(pitch).dot(
      geometry::logMap<double>(Eigen::Matrix3d(after * before.transpose())));
  turn_times_command_ += turn * command;
  command_squared_ += command * command;
  weight_ += 1.0;
}

std::optional<double> LeverFromMotion::lever() const {
  if (weight_ < kLeastWeight || !(turn_times_command_ > 0.0)) return std::nullopt;
  // theta = g u with g = 1 / d: g = sum(theta u) / sum(u^2).
  const double lever = command_squared_ / turn_times_command_;
  if (!std::isfinite(lever) || lever <= 0.0) return std::nullopt;
  return lever;
}

}  // namespace tactex::control::detail
