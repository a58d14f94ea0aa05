// Executing a ReorientationPlan on the grasper as one stepwise motion: PlanTracker turns the
// plan and the caller's orientation estimate into roller and wrist rates each control period,
// with the rolling lever measured from the tactile maps of each reading, and the pitch changes
// it hands back are done by a SurfacePressMotion. When a roller shows no contact, or a contact
// lies on its map's rim, the contact may be outside the sensor's window, far round the roller,
// where the lever is well above what the maps or the finger readings suggest (the plan's
// lever, when it was made then): the lever is then the one the estimate's recent motion shows,
// else a guess (a rim contact's lower bound, else the last measured one, else the plan's).
// While it is a guess the execution follows at most guessed_lever_turn of the plan's rolling
// per period, so the object cannot fall far behind the plan before its motion shows the lever
// (a few periods). A contact leaving its window, and a press (which seats the object anew
// against rollers at another pitch), start that afresh: the lever of the periods before no
// longer holds. While rolling, the finger setpoints are kept grip.squeeze inside the
// fingers' readings: a non-round object's width at the contacts changes as it turns, and a
// setpoint left where the grasp began would let go of an object that has become narrower.
// When the plan's time is over the feedback holds its final orientation until the error
// rolling and the wrist can remove has settled. The caller ticks it once per control period with
// its newest estimate; halt() stops the rollers and the hand at once. Every execution ends: presses
// end by their own bounds, settling by its time limit, and the whole execution by
// ending.max_seconds.
//
// Orientations are flange <- object, as in the plan.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "tactex/control/gripper_kinematics.hpp"
#include "tactex/control/motion_status.hpp"
#include "tactex/control/plan_tracker.hpp"
#include "tactex/control/reorientation_plan.hpp"
#include "tactex/control/surface_press.hpp"
#include "tactex/robot/parameter_list.hpp"
#include "tactex/robot/roller_grasper.hpp"

namespace tactex::control {

// How an execution ends.
struct ReorientationEndOptions {
  // rad: before a press and after the plan's time the feedback holds the planned orientation
  // until the error rolling and the wrist can remove (all but its grasp-axis part) is below
  // this
  double settle_tolerance = 0.25 * M_PI / 180.0;
  double max_settle_time = 2.0;  // s of one hold before going on anyway
  double max_seconds = 120.0;    // s of grasper steps, presses included: then kTimedOut

  static const robot::ParameterList<ReorientationEndOptions>& parameters();
  void validate() const;  // throws robot::InvalidParameter naming the field
};

// The fingers while rolling.
struct GripOptions {
  double squeeze = 0.005;  // m of setpoint inside each finger's reading; 0 leaves them alone

  static const robot::ParameterList<GripOptions>& parameters();
  void validate() const;  // throws robot::InvalidParameter naming the field
};

struct ReorientationExecutionOptions {
  double period = 0.01;  // s per grasper step while rolling (presses step at press.period)
  // rad of the plan's rolling followed per period while the lever is a guess (see above)
  double guessed_lever_turn = 0.25 * M_PI / 180.0;
  PlanTrackerOptions tracking;
  SurfacePressOptions press;
  ReorientationEndOptions ending;
  GripOptions grip;

  // period and guessed_lever_turn (tracking, press, ending and grip describe themselves).
  static const robot::ParameterList<ReorientationExecutionOptions>& parameters();
  // Throws robot::InvalidParameter naming the field, here or in a nested struct;
  // press.pitch_tolerance must be below ReorientationPlan::kPressTolerance, or a settled
  // press could leave the pitch far enough off to ask for the same press again.
  void validate() const;
};

enum class ReorientationExecutionResult {
  kRunning,
  kCompleted,    // the plan's motion time has run out and the hold at its end settled (or
                 // ran out of time) with the estimate within the replan threshold
  kDrifted,      // the estimate left the plan by more than the replan threshold: replan
  kPressFailed,  // a surface press found no surface or did not settle (last_press says which)
  kHalted,       // stopped by halt()
  kTimedOut,     // ending.max_seconds passed before the plan was done (checked between presses)
};

struct ReorientationExecutionReport {
  ReorientationExecutionResult result = ReorientationExecutionResult::kRunning;
  std::string reason;           // one line with the numbers
  double final_error = 0.0;     // rad, the last estimate to the plan's final orientation
  double tracking_error = 0.0;  // rad, the last estimate to the planned orientation then
  int presses = 0;              // surface presses completed
  double seconds = 0.0;         // s of grasper steps, presses included
  double motion_seconds = 0.0;  // s of the plan's motion followed
  double settle_seconds = 0.0;  // s of holding the plan's orientation before presses and at its end
  int unmeasured_lever_ticks = 0;  // ticks (rolling or holding) the tactile maps gave no lever
  SurfacePressReport last_press;
  [[nodiscard]] bool success() const { return result == ReorientationExecutionResult::kCompleted; }
};

class ReorientationExecution {
 public:
  // Throws robot::InvalidParameter for bad options.
  explicit ReorientationExecution(GripperKinematics kinematics,
                                  ReorientationExecutionOptions options = {});
  ~ReorientationExecution();
  ReorientationExecution(ReorientationExecution&&) noexcept;
  ReorientationExecution& operator=(ReorientationExecution&&) noexcept;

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
  struct LeverState;
  struct Lever {
    double value = 0.0;  // m
    bool known = false;  // measured from the maps or from the motion, not a guess
  };

  void tickPress();
  void stepRates(const robot::JointRates& rates);
  // The lever for this tick (see the header comment), updating the motion fit with the last
  // rolling period.
  Lever currentLever(const Eigen::Quaterniond& estimate, const robot::SensorFrame& frame);
  void keepGrip(const robot::SensorFrame& frame);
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
  double hold_seconds_ = 0.0;  // of the current hold before a press or at the end
  std::unique_ptr<LeverState> lever_;
};

}  // namespace tactex::control
