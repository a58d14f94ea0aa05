#include "tactex/robot/observed_grasper.hpp"

namespace tactex::robot {

ObservedGrasper::ObservedGrasper(RollerGrasper& grasper, ObjectSensing& sensing)
    : grasper_(grasper), sensing_(sensing) {}

SensorFrame ObservedGrasper::step(double dt) {
  SensorFrame frame = grasper_.step(dt);
  sensing_.observe(frame);
  return frame;
}

void stopAllMotion(RollerGrasper& grasper) {
  grasper.commandJointRates(JointRates{});
  grasper.commandFlangeTwist(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
}

}  // namespace tactex::robot
