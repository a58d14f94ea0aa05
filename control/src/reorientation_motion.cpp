#include "tactex/control/reorientation_motion.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "tactex/control/grasp_width.hpp"

namespace tactex::control {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

ReorientationExecutionOptions executionOptions(const ReorientationMotionOptions& options) {
  options.validate();
  return options.execution;
}

}  // namespace

const robot::ParameterList<ReorientationMotionOptions>& ReorientationMotionOptions::parameters() {
  using robot::ValueRange;
  using O = ReorientationMotionOptions;
  static const robot::ParameterList<O> list = [] {
    robot::ParameterList<O> built("ReorientationMotionOptions");
    built
        .real("goal_tolerance", &O::goal_tolerance, "rad", ValueRange::leftOpen(0.0, M_PI),
              "estimate-to-target angle at which the motion is done")
        .integer("max_plans", &O::max_plans, "", ValueRange::atLeast(1),
                 "plans one motion may follow")
        .real("max_seconds", &O::max_seconds, "s", ValueRange::positive(),
              "time limit of the whole motion")
        .real("plan_tolerance_share", &O::plan_tolerance_share, "", ValueRange::closed(0.0, 1.0),
              "share of goal_tolerance a plan without a press may leave");
    return built;
  }();
  return list;
}

void ReorientationMotionOptions::validate() const {
  parameters().validate(*this);
  trajectory.validate();
  execution.validate();
}

ReorientationMotion::ReorientationMotion(robot::GripperModel model,
                                         ReorientationMotionOptions options)
    : model_(model),
      options_(options),
      planner_(model, options.trajectory),
      execution_(GripperKinematics(model), executionOptions(options)) {}

void ReorientationMotion::start(robot::RollerGrasper& grasper, const Eigen::Quaterniond& target,
                                const Eigen::Quaterniond& estimate, double half_separation) {
  begin(grasper, target, estimate, half_separation);
  planAndStart(estimate);
}

void ReorientationMotion::start(robot::RollerGrasper& grasper, const Eigen::Quaterniond& target,
                                const Eigen::Quaterniond& estimate, double half_separation,
                                const ReorientationPlan& first_plan) {
  if (first_plan.intervalCount() == 0) {
    throw std::invalid_argument("ReorientationMotion::start: the first plan has no intervals");
  }
  begin(grasper, target, estimate, half_separation);
  report_.final_error = estimate.normalized().angularDistance(target_);
  ++report_.plans;
  follow(first_plan);
}

ReorientationRequest ReorientationMotion::planRequest(const robot::SensorFrame& frame,
                                                      const Eigen::Quaterniond& target,
                                                      const Eigen::Quaterniond& estimate,
                                                      double half_separation) const {
  ReorientationRequest request;
  request.start = estimate.normalized();
  request.target = target.normalized();
  request.joints = frame.joints;
  request.half_separation = measuredHalfSeparation(model_, frame).value_or(half_separation);
  request.tolerance = options_.plan_tolerance_share * options_.goal_tolerance;
  return request;
}

void ReorientationMotion::begin(robot::RollerGrasper& grasper, const Eigen::Quaterniond& target,
                                const Eigen::Quaterniond& estimate, double half_separation) {
  if (!target.coeffs().allFinite() || target.norm() < 0.5 || !estimate.coeffs().allFinite() ||
      estimate.norm() < 0.5) {
    throw std::invalid_argument("ReorientationMotion::start: target or estimate is not a rotation");
  }
  if (!std::isfinite(half_separation) || half_separation <= 0.0) {
    std::ostringstream message;
    message << "ReorientationMotion::start: half_separation must be positive, got "
            << half_separation;
    throw std::invalid_argument(message.str());
  }
  grasper_ = &grasper;
  target_ = target.normalized();
  half_separation_ = half_separation;
  report_ = ReorientationMotionReport();
  status_ = MotionStatus::kRunning;
}

