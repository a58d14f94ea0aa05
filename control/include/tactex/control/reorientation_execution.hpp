// Executing a ReorientationPlan on the grasper as one stepwise motion: PlanTracker turns the
// plan and the caller's orientation estimate into roller and wrist rates each control period,
// and the pitch changes it hands back are done by a SurfacePressMotion. The caller ticks it
// once per control period with its newest estimate; halt() stops the rollers and the hand at
// once.
//
// Orientations are flange <- object, as in the plan.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "tactex/control/gripper_kinematics.hpp"
#include "tactex/control/motion_status.hpp"
#include "tactex/control/plan_tracker.hpp"
#include "tactex/control/reorientation_plan.hpp"
#include "tactex/control/surface_press.hpp"
#include "tactex/robot/parameter_list.hpp"
#include "tactex/robot/roller_grasper.hpp"

namespace tactex::control {

struct ReorientationExecutionOptions {
  double period = 0.01;  // s per grasper step while rolling (presses step at press.period)
  PlanTrackerOptions tracking;
  SurfacePressOptions press;

  // period (tracking and press describe themselves).
  static const robot::ParameterList<ReorientationExecutionOptions>& parameters();
  // Throws robot::InvalidParameter naming the field, here or in tracking or press;
  // press.pitch_tolerance must be below ReorientationPlan::kPressTolerance, or a settled
  // press could leave the pitch far enough off to ask for the same press again.
  void validate() const;
};

enum class ReorientationExecutionResult {
  kRunning,
  kCompleted,    // the plan's motion time has run out with the estimate within the replan
                 // threshold of the planned orientation
  kDrifted,      // the estimate left the plan by more than the replan threshold: replan
  kPressFailed,  // a surface press found no surface or did not settle (last_press says which)
  kHalted,       // stopped by halt()
};

struct ReorientationExecutionReport {
  ReorientationExecutionResult result = ReorientationExecutionResult::kRunning;
  std::string reason;           // one line with the numbers
  double final_error = 0.0;     // rad, the last estimate to the plan's final orientation
  double tracking_error = 0.0;  // rad, the last estimate to the planned orientation then
  int presses = 0;              // surface presses completed
  double seconds = 0.0;         // s of grasper steps, presses included
  double motion_seconds = 0.0;  // s of the plan's motion followed
  SurfacePressReport last_press;
  [[nodiscard]] bool success() const { return result == ReorientationExecutionResult::kCompleted; }
};

class ReorientationExecution {
 public:
  // Throws robot::InvalidParameter for bad options.
  explicit ReorientationExecution(GripperKinematics kinematics,
                                  ReorientationExecutionOptions options = {});

  // Starts following `plan` from its beginning: commands zero joint rates and flange twist
  // (no step). Throws std::invalid_argument for a plan without intervals or states; the
  // execution is then unchanged. `grasper` must outlive the execution.
  void start(robot::RollerGrasper& grasper, ReorientationPlan plan);

  // Advances by one control period: at most one grasper step. `estimate` is the caller's
  // flange <- object orientation as of grasper.latest(); it is not used while a press runs
  // (the object rests on the surface then). Ticking a finished execution changes nothing and
  // returns its final status; throws std::logic_error before start.
  MotionStatus tick(const Eigen::Quaterniond& estimate);

  // Stops a running execution at once, a press under way included: zero joint rates and zero
  // flange twist are commanded before halt() returns. Does nothing when not running.
  void halt();

  [[nodiscard]] MotionStatus status() const { return status_; }
  [[nodiscard]] const ReorientationExecutionReport& report() const { return report_; }
  // The plan being followed (a warm start for the replan after kDrifted).
  [[nodiscard]] const ReorientationPlan& plan() const { return tracker_.plan(); }
  // True while a surface press is under way: the rollers' pitch does not drag the object then
  // (an odometry update should pass pitch_drags_object = false).
  [[nodiscard]] bool pressing() const { return press_.status() == MotionStatus::kRunning; }

 private:
  void tickPress();
  void stopHand();
  void finish(ReorientationExecutionResult result, const std::string& reason);

  ReorientationExecutionOptions options_;
  PlanTracker tracker_;
  SurfacePressMotion press_;
  robot::RollerGrasper* grasper_ = nullptr;
  MotionStatus status_ = MotionStatus::kIdle;
  ReorientationExecutionReport report_;
  double seconds_before_press_ = 0.0;
  double press_target_ = 0.0;
  int press_interval_ = 0;
};

}  // namespace tactex::control
