#include "tactex/control/reorientation_execution.hpp"

#include <algorithm>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "lever_from_motion.hpp"
#include "tactex/control/grasp_width.hpp"
#include "tactex/geometry/so3.hpp"

namespace tactex::control {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
// s, memory of the lever fit from the estimate's motion: a few control periods, short against
// the time a non-round object takes to change its lever by much.
constexpr double kLeverMemory = 0.02;

double rollSum(const robot::JointVector& joints) {
  return joints[robot::kLeftRoll] + joints[robot::kRightRoll];
}

}  // namespace

struct ReorientationExecution::LeverState {
  detail::LeverFromMotion from_motion{kLeverMemory};
  bool rolled_last_tick = false;  // the previous tick was a rolling or settling step
  Eigen::Matrix3d last_in_hand = Eigen::Matrix3d::Identity();
  robot::JointVector last_joints = robot::JointVector::Zero();
  std::optional<double> last_measured;
  bool maps_measured_last_tick = false;
};

const robot::ParameterList<ReorientationExecutionOptions>&
ReorientationExecutionOptions::parameters() {
  using O = ReorientationExecutionOptions;
  static const robot::ParameterList<O> list = [] {
    robot::ParameterList<O> built("ReorientationExecutionOptions");
    built
        .real("period", &O::period, "s", robot::ValueRange::positive(),
              "control period while rolling")
        .real("guessed_lever_turn", &O::guessed_lever_turn, "rad", robot::ValueRange::positive(),
              "plan's rolling followed per period while the lever is not measured");
    return built;
  }();
  return list;
}

const robot::ParameterList<ReorientationEndOptions>& ReorientationEndOptions::parameters() {
  using robot::ValueRange;
  using O = ReorientationEndOptions;
  static const robot::ParameterList<O> list = [] {
    robot::ParameterList<O> built("ReorientationEndOptions");
    built
        .real("settle_tolerance", &O::settle_tolerance, "rad", ValueRange::positive(),
              "correctable error at which a hold (before a press, at the end) stops")
        .real("max_settle_time", &O::max_settle_time, "s", ValueRange::nonNegative(),
              "longest hold before a press or at the end")
        .real("max_seconds", &O::max_seconds, "s", ValueRange::positive(),
              "time limit of one execution, presses included");
    return built;
  }();
  return list;
}

void ReorientationEndOptions::validate() const {
  parameters().validate(*this);
}

const robot::ParameterList<GripOptions>& GripOptions::parameters() {
  using O = GripOptions;
  static const robot::ParameterList<O> list = [] {
    robot::ParameterList<O> built("GripOptions");
    built.real("squeeze", &O::squeeze, "m", robot::ValueRange::nonNegative(),
               "finger setpoint inside each finger's reading while rolling (0: leave them)");
    return built;
  }();
  return list;
}

void GripOptions::validate() const {
  parameters().validate(*this);
}

