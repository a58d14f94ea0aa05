// Rolling odometry. Slip makes it drift (the object turns less than the rollers command); the
// registration and the loop closures downstream are there to remove that drift.
#include "tactex/estimation/reconstruction/rolling_odometry.hpp"

#include <algorithm>
#include <cmath>

namespace tactex::estimation {

ContactEstimate estimateContacts(const robot::GripperModel& model, const robot::JointVector& joints,
                                 const std::array<TactilePatch, 2>& patches, int min_pixels) {
  ContactEstimate contacts;
  for (robot::Side side : robot::kBothSides) {
    const int s = robot::index(side);
    if (patches[s].count >= min_pixels && patches[s].count > 0) {
      contacts.point[s] = patches[s].contactPoint();
      contacts.from_tactile[s] = true;
    } else {
      // The roller frame's x points from the axis toward the grasp centre.
      const Eigen::Isometry3d roller = model.rollerFrame(side, joints);
      contacts.point[s] = roller.translation() + model.roller_radius * roller.linear().col(0);
    }
  }
  contacts.half_separation = 0.5 * (contacts.point[1].x() - contacts.point[0].x());
  return contacts;
}

Eigen::Isometry3d rollingIncrement(const robot::GripperModel& model,
                                   const robot::JointVector& before,
                                   const robot::JointVector& after, const ContactEstimate& contacts,
                                   bool pitch_drags_object) {
  const robot::JointVector middle = 0.5 * (before + after);
  // The roller surface moves along its circle's tangent; at a contact an angle phi off the
  // grasp axis (an object hanging below the axes, a corner passing) only r w cos(phi) of its
  // speed is across the grasp axis, the component that turns the object (the finger takes up
  // the rest). The contact's angle is seen in the tactile patch, so weight each roll by it.
  std::array<double, 2> turning_share{1.0, 1.0};
  for (robot::Side side : robot::kBothSides) {
    const int s = robot::index(side);
    const Eigen::Isometry3d roller = model.rollerFrame(side, middle);
    const Eigen::Vector3d local =
        roller.linear().transpose() * (contacts.point[s] - roller.translation());
    const double in_plane = std::hypot(local.x(), local.z());
    if (in_plane > 0.0) turning_share[s] = std::max(0.0, local.x()) / in_plane;
  }
  const Eigen::Vector3d rotation = model.objectRotationBetween(
      before, after, contacts.half_separation, pitch_drags_object, turning_share);

  Eigen::Vector3d midpoint_shift = Eigen::Vector3d::Zero();
  for (robot::Side side : robot::kBothSides) {
    const int s = robot::index(side);
    const Eigen::Isometry3d roller = model.rollerFrame(side, middle);
    const Eigen::Vector3d lever = contacts.point[s] - roller.translation();
    const double roll_increment = after[robot::rollJoint(side)] - before[robot::rollJoint(side)];
    midpoint_shift += 0.5 * roll_increment * roller.linear().col(1).cross(lever);
  }

  const double angle = rotation.norm();
  Eigen::Isometry3d increment = Eigen::Isometry3d::Identity();
  if (angle > 0.0) {
    increment.linear() = Eigen::AngleAxisd(angle, rotation / angle).toRotationMatrix();
  }
  const Eigen::Vector3d centre = contacts.midpoint();
  increment.translation() = centre - increment.linear() * centre + midpoint_shift;
  return increment;
}

}  // namespace tactex::estimation
