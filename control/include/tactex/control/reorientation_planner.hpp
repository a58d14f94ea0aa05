// Optimal reorientation trajectories, solved with Ipopt.
//
// A plan rolls at one roller pitch at a time: its N intervals fall into segments of constant
// pitch, the first at the pitch the rollers have now, and every later one starts with a pitch
// change under surface press (at least 1.2 ReorientationPlan::kPressTolerance, so that the
// executor presses for it). A press costs a fixed time whatever its angle, so the number of
// presses is chosen by enumeration, not by the solver: each structure with 0, 1, ...
// presses.max_presses presses is a smooth problem of its own, and the cheapest plan found
// wins, each press charged presses.press_seconds. Seeds come in closed form: one roller axis
// and the wrist reach any target when the roller axis may be chosen, so the last segment and
// the wrist follow from the earlier segments' turns, which are taken from a grid.
//
// Each structure is solved by direct multiple shooting over the N intervals. Controls per
// interval: the roll-rate sum s_k and the wrist rate w_k; one pitch per segment; one interval
// length h for all. States at the knots: the hand <- object rotation, as a rotation vector in
// a chart about a reference trajectory (R_k = Exp(phi_k) * Rref_k). Within an interval the
// motion is integrated exactly on SO(3): R_{k+1} = Exp(h * rolling(p_k, s_k)) * R_k. The wrist
// angle is linear in the controls, wrist_N = wrist_0 + h * sum(w_k), and only its final value
// matters. Constraints: the defects of each step (log map), that wrist sum, the terminal
// orientation error Log(target^T * Rz(wrist_N) * R_N) (zero, or each component within
// tolerance / sqrt(3) when the request allows a plan without a press a final error), and each
// press's least change.
// Bounds: pitch limits, roll and wrist rate limits, the longest allowed duration. Objective:
// duration (rolling plus press pitching time), a small effort term, and a smoothed absolute
// value of every press's pitch change. The Jacobian is analytic and the Lagrangian Hessian
// exact (the analytic Jacobian differentiated once more with Eigen forward-mode automatic
// differentiation), both given to Ipopt with their sparse structure (README "Control notes":
// why not Ipopt's limited-memory Hessian).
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
  // rad, largest final error a plan without a press may leave (0: end on the target). Lets it
  // finish a small correction whose grasp-axis part only a press could remove; plans with a
  // press end on the target.
  double tolerance = 0.0;
};

// How many surface presses a plan may make and what one costs.
struct PressPlanningOptions {
  int max_presses = 2;          // pitch changes per plan (0 to 2)
  double press_seconds = 10.0;  // s one press takes (lowering, pitching, lifting)

  static const robot::ParameterList<PressPlanningOptions>& parameters();
  void validate() const;  // throws robot::InvalidParameter naming the field
};

struct TrajectoryOptions {
  int intervals = 40;                    // N
  double max_duration = 10.0;            // s of rolling and wrist motion
  double min_interval = 1e-3;            // s
  double rate_margin = 0.95;             // share of each rate limit a plan may use (feedback room)
  double time_weight = 1.0;              // per second
  double effort_weight = 0.05;           // per second at full rate
  double pitch_change_weight = 2.0;      // per radian of a press's pitch change
  double pitch_change_smoothing = 1e-2;  // rad, rounds |dp| at zero
  // rad, largest defect or terminal residual the solver may leave (capped by the planner at
  // half of terminal_tolerance / (intervals + 1), so the residuals cannot add up past it).
  double constraint_tolerance = 1e-8;
  double terminal_tolerance = 1e-6;  // rad, largest accepted planned final error
  int max_iterations = 400;          // per pitch structure
  PressPlanningOptions presses;

  // Every scalar field above, with unit and range (presses describes itself).
  static const robot::ParameterList<TrajectoryOptions>& parameters();
  // Throws robot::InvalidParameter (a std::invalid_argument) naming the first field out of
  // range (here or in presses), or min_interval when the intervals cannot fit in
  // max_duration.
  void validate() const;
};

enum class ReorientationPlanResult {
  kPlanned,       // a plan within the limits that ends within terminal_tolerance (plus the
                  // request's tolerance when it makes no press)
  kUnreachable,   // Ipopt found the target out of reach within the limits and max_duration
                  // for every pitch structure it solved
  kNotConverged,  // Ipopt stopped without a plan (iteration limit, numerical trouble)
};

// What a solve gave. A plan is only handed out when it is feasible: a failed solve is never
// replaced by a fallback plan.
struct ReorientationPlanOutcome {
  ReorientationPlanResult result = ReorientationPlanResult::kNotConverged;
  std::string reason;  // one line with the numbers
  std::optional<ReorientationPlan> plan;
  // Ipopt's return status and iterations for the plan (or, without a plan, for the structure
  // with the most presses that was solved)
  std::string solver_status;
  int iterations = 0;
  double solve_seconds = 0.0;   // all structures together
  int structures_solved = 0;    // pitch structures handed to Ipopt
  double terminal_error = 0.0;  // rad, the solver's last iterate to the target
  [[nodiscard]] bool success() const { return result == ReorientationPlanResult::kPlanned; }
};

class ReorientationPlanner {
 public:
  explicit ReorientationPlanner(robot::GripperModel model, TrajectoryOptions options = {});

  // Plans from request.start to request.target. `warm_start`, when given, seeds the structure
  // with as many presses as it had with its controls (it must have the same interval count):
  // replanning after drift starts from the previous plan. A target Ipopt cannot reach is an
  // outcome, not an error. Throws std::invalid_argument on bad input (a non-unit orientation,
  // non-finite joints, a non-positive half-separation, a tolerance outside [0, pi/2), a warm
  // start of another size) and std::runtime_error when Ipopt itself cannot be initialised.
  [[nodiscard]] ReorientationPlanOutcome plan(const ReorientationRequest& request,
                                              const ReorientationPlan* warm_start = nullptr) const;

  [[nodiscard]] const TrajectoryOptions& options() const { return options_; }
  [[nodiscard]] const robot::GripperModel& model() const { return model_; }

 private:
  robot::GripperModel model_;
  TrajectoryOptions options_;
};

}  // namespace tactex::control
