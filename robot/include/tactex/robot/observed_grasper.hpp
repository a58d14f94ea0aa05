// A RollerGrasper that hands every reading to an ObjectSensing: wrap the real grasper in it,
// give the wrapper to every motion, and the sensing sees all frames (exploring, pressing,
// reorienting, inserting) without any motion knowing about it.
#pragma once

#include "tactex/robot/object_sensing.hpp"
#include "tactex/robot/roller_grasper.hpp"

namespace tactex::robot {

class ObservedGrasper final : public RollerGrasper {
 public:
  // Both must outlive the wrapper.
  ObservedGrasper(RollerGrasper& grasper, ObjectSensing& sensing);

  [[nodiscard]] const GripperModel& model() const override { return grasper_.model(); }
  void commandJointRates(const JointRates& rates) override { grasper_.commandJointRates(rates); }
  void commandFingerSetpoint(Side side, double position) override {
    grasper_.commandFingerSetpoint(side, position);
  }
  void commandFlangeTwist(const Eigen::Vector3d& linear, const Eigen::Vector3d& angular) override {
    grasper_.commandFlangeTwist(linear, angular);
  }
  // Steps the wrapped grasper, then lets the sensing observe the reading.
  SensorFrame step(double dt) override;
  [[nodiscard]] const SensorFrame& latest() const override { return grasper_.latest(); }

  [[nodiscard]] ObjectSensing& sensing() { return sensing_; }

 private:
  RollerGrasper& grasper_;
  ObjectSensing& sensing_;
};

// Zero joint rates and zero flange twist: what halting any motion commands.
void stopAllMotion(RollerGrasper& grasper);

}  // namespace tactex::robot