MotionStatus ReorientationMotion::tick(const Eigen::Quaterniond& estimate) {
  if (grasper_ == nullptr) throw std::logic_error("ReorientationMotion::tick before start");
  if (status_ != MotionStatus::kRunning) return status_;
  report_.final_error = estimate.normalized().angularDistance(target_);
  if (execution_.tick(estimate) != MotionStatus::kRunning) afterExecution(estimate);
  return status_;
}

void ReorientationMotion::afterExecution(const Eigen::Quaterniond& estimate) {
  const ReorientationExecutionReport& done = execution_.report();
  report_.last_execution = done;
  report_.presses += done.presses;
  report_.seconds += done.seconds;
  report_.final_error = estimate.normalized().angularDistance(target_);
  std::ostringstream reason;
  if (done.result == ReorientationExecutionResult::kPressFailed) {
    reason << "press failed in plan " << report_.plans << ": " << done.reason;
    finish(ReorientationMotionResult::kPressFailed, reason.str());
    return;
  }
  planAndStart(estimate);
}

void ReorientationMotion::planAndStart(const Eigen::Quaterniond& estimate) {
  const double error = estimate.normalized().angularDistance(target_);
  report_.final_error = error;
  std::ostringstream reason;
  if (error <= options_.goal_tolerance) {
    reason << "reached: " << error * kRadToDeg << " deg from the target after " << report_.plans
           << " plans, " << report_.presses << " presses and " << report_.seconds << " s";
    finish(ReorientationMotionResult::kReached, reason.str());
    return;
  }
  if (report_.plans >= options_.max_plans) {
    reason << "out of plans: " << report_.plans << " plans followed, still " << error * kRadToDeg
           << " deg from the target (goal " << options_.goal_tolerance * kRadToDeg
           << " deg); the last execution: " << report_.last_execution.reason;
    finish(ReorientationMotionResult::kOutOfPlans, reason.str());
    return;
  }
  if (report_.seconds >= options_.max_seconds) {
    reason << "timed out: " << report_.seconds << " s (limit " << options_.max_seconds
           << " s), still " << error * kRadToDeg << " deg from the target after " << report_.plans
           << " plans";
    finish(ReorientationMotionResult::kTimedOut, reason.str());
    return;
  }
  const ReorientationRequest request =
      planRequest(grasper_->latest(), target_, estimate, half_separation_);
  ReorientationPlanOutcome planned = planner_.plan(request);
  report_.solve_seconds += planned.solve_seconds;
  report_.last_plan = planned;
  if (!planned.success()) {
    reason << "no plan after " << report_.plans << " plans, " << error * kRadToDeg
           << " deg from the target: " << planned.reason;
    finish(ReorientationMotionResult::kNoPlan, reason.str());
    return;
  }
  ++report_.plans;
  follow(*planned.plan);
}

void ReorientationMotion::follow(const ReorientationPlan& plan) {
  // The execution may use what is left of the motion's time.
  ReorientationExecutionOptions execution = options_.execution;
  execution.ending.max_seconds =
      std::min(execution.ending.max_seconds, options_.max_seconds - report_.seconds);
  execution_ = ReorientationExecution(GripperKinematics(model_), execution);
  execution_.start(*grasper_, plan);
}

void ReorientationMotion::halt() {
  if (status_ != MotionStatus::kRunning) return;
  execution_.halt();
  const ReorientationExecutionReport& done = execution_.report();
  report_.last_execution = done;
  report_.presses += done.presses;
  report_.seconds += done.seconds;
  std::ostringstream reason;
  reason << "halted in plan " << report_.plans << ": " << done.reason;
  report_.result = ReorientationMotionResult::kHalted;
  report_.reason = reason.str();
  status_ = MotionStatus::kHalted;
}

void ReorientationMotion::finish(ReorientationMotionResult result, const std::string& reason) {
  report_.result = result;
  report_.reason = reason;
  status_ = result == ReorientationMotionResult::kReached ? MotionStatus::kSucceeded
                                                          : MotionStatus::kFailed;
}

}  // namespace tactex::control