void ReorientationExecutionOptions::validate() const {
  parameters().validate(*this);
  tracking.validate();
  press.validate();
  ending.validate();
  grip.validate();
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
    : options_(options),
      tracker_(kinematics, options_.tracking),
      lever_(std::make_unique<LeverState>()) {
  options_.validate();
}

ReorientationExecution::~ReorientationExecution() = default;
ReorientationExecution::ReorientationExecution(ReorientationExecution&&) noexcept = default;
ReorientationExecution& ReorientationExecution::operator=(ReorientationExecution&&) noexcept =
    default;

void ReorientationExecution::start(robot::RollerGrasper& grasper, ReorientationPlan plan) {
  tracker_.start(std::move(plan));
  grasper_ = &grasper;
  press_ = SurfacePressMotion();
  report_ = ReorientationExecutionReport();
  seconds_before_press_ = 0.0;
  hold_seconds_ = 0.0;
  *lever_ = LeverState();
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
  std::ostringstream reason;
  if (report_.seconds >= options_.ending.max_seconds) {
    stopHand();
    reason << "timed out: " << report_.seconds << " s (limit " << options_.ending.max_seconds
           << " s) at " << tracker_.elapsed() << " s of " << tracker_.plan().motionDuration()
           << " s of motion, after " << report_.presses << " presses";
    finish(ReorientationExecutionResult::kTimedOut, reason.str());
    return status_;
  }
  const robot::SensorFrame& frame = grasper_->latest();
  const Lever lever = currentLever(estimate, frame);
  const TrackingCommand command = tracker_.update(
      estimate, frame.joints, lever.value, options_.period,
      lever.known ? std::numeric_limits<double>::infinity() : options_.guessed_lever_turn);
  report_.tracking_error = command.tracking_error;
  report_.final_error =
      estimate.normalized().angularDistance(tracker_.plan().object_in_flange.back());
  report_.motion_seconds = tracker_.elapsed();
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
    const bool settled = command.correctable_error <= options_.ending.settle_tolerance;
    if (settled || hold_seconds_ >= options_.ending.max_settle_time) {
      stopHand();
      reason << "completed: " << tracker_.plan().motionDuration() << " s of motion, "
             << report_.settle_seconds << " s holding its end" << (settled ? "" : " (unsettled)")
             << " and " << report_.presses << " presses in " << report_.seconds
             << " s; the estimate ends " << report_.final_error * kRadToDeg
             << " deg from the plan's final orientation";
      finish(ReorientationExecutionResult::kCompleted, reason.str());
      return status_;
    }
    stepRates(command.rates);
    hold_seconds_ += options_.period;
    report_.settle_seconds += options_.period;
    return status_;
  }
  if (command.press_to_pitch) {
    // Settle first: an error left about this segment's roller axis would be turned out of the
    // reach of rolling and the wrist by the next segment's rolling about another axis.
    const bool settled = command.correctable_error <= options_.ending.settle_tolerance;
    if (!settled && hold_seconds_ < options_.ending.max_settle_time) {
      stepRates(command.rates);
      hold_seconds_ += options_.period;
      report_.settle_seconds += options_.period;
      return status_;
    }
    hold_seconds_ = 0.0;
    lever_->rolled_last_tick = false;
    lever_->from_motion.reset();
    press_target_ = *command.press_to_pitch;
    press_interval_ = command.interval;
    seconds_before_press_ = report_.seconds;
    press_.start(*grasper_, press_target_, options_.press);
    tickPress();  // this tick's step
    return status_;
  }
  stepRates(command.rates);
  tracker_.advance(options_.period * command.time_scale);
  report_.motion_seconds = tracker_.elapsed();
  return status_;
}

ReorientationExecution::Lever ReorientationExecution::currentLever(
    const Eigen::Quaterniond& estimate, const robot::SensorFrame& frame) {
  LeverState& state = *lever_;
  const Eigen::Matrix3d in_hand = geometry::rotationAboutZ(-frame.joints[robot::kWrist]) *
                                  estimate.normalized().toRotationMatrix();
  if (state.rolled_last_tick) {
    const double pitch =
        0.25 * (state.last_joints[robot::kLeftPitch] + state.last_joints[robot::kRightPitch] +
                frame.joints[robot::kLeftPitch] + frame.joints[robot::kRightPitch]);
    state.from_motion.observe(state.last_in_hand, in_hand, pitch,
                              rollSum(frame.joints) - rollSum(state.last_joints),
                              grasper_->model().roller_radius, options_.period);
  }
  state.last_in_hand = in_hand;
  state.last_joints = frame.joints;
  const MeasuredLever maps = measureLever(grasper_->model(), frame);
  const bool maps_measured_last_tick = std::exchange(state.maps_measured_last_tick, false);
  if (const std::optional<double> measured = maps.trusted()) {
    state.last_measured = measured;
    state.maps_measured_last_tick = true;
    return {*measured, true};
  }
  ++report_.unmeasured_lever_ticks;
  // A contact that has just left its window has moved far round the roller: the lever of the
  // periods before no longer holds.
  if (maps_measured_last_tick) state.from_motion.reset();
  if (const std::optional<double> seen = state.from_motion.lever()) return {*seen, true};
  // A contact on a map's rim gives a lower bound of the lever, nearer to it than one measured
  // before the object turned on.
  if (maps.lever) return {*maps.lever, false};
  return {state.last_measured.value_or(tracker_.plan().half_separation), false};
}

void ReorientationExecution::keepGrip(const robot::SensorFrame& frame) {
  if (!(options_.grip.squeeze > 0.0)) return;
  const robot::JointLimits& limits = grasper_->model().limits;
  for (robot::Side side : robot::kBothSides) {
    const double reading = frame.joints[robot::fingerJoint(side)];
    grasper_->commandFingerSetpoint(
        side, std::clamp(reading - options_.grip.squeeze, limits.finger_min, limits.finger_max));
  }
}

void ReorientationExecution::stepRates(const robot::JointRates& rates) {
  keepGrip(grasper_->latest());
  lever_->rolled_last_tick = true;
  grasper_->commandJointRates(rates);
  grasper_->step(options_.period);
  report_.seconds += options_.period;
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
