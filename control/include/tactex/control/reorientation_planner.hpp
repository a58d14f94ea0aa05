// Optimal reorientation trajectories, solved with Ipopt.
//
// Direct multiple shooting over N intervals. Controls per interval: the common roller pitch
// p_k, the roll-rate sum s_k and the wrist rate w_k; one interval length h for all. States at
// the knots: the hand <- object rotation, as a rotation vector in a chart about a reference
// trajectory (R_k = Exp(phi_k) * Rref_k). Within an interval the motion is integrated exactly
// on SO(3): R_{k+1} = Exp(h * rolling(p_k, s_k)) * R_k. The wrist angle is linear in the
// controls, wrist_N = wrist_0 + h * sum(w_k), and only its final value matters. Constraints:
// the defects of each step (log map), that wrist sum, and the terminal orientation error
// Log(target^T * Rz(wrist_N) * R_N) = 0. Bounds: pitch limits, roll and wrist rate limits, the
// longest allowed duration. Objective: duration (rolling plus pitch-change time), a small
// effort term, and a smoothed absolute value of every pitch change, because each one costs a
// surface press. The Jacobian is analytic and the Lagrangian Hessian exact (the analytic
// Jacobian differentiated once more with Eigen forward-mode automatic differentiation), both
// given to Ipopt with their sparse structure (README "Control notes": why not Ipopt's
// limited-memory Hessian).
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "tactex/control/reorientation_plan.hpp"
#include "tactex/robot/gripper_model.hpp"
#include "tactex/robot/joints.hpp"
#include "tactex/robot/parameter_list.hpp"

namespace tactex::control {

struct ReorientationRequest {
  Eigen::Quaterniond start = Eigen::Quaterniond::Identity();   // flange <- object, now
  Eigen::Quaterniond target = Eigen::Quaterniond::Identity();  // flange <- object, wanted
  robot::JointVector joints = robot::JointVector::Zero();      // current reading
  double half_separation = 0.02;  // m, from the belief's predicted width at the contacts
};

struct TrajectoryOptions {
  int intervals = 40;                // N
  double max_duration = 10.0;        // s of rolling and wrist motion
  double min_interval = 1e-3;        // s
  double rate_margin = 0.95;         // share of each rate limit a plan may use (feedback room)
  double time_weight = 1.0;          // per second
  double effort_weight = 0.05;       // per second at full rate
  double pitch_change_weight = 2.0;  // per radian of pitch change (surface press cost)
  // rad, rounds |dp| at zero. Changes well below it cost next to nothing, so a plan may
  // drift its pitch by a few milliradians between intervals; executors make such small
  // corrections without a press (see ReorientationPlan::pitchChanges).
  double pitch_change_smoothing = 1e-2;
  // rad, largest defect or terminal residual the solver may leave (capped by the planner at
  // half of terminal_tolerance / (intervals + 1), so the residuals cannot add up past it).
  double constraint_tolerance = 1e-8;
  double terminal_tolerance = 1e-6;  // rad, largest accepted planned final error
  int max_iterations = 400;

  // Every field above, with unit and range.
  static const robot::ParameterList<TrajectoryOptions>& parameters();
  // Throws robot::InvalidParameter (a std::invalid_argument) naming the first field out of
  // range, or min_interval when the intervals cannot fit in max_duration.
  void validate() const;
};

enum class ReorientationPlanResult {
  kPlanned,       // a plan within the limits that ends within terminal_tolerance
  kUnreachable,   // Ipopt found the target out of reach within the limits and max_duration
  kNotConverged,  // Ipopt stopped without a plan (iteration limit, numerical trouble)
};

// What a solve gave. A plan is only handed out when it is feasible: a failed solve is never
// replaced by a fallback plan.
struct ReorientationPlanOutcome {
  ReorientationPlanResult result = ReorientationPlanResult::kNotConverged;
  std::string reason;  // one line with the numbers
  std::optional<ReorientationPlan> plan;
  std::string solver_status;  // Ipopt's return status
  int iterations = 0;
  double solve_seconds = 0.0;
  double terminal_error = 0.0;  // rad, the solver's last iterate to the target
  [[nodiscard]] bool success() const { return result == ReorientationPlanResult::kPlanned; }
};

class ReorientationPlanner {
 public:
  explicit ReorientationPlanner(robot::GripperModel model, TrajectoryOptions options = {});

  // Plans from request.start to request.target. `warm_start`, when given, seeds the solver
  // with its controls (it must have the same interval count): replanning after drift starts
  // from the previous plan. A target Ipopt cannot reach is an outcome, not an error. Throws
  // std::invalid_argument on bad input (a non-unit orientation, non-finite joints, a
  // non-positive half-separation, a warm start of another size) and std::runtime_error when
  // Ipopt itself cannot be initialised.
  [[nodiscard]] ReorientationPlanOutcome plan(const ReorientationRequest& request,
                                              const ReorientationPlan* warm_start = nullptr) const;

  [[nodiscard]] const TrajectoryOptions& options() const { return options_; }
  [[nodiscard]] const robot::GripperModel& model() const { return model_; }

 private:
  robot::GripperModel model_;
  TrajectoryOptions options_;
};

}  // namespace tactex::control
