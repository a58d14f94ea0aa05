#include "tactex/control/path_following.hpp"

#include <sstream>
#include <stdexcept>

#include "tactex/robot/gripper_model.hpp"
#include "tactex/robot/observed_grasper.hpp"

namespace tactex::control {
namespace {

Eigen::Vector3d capped(const Eigen::Vector3d& v, double limit) {
  const double norm = v.norm();
  return norm > limit ? Eigen::Vector3d(v * (limit / norm)) : v;
}

}  // namespace

const robot::ParameterList<PathFollowingOptions>& PathFollowingOptions::parameters() {
  using robot::ValueRange;
  using O = PathFollowingOptions;
  static const robot::ParameterList<O> list = [] {
    robot::ParameterList<O> built("PathFollowingOptions");
    built.real("speed", &O::speed, "m/s", ValueRange::positive(), "largest hand speed")
        .real("angular_speed", &O::angular_speed, "rad/s", ValueRange::positive(),
              "largest hand rotation rate")
        .real("gain", &O::gain, "1/s", ValueRange::positive(), "approach gain to a waypoint")
        .real("position_tolerance", &O::position_tolerance, "m", ValueRange::positive(),
              "a waypoint counts as reached within this distance")
        .real("angle_tolerance", &O::angle_tolerance, "rad", ValueRange::positive(),
              "and within this angle")
        .real("period", &O::period, "s", ValueRange::positive(), "control period")
        .real("max_seconds", &O::max_seconds, "s", ValueRange::positive(),
              "longest time for the whole path");
    return built;
  }();
  return list;
}

void PathFollowingOptions::validate() const {
  parameters().validate(*this);
}

void PathFollowing::start(robot::RollerGrasper& grasper, std::vector<Eigen::Isometry3d> waypoints,
                          const PathFollowingOptions& options) {
  options.validate();
  if (waypoints.empty()) throw std::invalid_argument("PathFollowing: the path has no waypoint");
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    if (!waypoints[i].matrix().allFinite()) {
      throw std::invalid_argument("PathFollowing: waypoint " + std::to_string(i) +
                                  " is not finite");
    }
  }
  grasper_ = &grasper;
  waypoints_ = std::move(waypoints);
  options_ = options;
  next_ = 0;
  report_ = {};
  status_ = MotionStatus::kRunning;
  robot::stopAllMotion(grasper);
}

MotionStatus PathFollowing::tick() {
  if (status_ == MotionStatus::kIdle) throw std::logic_error("PathFollowing::tick before start");
  if (status_ != MotionStatus::kRunning) return status_;
  const robot::SensorFrame& frame = grasper_->latest();
  const Eigen::Isometry3d hand = robot::GripperModel::handFrame(frame.flange_pose, frame.joints);
  const Eigen::Isometry3d& goal = waypoints_[next_];
  const Eigen::Vector3d position_error = goal.translation() - hand.translation();
  const Eigen::AngleAxisd rotation_error(goal.rotation() * hand.rotation().transpose());
  report_.final_position_error = (waypoints_.back().translation() - hand.translation()).norm();
  if (position_error.norm() < options_.position_tolerance &&
      std::abs(rotation_error.angle()) < options_.angle_tolerance) {
    ++report_.waypoints_reached;
    if (++next_ == waypoints_.size()) {
      robot::stopAllMotion(*grasper_);
      std::ostringstream reason;
      reason << "followed " << waypoints_.size() << " waypoints in " << report_.seconds << " s";
      report_.reason = reason.str();
      status_ = MotionStatus::kSucceeded;
      return status_;
    }
  }
  if (report_.seconds >= options_.max_seconds) {
    robot::stopAllMotion(*grasper_);
    std::ostringstream reason;
    reason << "path not followed in " << options_.max_seconds << " s: " << report_.waypoints_reached
           << " of " << waypoints_.size() << " waypoints, " << report_.final_position_error * 1e3
           << " mm from the end";
    report_.reason = reason.str();
    status_ = MotionStatus::kFailed;
    return status_;
  }
  // The hand's origin is the flange's (the wrist only turns it), so the twist is the same.
  const Eigen::Vector3d linear = capped(options_.gain * position_error, options_.speed);
  const Eigen::Vector3d angular = capped(
      options_.gain * rotation_error.angle() * rotation_error.axis(), options_.angular_speed);
  grasper_->commandFlangeTwist(linear, angular);
  grasper_->step(options_.period);
  report_.seconds += options_.period;
  return status_;
}

void PathFollowing::halt() {
  if (status_ != MotionStatus::kRunning) return;
  robot::stopAllMotion(*grasper_);
  status_ = MotionStatus::kHalted;
  report_.reason = "halted";
}

}  // namespace tactex::control
