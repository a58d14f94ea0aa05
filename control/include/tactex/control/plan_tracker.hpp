// Follows a ReorientationPlan tick by tick: the plan's motion as feedforward, plus feedback on
// the error between the planned orientation and the caller's estimate, realised by rolling
// and the wrist only (the pitch stays where the plan put it). Large pitch changes are handed
// back to the caller, who performs them with a surface press; when the estimate drifts too far
// from the plan the tracker asks for a replan (ReorientationPlanner with this plan as warm
// start).
//
// The plan's rolling is a rotation about the roller axis at the rate r / (2 d) times the roll
// sum, with the d the plan assumed. The feedforward turns the planned object rate into roll
// rates with the lever the caller measures now (the contact half-separation changes as a
// non-round object turns), so the plan's path is followed whatever the lever. When feedforward
// and feedback together exceed a rate limit, the feedforward is slowed first and the command
// says by how much (time_scale): advancing the plan's clock by that share of each period keeps
// the reference where the slowed object is instead of running away from it. Given the control
// period, the share is also cut so that a period does not roll past the next press or the
// plan's end: the rolling before a press or at the end is exactly the plan's.
#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <optional>

#include "tactex/control/gripper_kinematics.hpp"
#include "tactex/control/reorientation_plan.hpp"
#include "tactex/robot/joints.hpp"
#include "tactex/robot/parameter_list.hpp"

namespace tactex::control {

struct PlanTrackerOptions {
  double feedback_gain = 3.0;                    // 1/s per radian of tracking error
  double replan_threshold = 5.0 * M_PI / 180.0;  // rad
  double pitch_gain = 10.0;                      // 1/s, small pitch corrections while free

  static const robot::ParameterList<PlanTrackerOptions>& parameters();
  void validate() const;  // throws robot::InvalidParameter naming the field
};

struct TrackingCommand {
  robot::JointRates rates;
  // Set: do a surface-press pitch change first. The rates then only hold the planned
  // orientation before the press (feedback, pitch still), for a caller that settles first.
  std::optional<double> press_to_pitch;
  double tracking_error = 0.0;  // rad, estimate to planned orientation
  // rad, the part of the error rolling and the wrist can remove at the current pitch (all but
  // its grasp-axis component, which needs a pitch change under press)
  double correctable_error = 0.0;
  bool replan = false;      // drifted beyond replan_threshold
  bool finished = false;    // the plan's motion time has elapsed (rates then hold its end)
  double time_scale = 1.0;  // share of the plan's rates the command follows, in [0, 1]
  int interval = 0;
};

class PlanTracker {
 public:
  // Throws robot::InvalidParameter for bad options.
  PlanTracker(GripperKinematics kinematics, PlanTrackerOptions options = {});

  // Starts following `plan` from its beginning. Throws std::invalid_argument on an empty
  // plan.
  void start(ReorientationPlan plan);

  // The command for now. `estimate` is flange <- object; `half_separation` the rolling lever
  // measured now (m), which the feedforward and the feedback divide by; `period` (s) the time
  // the command will be held, or 0 when not known. Given the period, `max_rolling_turn` (rad)
  // caps the plan's rolling the command follows in it (time_scale is cut to match): a caller
  // whose lever is a guess rolls little until the object's motion has shown the lever, since
  // a wrong lever leaves the object behind (or ahead of) the plan by the share it is off. Once
  // the plan's time has run out the command is feedback toward the plan's final orientation
  // (finished set). Throws std::invalid_argument for a lever that is not positive, a negative
  // period or a max_rolling_turn that is not positive.
  [[nodiscard]] TrackingCommand update(
      const Eigen::Quaterniond& estimate, const robot::JointVector& joints, double half_separation,
      double period = 0.0, double max_rolling_turn = std::numeric_limits<double>::infinity()) const;
  // The same with the lever the plan assumed.
  [[nodiscard]] TrackingCommand update(const Eigen::Quaterniond& estimate,
                                       const robot::JointVector& joints) const;

  // Plan time passed under the last command (pitch changes under press do not count): a
  // period times the command's time_scale.
  void advance(double dt);

  [[nodiscard]] double elapsed() const { return elapsed_; }
  [[nodiscard]] const ReorientationPlan& plan() const { return plan_; }

 private:
  [[nodiscard]] double feedforwardShare(const robot::JointRates& feedforward,
                                        const robot::JointRates& feedback) const;
  // The interval elapsed_ is in; a time within rounding of an interval's start counts as in it.
  [[nodiscard]] int currentInterval() const;
  // Plan time at which the current run of intervals without a press ends (the next press or the
  // plan's end).
  [[nodiscard]] double nextStop(int interval) const;

  GripperKinematics kinematics_;
  PlanTrackerOptions options_;
  ReorientationPlan plan_;
  double elapsed_ = 0.0;
};

}  // namespace tactex::control
