// A tiny stand-in for the robot: the flange moves kinematically, the held object hangs below
// the grasp centre, and where the object would pass below a surface (the support table, or a
// plate it does not fit through) it is pushed up between the rollers, which opens the
// compliant fingers in proportion. No simulator involved.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "tactex/robot/roller_grasper.hpp"

namespace tactex::control::testing {

class FakeGrasper : public robot::RollerGrasper {
 public:
  double object_hang = 0.03;       // m from the flange down to the object's lowest point
  double surface_height = 0.0;     // m, world z the object cannot go below
  double finger_compliance = 0.3;  // m of summed finger opening per m of push-up
  // When set, the arm cannot push harder than this push-up: the flange stops (a stiff jam).
  double stall_push = std::numeric_limits<double>::infinity();

  // What the tests look at.
  double pitch_moved_while_free = 0.0;  // rad of pitch motion with the object not pressed
  double pitch_moved_while_pressed = 0.0;
  // The last finger setpoints commanded (NaN: none yet).
  std::array<double, 2> finger_setpoints{std::numeric_limits<double>::quiet_NaN(),
                                         std::numeric_limits<double>::quiet_NaN()};

  FakeGrasper() {
    frame_.flange_pose.translation() << 0.0, 0.0, 0.1;
    frame_.tactile[0].resize(model_.sensor.rows, model_.sensor.cols);
    frame_.tactile[1].resize(model_.sensor.rows, model_.sensor.cols);
  }

  const robot::GripperModel& model() const override { return model_; }

  void commandJointRates(const robot::JointRates& rates) override {
    const robot::JointLimits& limits = model_.limits;
    bool ok = std::isfinite(rates.wrist) && std::abs(rates.wrist) <= limits.wrist_rate_max;
    for (int i = 0; i < 2; ++i) {
      ok = ok && std::abs(rates.pitch[i]) <= limits.pitch_rate_max + 1e-12 &&
           std::abs(rates.roll[i]) <= limits.roll_rate_max + 1e-12;
    }
    if (!ok) throw std::invalid_argument("FakeGrasper: rate beyond the limits");
    rates_ = rates;
  }
  void commandFingerSetpoint(robot::Side side, double position) override {
    finger_setpoints[robot::index(side)] = position;
  }
  void commandFlangeTwist(const Eigen::Vector3d& linear, const Eigen::Vector3d& angular) override {
    linear_ = linear;
    angular_ = angular;
  }

  robot::SensorFrame step(double dt) override {
    ++steps_;
    frame_.time += dt;
    Eigen::Vector3d next = frame_.flange_pose.translation() + linear_ * dt;
    if (push(next.z()) > stall_push && linear_.z() < 0.0) {
      next.z() = surface_height + object_hang - stall_push;  // the arm stops at its force limit
    }
    frame_.flange_pose.translation() = next;
    const bool pressed = push(next.z()) > 0.0;
    for (robot::Side side : robot::kBothSides) {
      const double delta = rates_.pitch[robot::index(side)] * dt;
      frame_.joints[robot::pitchJoint(side)] += delta;
      frame_.joints[robot::rollJoint(side)] += rates_.roll[robot::index(side)] * dt;
      (pressed ? pitch_moved_while_pressed : pitch_moved_while_free) += 0.5 * std::abs(delta);
      frame_.joints[robot::fingerJoint(side)] = 0.5 * finger_compliance * push(next.z());
    }
    frame_.joints[robot::kWrist] += rates_.wrist * dt;
    return frame_;
  }
  const robot::SensorFrame& latest() const override { return frame_; }

  // The commands in force (what the next step will apply).
  const robot::JointRates& commandedRates() const { return rates_; }
  const Eigen::Vector3d& commandedLinear() const { return linear_; }
  const Eigen::Vector3d& commandedAngular() const { return angular_; }
  int steps() const { return steps_; }

  double push(double flange_z) const {
    return std::max(0.0, surface_height - (flange_z - object_hang));
  }

 private:
  robot::GripperModel model_;
  robot::SensorFrame frame_;
  robot::JointRates rates_;
  Eigen::Vector3d linear_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_ = Eigen::Vector3d::Zero();
  int steps_ = 0;
};

}  // namespace tactex::control::testing
