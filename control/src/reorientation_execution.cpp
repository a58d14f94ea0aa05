#include "tactex/control/reorientation_execution.hpp"

#include <sstream>
#include <stdexcept>
#include <utility>

namespace tactex::control {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

}  // namespace

const robot::ParameterList<ReorientationExecutionOptions>&
ReorientationExecutionOptions::parameters() {
  using O = ReorientationExecutionOptions;
  static const robot::ParameterList<O> list = [] {
    robot::ParameterList<O> built("ReorientationExecutionOptions");
    built.real("period", &O::period, "s", robot::ValueRange::positive(),
               "control period while rolling");
    return built;
  }();
  return list;
}

void ReorientationExecutionOptions::validate() const {
  parameters().validate(*this);
  tracking.validate();
  press.validate();
  if (!(press.pitch_tolerance < ReorientationPlan::kPressTolerance)) {
    std::ostringstream message;
    message << "SurfacePressOptions.pitch_tolerance = " << press.pitch_tolerance
            << " rad, expected below the plan's press tolerance "
            << ReorientationPlan::kPressTolerance << " rad";
    throw robot::InvalidParameter(message.str());
  }
}

ReorientationExecution::ReorientationExecution(GripperKinematics kinematics,
                                               ReorientationExecutionOptions options)
    : options_(options), tracker_(kinematics, options_.tracking) {
  options_.validate();
}

void ReorientationExecution::start(robot::RollerGrasper& grasper, ReorientationPlan plan) {
  tracker_.start(std::move(plan));
  grasper_ = &grasper;
  press_ = SurfacePressMotion();
  report_ = ReorientationExecutionReport();
  seconds_before_press_ = 0.0;
  status_ = MotionStatus::kRunning;
  stopHand();
}

MotionStatus ReorientationExecution::tick(const Eigen::Quaterniond& estimate) {
  if (grasper_ == nullptr) throw std::logic_error("ReorientationExecution::tick before start");
  if (status_ != MotionStatus::kRunning) return status_;
  if (pressing()) {
    tickPress();
    return status_;
  }
  const robot::SensorFrame& frame = grasper_->latest();
  const TrackingCommand command = tracker_.update(estimate, frame.joints);
  report_.tracking_error = command.tracking_error;
  report_.final_error =
      estimate.normalized().angularDistance(tracker_.plan().object_in_flange.back());
  report_.motion_seconds = tracker_.elapsed();
  std::ostringstream reason;
  if (command.replan) {
    stopHand();
    reason << "drifted: the estimate is " << command.tracking_error * kRadToDeg
           << " deg from the plan at " << tracker_.elapsed() << " s of "
           << tracker_.plan().motionDuration() << " s (threshold "
           << options_.tracking.replan_threshold * kRadToDeg << " deg); replan";
    finish(ReorientationExecutionResult::kDrifted, reason.str());
    return status_;
  }
  if (command.finished) {
    stopHand();
    reason << "completed: " << tracker_.plan().motionDuration() << " s of motion and "
           << report_.presses << " presses in " << report_.seconds << " s; the estimate ends "
           << report_.final_error * kRadToDeg << " deg from the plan's final orientation";
    finish(ReorientationExecutionResult::kCompleted, reason.str());
    return status_;
  }
  if (command.press_to_pitch) {
    press_target_ = *command.press_to_pitch;
    press_interval_ = command.interval;
    seconds_before_press_ = report_.seconds;
    press_.start(*grasper_, press_target_, options_.press);
    tickPress();  // this tick's step
    return status_;
  }
  grasper_->commandJointRates(command.rates);
  grasper_->step(options_.period);
  tracker_.advance(options_.period);
  report_.seconds += options_.period;
  report_.motion_seconds = tracker_.elapsed();
  return status_;
}

void ReorientationExecution::tickPress() {
  const MotionStatus press_status = press_.tick();
  report_.seconds = seconds_before_press_ + press_.report().seconds;
  if (press_status == MotionStatus::kRunning) return;
  report_.last_press = press_.report();
  if (press_status == MotionStatus::kSucceeded) {
    ++report_.presses;
    return;
  }
  std::ostringstream reason;
  reason << "the press to pitch " << press_target_ << " rad before interval " << press_interval_
         << " failed: " << press_.report().reason;
  finish(ReorientationExecutionResult::kPressFailed, reason.str());
}

void ReorientationExecution::halt() {
  if (status_ != MotionStatus::kRunning) return;
  const bool was_pressing = pressing();
  press_.halt();
  stopHand();
  if (was_pressing) {
    report_.last_press = press_.report();
    report_.seconds = seconds_before_press_ + press_.report().seconds;
  }
  std::ostringstream reason;
  reason << "halted " << (was_pressing ? "during a surface press" : "while rolling") << " at "
         << tracker_.elapsed() << " s of " << tracker_.plan().motionDuration()
         << " s of motion, after " << report_.presses << " presses";
  report_.result = ReorientationExecutionResult::kHalted;
  report_.reason = reason.str();
  status_ = MotionStatus::kHalted;
}

void ReorientationExecution::stopHand() {
  grasper_->commandJointRates(robot::JointRates{});
  grasper_->commandFlangeTwist(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
}

void ReorientationExecution::finish(ReorientationExecutionResult result,
                                    const std::string& reason) {
  report_.result = result;
  report_.reason = reason;
  status_ = result == ReorientationExecutionResult::kCompleted ? MotionStatus::kSucceeded
                                                               : MotionStatus::kFailed;
}

}  // namespace tactex::control
