// The robot boundary. Everything above it (estimation, control, nodes) drives the gripper and
// reads it through this interface only; a simulator or a hardware driver implements it. It
// gives what a real Tactile-Enabled Roller Grasper gives: joints, tactile maps, the arm's
// flange pose. It never gives the object's shape or pose.
#pragma once

#include <Eigen/Geometry>

#include "tactex/robot/gripper_model.hpp"
#include "tactex/robot/joints.hpp"
#include "tactex/robot/sensor_frame.hpp"

namespace tactex::robot {

class RollerGrasper {
 public:
  virtual ~RollerGrasper() = default;

  // The gripper's own geometry and limits.
  [[nodiscard]] virtual const GripperModel& model() const = 0;

  // Wrist, pitch and roll rates, held until the next command. Throws std::invalid_argument on
  // a non-finite rate or one beyond model().limits.
  virtual void commandJointRates(const JointRates& rates) = 0;

  // Compliant finger: a spring pulls the finger joint toward this position (m). Throws on a
  // non-finite value or one outside the finger limits.
  virtual void commandFingerSetpoint(Side side, double position) = 0;

  // Arm motion: flange twist in the world frame (m/s, rad/s), held until the next command.
  // Lowering onto a surface, lifting and moving to a pose are built from this.
  virtual void commandFlangeTwist(const Eigen::Vector3d& linear,
                                  const Eigen::Vector3d& angular) = 0;

  // Advances by dt seconds (a simulator integrates, hardware waits) and returns the reading.
  virtual SensorFrame step(double dt) = 0;

  // The newest reading without advancing.
  [[nodiscard]] virtual const SensorFrame& latest() const = 0;
};

}  // namespace tactex::robot
