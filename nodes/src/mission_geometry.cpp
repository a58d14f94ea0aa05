#include "mission_geometry.hpp"

#include <sstream>

#include "tactex/robot/gripper_model.hpp"

namespace tactex::nodes::detail {

double leverFromFingers(const robot::GripperModel& model, const robot::SensorFrame& frame) {
  return model.finger_offset - model.roller_radius +
         0.5 * (frame.joints[robot::kLeftFinger] + frame.joints[robot::kRightFinger]);
}

bool holdsNothing(const robot::GripperModel& model, const robot::SensorFrame& frame) {
  return leverFromFingers(model, frame) < kLostLever && frame.tactile[0].contactPixelCount() == 0 &&
         frame.tactile[1].contactPixelCount() == 0;
}

std::string emptyHandText(const robot::GripperModel& model, const robot::SensorFrame& frame) {
  std::ostringstream text;
  text << "the fingers are closed to a lever of " << leverFromFingers(model, frame) * 1e3
       << " mm and neither roller shows contact";
  return text.str();
}

Eigen::Isometry3d worldFromHand(const robot::RollerGrasper& grasper) {
  const robot::SensorFrame& frame = grasper.latest();
  return robot::GripperModel::handFrame(frame.flange_pose, frame.joints);
}

Eigen::Quaterniond flangeFromObject(const robot::RollerGrasper& grasper,
                                    const robot::ObjectSensing& sensing) {
  const double wrist = grasper.latest().joints[robot::kWrist];
  const Eigen::Matrix3d hand_from_object = sensing.objectInHand().rotation();
  return Eigen::Quaterniond(Eigen::AngleAxisd(wrist, Eigen::Vector3d::UnitZ()) * hand_from_object)
      .normalized();
}

Eigen::Vector3d rollerAxisInFlange(const robot::SensorFrame& frame) {
  const Eigen::Vector3d in_hand =
      (robot::GripperModel::rollerAxis(frame.joints[robot::kLeftPitch]) +
       robot::GripperModel::rollerAxis(frame.joints[robot::kRightPitch]))
          .normalized();
  return Eigen::AngleAxisd(frame.joints[robot::kWrist], Eigen::Vector3d::UnitZ()) * in_hand;
}

Eigen::Quaterniond flangeTargetForInsertion(const robot::RollerGrasper& grasper,
                                            const robot::HolePlate& plate,
                                            const Eigen::Quaterniond& world_from_object) {
  // The scorer's world z is the plate normal: insertion goes along -z of the plate.
  const Eigen::Matrix3d plate_rotation = plate.pose.rotation();
  const Eigen::Matrix3d world_from_flange = grasper.latest().flange_pose.rotation();
  return Eigen::Quaterniond(world_from_flange.transpose() * plate_rotation *
                            world_from_object.toRotationMatrix())
      .normalized();
}

Eigen::Quaterniond flangeTargetForExploration(const robot::RollerGrasper& grasper,
                                              const robot::ObjectSensing& sensing,
                                              const Eigen::Quaterniond& world_from_object) {
  const Eigen::Quaterniond estimate = flangeFromObject(grasper, sensing);
  const Eigen::Vector3d section_axis = world_from_object.conjugate() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d axis_now = estimate * section_axis;
  Eigen::Vector3d roller_axis = rollerAxisInFlange(grasper.latest());
  // A section has no direction: take the roller axis's sign that needs the smaller turn.
  if (roller_axis.dot(axis_now) < 0.0) roller_axis = -roller_axis;
  return (Eigen::Quaterniond::FromTwoVectors(axis_now, roller_axis) * estimate).normalized();
}

}  // namespace tactex::nodes::detail
