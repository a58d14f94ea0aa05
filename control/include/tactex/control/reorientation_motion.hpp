// Reorienting the grasped object to a target as one stepwise motion: plan with
// ReorientationPlanner, follow the plan with ReorientationExecution, and when an execution ends
// with the estimate farther from the target than goal_tolerance (it drifted, or timed out),
// plan again from where the estimate is. Ends when the estimate is within goal_tolerance, or
// with the reason it could not get there (no plan, a press failed, out of plans or time).
//
// Planning runs inside start() and inside the tick that ends an execution (Ipopt, tens of
// milliseconds). Each plan assumes the lever measured from the newest reading's tactile maps,
// or the caller's half_separation when a roller shows no contact. Orientations are
// flange <- object.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "tactex/control/motion_status.hpp"
#include "tactex/control/reorientation_execution.hpp"
#include "tactex/control/reorientation_planner.hpp"
#include "tactex/robot/parameter_list.hpp"
#include "tactex/robot/roller_grasper.hpp"

namespace tactex::control {

struct ReorientationMotionOptions {
  double goal_tolerance = 2.0 * M_PI / 180.0;  // rad, done when the estimate is this close
  int max_plans = 3;                           // plans in one motion
  double max_seconds = 180.0;                  // s of grasper steps for the whole motion
  // A plan without a press may end this share of goal_tolerance from the target (the rest is
  // the execution's).
  double plan_tolerance_share = 0.5;
  TrajectoryOptions trajectory;
  ReorientationExecutionOptions execution;

  // The scalar fields above (trajectory and execution describe themselves).
  static const robot::ParameterList<ReorientationMotionOptions>& parameters();
  void validate() const;  // throws robot::InvalidParameter naming the field
};

enum class ReorientationMotionResult {
  kRunning,
  kReached,      // the estimate is within goal_tolerance of the target
  kNoPlan,       // the planner found no plan (last_plan says why)
  kPressFailed,  // a surface press failed (last_execution says which)
  kOutOfPlans,   // max_plans plans were followed and the target is still farther
  kTimedOut,     // max_seconds passed
  kHalted,       // stopped by halt()
};

struct ReorientationMotionReport {
  ReorientationMotionResult result = ReorientationMotionResult::kRunning;
  std::string reason;          // one line with the numbers
  int plans = 0;               // plans followed (or being followed)
  int presses = 0;             // surface presses completed
  double seconds = 0.0;        // s of grasper steps
  double solve_seconds = 0.0;  // s of wall clock in the planner
  double final_error = 0.0;    // rad, the last estimate to the target
  ReorientationPlanOutcome last_plan;
  ReorientationExecutionReport last_execution;
  [[nodiscard]] bool success() const { return result == ReorientationMotionResult::kReached; }
};

class ReorientationMotion {
 public:
  // Throws robot::InvalidParameter for bad options or model.
  explicit ReorientationMotion(robot::GripperModel model, ReorientationMotionOptions options = {});

  // Plans from `estimate` to `target` (no grasper step) and starts following the plan; already
  // within goal_tolerance, it succeeds at once. `half_separation` (m) is the lever a plan
  // assumes when the tactile maps give none. Throws std::invalid_argument on a non-finite
  // orientation or a lever that is not positive. `grasper` must outlive the motion.
  void start(robot::RollerGrasper& grasper, const Eigen::Quaterniond& target,
             const Eigen::Quaterniond& estimate, double half_separation);
  // The same, following `first_plan` (made by planRequest's request, say, ahead of time) as
  // the motion's first plan instead of planning it here. Throws std::invalid_argument also for
  // a plan without intervals.
  void start(robot::RollerGrasper& grasper, const Eigen::Quaterniond& target,
             const Eigen::Quaterniond& estimate, double half_separation,
             const ReorientationPlan& first_plan);

  // The request the motion plans with from `estimate` at reading `frame`: the lever measured
  // from the frame's tactile maps (else `half_separation`), the plan tolerance of the options.
  [[nodiscard]] ReorientationRequest planRequest(const robot::SensorFrame& frame,
                                                 const Eigen::Quaterniond& target,
                                                 const Eigen::Quaterniond& estimate,
                                                 double half_separation) const;
  [[nodiscard]] const ReorientationPlanner& planner() const { return planner_; }

  // One control period: at most one grasper step. `estimate` is the caller's flange <- object
  // orientation as of grasper.latest(). Ticking a finished motion changes nothing; throws
  // std::logic_error before start.
  MotionStatus tick(const Eigen::Quaterniond& estimate);

  // Stops at once (a press under way included); does nothing when not running.
  void halt();

  [[nodiscard]] MotionStatus status() const { return status_; }
  [[nodiscard]] const ReorientationMotionReport& report() const { return report_; }
  // True while a surface press is under way (the object does not follow the pitch then).
  [[nodiscard]] bool pressing() const { return execution_.pressing(); }

 private:
  void begin(robot::RollerGrasper& grasper, const Eigen::Quaterniond& target,
             const Eigen::Quaterniond& estimate, double half_separation);
  // Plans from `estimate` and starts its execution, or finishes the motion.
  void planAndStart(const Eigen::Quaterniond& estimate);
  void follow(const ReorientationPlan& plan);
  void afterExecution(const Eigen::Quaterniond& estimate);
  void finish(ReorientationMotionResult result, const std::string& reason);

  robot::GripperModel model_;
  ReorientationMotionOptions options_;
  ReorientationPlanner planner_;
  ReorientationExecution execution_;
  robot::RollerGrasper* grasper_ = nullptr;
  Eigen::Quaterniond target_ = Eigen::Quaterniond::Identity();
  double half_separation_ = 0.0;
  MotionStatus status_ = MotionStatus::kIdle;
  ReorientationMotionReport report_;
};

}  // namespace tactex::control
