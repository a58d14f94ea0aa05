// Follows a ReorientationPlan tick by tick: the plan's rates as feedforward, plus feedback on
// the error between the planned orientation and the caller's estimate, realised by rolling
// and the wrist only (the pitch stays where the plan put it). Large pitch changes are handed
// back to the caller, who performs them with a surface press; when the estimate drifts too far
// from the plan the tracker asks for a replan (ReorientationPlanner with this plan as warm
// start).
#pragma once

#include <Eigen/Geometry>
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
  std::optional<double> press_to_pitch;  // set: do a surface-press pitch change first
  double tracking_error = 0.0;           // rad, estimate to planned orientation
  bool replan = false;                   // drifted beyond replan_threshold
  bool finished = false;                 // the plan's motion time has elapsed
  int interval = 0;
};

class PlanTracker {
 public:
  // Throws robot::InvalidParameter for bad options.
  PlanTracker(GripperKinematics kinematics, PlanTrackerOptions options = {});

  // Starts following `plan` from its beginning. Throws std::invalid_argument on an empty
  // plan.
  void start(ReorientationPlan plan);

  // The command for now. `estimate` is flange <- object.
  [[nodiscard]] TrackingCommand update(const Eigen::Quaterniond& estimate,
                                       const robot::JointVector& joints) const;

  // Motion time passed under the last command (pitch changes under press do not count).
  void advance(double dt);

  [[nodiscard]] double elapsed() const { return elapsed_; }
  [[nodiscard]] const ReorientationPlan& plan() const { return plan_; }

 private:
  GripperKinematics kinematics_;
  PlanTrackerOptions options_;
  ReorientationPlan plan_;
  double elapsed_ = 0.0;
};

}  // namespace tactex::control
