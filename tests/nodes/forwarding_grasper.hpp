// Test support: a grasper that passes every command on to another one and reads back the frame
// a test makes of the other's readings, to play hands that lost their object.
#pragma once

#include "tactex/robot/roller_grasper.hpp"

namespace tactex::test {

class ForwardingGrasper : public robot::RollerGrasper {
 public:
  explicit ForwardingGrasper(robot::RollerGrasper& inner) : inner_(inner), frame_(inner.latest()) {}
  [[nodiscard]] const robot::GripperModel& model() const override { return inner_.model(); }
  void commandJointRates(const robot::JointRates& rates) override {
    inner_.commandJointRates(rates);
  }
  void commandFingerSetpoint(robot::Side side, double position) override {
    inner_.commandFingerSetpoint(side, position);
  }
  void commandFlangeTwist(const Eigen::Vector3d& linear, const Eigen::Vector3d& angular) override {
    inner_.commandFlangeTwist(linear, angular);
  }
  robot::SensorFrame step(double dt) override {
    frame_ = inner_.step(dt);
    rewrite(frame_);
    return frame_;
  }
  [[nodiscard]] const robot::SensorFrame& latest() const override { return frame_; }

 protected:
  // Changes what the inner grasper read into what this one reports.
  virtual void rewrite(robot::SensorFrame& reading) = 0;
  [[nodiscard]] robot::RollerGrasper& inner() { return inner_; }
  // For a derived constructor whose rewrite applies from the first reading on.
  void rewriteLatest() { rewrite(frame_); }

 private:
  robot::RollerGrasper& inner_;
  robot::SensorFrame frame_;
};

}  // namespace tactex::test
