// Checked commands and settings of the kinematic world: every value a caller passes in is
// tested here, and a rejected command leaves the held one in force. Private to sim/.
#pragma once

#include <Eigen/Core>
#include <array>

#include "tactex/robot/joints.hpp"
#include "tactex/sim/kinematic_world.hpp"
#include "tactex/sim/world_config.hpp"

namespace tactex::sim::kinematic {

// Return the argument or throw std::invalid_argument naming the field that is out of range.
const WorldConfig& validated(const WorldConfig& config);
const KinematicOptions& validated(const KinematicOptions& options, const WorldConfig& config);
void requireStep(double dt);

class Commands {
 public:
  Commands(const WorldConfig& config, const KinematicOptions& options);

  void setJointRates(const robot::JointRates& rates);
  void setFinger(robot::Side side, double position);
  void setFingers(double position);  // both, used when the world closes the grasp itself
  void setFlangeTwist(const Eigen::Vector3d& linear, const Eigen::Vector3d& angular);

  [[nodiscard]] const robot::JointRates& rates() const { return rates_; }
  [[nodiscard]] double finger(robot::Side side) const { return fingers_[robot::index(side)]; }
  [[nodiscard]] const Eigen::Vector3d& flangeLinear() const { return linear_; }
  [[nodiscard]] const Eigen::Vector3d& flangeAngular() const { return angular_; }

 private:
  robot::JointLimits limits_;
  double max_speed_;
  double max_rate_;
  robot::JointRates rates_;
  std::array<double, 2> fingers_{0.0, 0.0};
  Eigen::Vector3d linear_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_ = Eigen::Vector3d::Zero();
};

}  // namespace tactex::sim::kinematic
