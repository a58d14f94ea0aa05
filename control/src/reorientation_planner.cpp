#include "tactex/control/reorientation_planner.hpp"

#include <IpIpoptApplication.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "reorientation_nlp.hpp"
#include "reorientation_seed.hpp"
#include "tactex/geometry/so3.hpp"

namespace tactex::control {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
// A planned pitch change is a press only when it exceeds the plan's press tolerance; planned
// changes keep a margin above it.
constexpr double kMinPressChange = 1.2 * ReorientationPlan::kPressTolerance;

std::string statusName(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "Unknown_Ipopt_Status";
}

void validateRequest(const ReorientationRequest& request) {
  if (!request.start.coeffs().allFinite() || request.start.norm() < 0.5) {
    throw std::invalid_argument("ReorientationRequest::start is not a finite unit quaternion");
  }
  if (!request.target.coeffs().allFinite() || request.target.norm() < 0.5) {
    throw std::invalid_argument("ReorientationRequest::target is not a finite unit quaternion");
  }
  if (!request.joints.allFinite()) {
    throw std::invalid_argument("ReorientationRequest::joints are not finite");
  }
  if (!std::isfinite(request.half_separation) || request.half_separation <= 0.0) {
    std::ostringstream message;
    message << "ReorientationRequest::half_separation must be positive, got "
            << request.half_separation;
    throw std::invalid_argument(message.str());
  }
  if (!std::isfinite(request.tolerance) || request.tolerance < 0.0 ||
      request.tolerance >= M_PI / 2) {
    std::ostringstream message;
    message << "ReorientationRequest::tolerance = " << request.tolerance
            << " rad, expected in [0, pi/2)";
    throw std::invalid_argument(message.str());
  }
}

// The segment of each interval, from the intervals each segment gets.
std::vector<int> segmentOf(const std::vector<int>& counts) {
  std::vector<int> segment_of;
  for (std::size_t s = 0; s < counts.size(); ++s)
    segment_of.insert(segment_of.end(), static_cast<std::size_t>(counts[s]), static_cast<int>(s));
  return segment_of;
}

// A previous plan as the seed of the structure it had: its segments (runs of one pitch) and
// controls, the first segment moved to the pitch the rollers have now.
struct WarmStructure {
  int presses = 0;
  std::vector<int> segment_of;
  std::vector<double> press_direction;
  detail::ShootingControls controls;
};
WarmStructure warmStructure(const detail::ShootingProblem& problem,
                            const ReorientationPlan& previous) {
  if (previous.intervalCount() != problem.intervals) {
    std::ostringstream message;
    message << "warm start has " << previous.intervalCount() << " intervals, the planner uses "
            << problem.intervals;
    throw std::invalid_argument(message.str());
  }
  WarmStructure warm;
  warm.press_direction.push_back(0.0);
  int segment = 0;
  for (int k = 0; k < problem.intervals; ++k) {
    if (k > 0 && previous.pitch[k] != previous.pitch[k - 1]) {
      ++segment;
      warm.press_direction.push_back(previous.pitch[k] > previous.pitch[k - 1] ? 1.0 : -1.0);
    }
    warm.segment_of.push_back(segment);
  }
  warm.presses = segment;
  warm.controls.interval =
      std::clamp(previous.interval, problem.interval_min, problem.interval_max);
  for (int k = 0; k < problem.intervals; ++k) {
    const double pitch = warm.segment_of[k] == 0 ? problem.initial_pitch : previous.pitch[k];
    warm.controls.pitch.push_back(std::clamp(pitch, problem.pitch_min, problem.pitch_max));
    warm.controls.roll_sum.push_back(
        std::clamp(previous.roll_sum_rate[k], -problem.roll_sum_max, problem.roll_sum_max));
    warm.controls.wrist_rate.push_back(
        std::clamp(previous.wrist_rate[k], -problem.wrist_rate_max, problem.wrist_rate_max));
  }
  return warm;
}

// Solver settings; README "Control notes" gives what each choice measured on the pairs of
// bench/trajectory_bench.cpp.
void configureSolver(Ipopt::IpoptApplication& app, const TrajectoryOptions& options) {
  Ipopt::OptionsList& list = *app.Options();
  list.SetIntegerValue("print_level", 0);
  list.SetStringValue("sb", "yes");
  // Feasibility is what the plan must get right. Defects add up along the plan at most
  // linearly (left-multiplying rotations preserves distance), so holding each of the N + 1
  // residuals to half of terminal_tolerance / (N + 1) keeps the re-integrated plan within
  // the terminal tolerance.
  const double feasibility = std::min(options.constraint_tolerance,
                                      0.5 * options.terminal_tolerance / (options.intervals + 1));
  list.SetNumericValue("constr_viol_tol", feasibility);
  // The overall optimality error only decides how close to the best duration the plan is;
  // 1e-6 of it is far below anything an executor can feel, and the barrier steps that would
  // push it to 1e-9 cost iterations and change nothing.
  constexpr double kOptimalityTolerance = 1e-6;
  list.SetNumericValue("tol", std::max(kOptimalityTolerance, feasibility));
  // An "acceptable" stop must still pass the terminal check.
  list.SetNumericValue("acceptable_constr_viol_tol", feasibility);
  // Looser barrier subproblems and no second-order corrections: fewer iterations, same plans.
  list.SetNumericValue("barrier_tol_factor", 100.0);
  list.SetIntegerValue("max_soc", 0);
  list.SetIntegerValue("max_iter", options.max_iterations);
  // The seed is already feasible (or nearly) and close to optimal: a small initial barrier
  // and bound push keep Ipopt from first pushing it into the interior.
  list.SetNumericValue("mu_init", 1e-4);
  list.SetNumericValue("bound_push", 1e-6);
  list.SetNumericValue("bound_frac", 1e-6);
  // MUMPS by default reserves ten times its workspace estimate; for a KKT system of a few
  // hundred rows, allocating and touching that memory at every factorization is the larger
  // cost. Ipopt enlarges the workspace and refactors if it runs short.
  list.SetIntegerValue("mumps_mem_percent", 5);
  // Iterative refinement only when the backsolve residual asks for it (residual_ratio_max),
  // not a forced extra MUMPS solve per iteration.
  list.SetIntegerValue("min_refinement_steps", 0);
}

}  // namespace

const robot::ParameterList<TrajectoryOptions>& TrajectoryOptions::parameters() {
  using robot::ValueRange;
  using O = TrajectoryOptions;
  static const robot::ParameterList<O> list = [] {
    robot::ParameterList<O> built("TrajectoryOptions");
    built
        .integer("intervals", &O::intervals, "", ValueRange::closed(1, 2000),
                 "shooting intervals of the plan")
        .real("max_duration", &O::max_duration, "s", ValueRange::positive(),
              "longest rolling and wrist motion a plan may take")
        .real("min_interval", &O::min_interval, "s", ValueRange::positive(),
              "shortest interval length")
        .real("rate_margin", &O::rate_margin, "", ValueRange::leftOpen(0.0, 1.0),
              "share of each rate limit a plan may use")
        .real("time_weight", &O::time_weight, "1/s", ValueRange::positive(),
              "cost per second of motion")
        .real("effort_weight", &O::effort_weight, "1/s", ValueRange::nonNegative(),
              "cost per second at full roll and wrist rate")
        .real("pitch_change_weight", &O::pitch_change_weight, "1/rad", ValueRange::nonNegative(),
              "cost per radian of pitch change (each one is a surface press)")
        .real("pitch_change_smoothing", &O::pitch_change_smoothing, "rad", ValueRange::positive(),
              "rounding of the pitch-change cost at zero")
        .real("constraint_tolerance", &O::constraint_tolerance, "rad", ValueRange::positive(),
              "largest defect or terminal residual the solver may leave")
        .real("terminal_tolerance", &O::terminal_tolerance, "rad", ValueRange::positive(),
              "largest accepted planned final orientation error")
        .integer("max_iterations", &O::max_iterations, "", ValueRange::atLeast(1),
                 "Ipopt iteration limit");
    return built;
  }();
  return list;
}

const robot::ParameterList<PressPlanningOptions>& PressPlanningOptions::parameters() {
  using robot::ValueRange;
  using O = PressPlanningOptions;
  static const robot::ParameterList<O> list = [] {
    robot::ParameterList<O> built("PressPlanningOptions");
    built
        .integer("max_presses", &O::max_presses, "", ValueRange::closed(0, 2),
                 "surface presses (pitch changes) one plan may make")
        .real("press_seconds", &O::press_seconds, "s", ValueRange::nonNegative(),
              "time one surface press takes, charged per planned press");
    return built;
  }();
  return list;
}

void PressPlanningOptions::validate() const {
  parameters().validate(*this);
}

void TrajectoryOptions::validate() const {
  parameters().validate(*this);
  presses.validate();
  if (min_interval * intervals >= max_duration) {
    std::ostringstream message;
    message << "TrajectoryOptions.min_interval = " << min_interval
            << " s, expected below max_duration / intervals = " << max_duration / intervals << " s";
    throw robot::InvalidParameter(message.str());
  }
}

ReorientationPlanner::ReorientationPlanner(robot::GripperModel model, TrajectoryOptions options)
    : model_(model), options_(options) {
  model_.validate();
  options_.validate();
}

namespace {

// One pitch structure solved by Ipopt.
struct StructureSolve {
  int presses = 0;
  Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
  std::string status_text;
  int iterations = 0;
  double seconds = 0.0;
  double objective = 0.0;
  detail::ShootingControls controls;
  double terminal_error = std::numeric_limits<double>::infinity();
  std::vector<Eigen::Quaterniond> object_in_flange;  // N + 1 knots, rebuilt from the controls
  [[nodiscard]] bool converged() const {
    return status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  }
  [[nodiscard]] bool infeasible() const {
    return status == Ipopt::Infeasible_Problem_Detected || status == Ipopt::Restoration_Failed ||
           converged();
  }
};

StructureSolve solveStructure(const TrajectoryOptions& options, detail::ShootingProblem problem,
                              const detail::ShootingControls& seed,
                              const Eigen::Matrix3d& start_in_hand, int presses) {
  problem.reference = detail::integrateHandOrientations(problem, start_in_hand, seed);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  configureSolver(*app, options);
  // No options file: an ipopt.opt lying in the working directory must not change the plans.
  if (app->Initialize("") != Ipopt::Solve_Succeeded) {
    throw std::runtime_error("ReorientationPlanner: Ipopt failed to initialise");
  }
  Ipopt::SmartPtr<detail::ReorientationNlp> nlp = new detail::ReorientationNlp(problem, seed);
  const auto clock_start = std::chrono::steady_clock::now();
  StructureSolve solve;
  solve.presses = presses;
  solve.status = app->OptimizeTNLP(nlp);
  solve.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
  solve.status_text = statusName(solve.status);
  solve.iterations = nlp->iterations();
  solve.objective = nlp->objective();
  solve.controls = nlp->solution();
  // The knots are rebuilt from the solved controls by exact integration, so the terminal
  // error does not depend on the solver's chart coordinates.
  if (solve.controls.pitch.empty()) return solve;
  const std::vector<Eigen::Matrix3d> in_hand =
      detail::integrateHandOrientations(problem, start_in_hand, solve.controls);
  double wrist = problem.initial_wrist;
  for (std::size_t k = 0; k < in_hand.size(); ++k) {
    solve.object_in_flange.emplace_back(geometry::rotationAboutZ(wrist) * in_hand[k]);
    if (k < solve.controls.wrist_rate.size()) {
      wrist += solve.controls.interval * solve.controls.wrist_rate[k];
    }
  }
  solve.terminal_error =
      geometry::angularDistance(solve.object_in_flange.back().toRotationMatrix(), problem.target);
  return solve;
}

ReorientationPlan planFrom(const StructureSolve& solve, const detail::ShootingProblem& problem,
                           double half_separation, double roller_radius, double all_seconds) {
  ReorientationPlan plan;
  plan.interval = solve.controls.interval;
  plan.initial_pitch = problem.initial_pitch;
  plan.initial_wrist = problem.initial_wrist;
  plan.half_separation = half_separation;
  plan.roller_radius = roller_radius;
  plan.pitch = solve.controls.pitch;
  plan.roll_sum_rate = solve.controls.roll_sum;
  plan.wrist_rate = solve.controls.wrist_rate;
  plan.object_in_flange = solve.object_in_flange;
  plan.solver_status = solve.status_text;
  plan.iterations = solve.iterations;
  plan.solve_seconds = all_seconds;
  plan.objective = solve.objective;
  plan.terminal_error = solve.terminal_error;
  return plan;
}

}  // namespace

ReorientationPlanOutcome ReorientationPlanner::plan(const ReorientationRequest& request,
                                                    const ReorientationPlan* warm_start) const {
  validateRequest(request);
  const Eigen::Matrix3d start = request.start.normalized().toRotationMatrix();
  const Eigen::Matrix3d target = request.target.normalized().toRotationMatrix();
  const robot::JointLimits& limits = model_.limits;

  detail::ShootingProblem problem;
  problem.intervals = options_.intervals;
  problem.rolling_gain = -model_.roller_radius / (2.0 * request.half_separation);
  problem.initial_pitch =
      0.5 * (request.joints[robot::kLeftPitch] + request.joints[robot::kRightPitch]);
  problem.initial_wrist = request.joints[robot::kWrist];
  problem.target = target;
  problem.pitch_min = limits.pitch_min;
  problem.pitch_max = limits.pitch_max;
  problem.roll_sum_max = 2.0 * limits.roll_rate_max * options_.rate_margin;
  problem.wrist_rate_max = limits.wrist_rate_max * options_.rate_margin;
  problem.pitch_rate_max = limits.pitch_rate_max * options_.rate_margin;
  problem.interval_min = options_.min_interval;
  problem.interval_max = options_.max_duration / options_.intervals;
  problem.time_weight = options_.time_weight;
  problem.effort_weight = options_.effort_weight;
  problem.pitch_change_weight = options_.pitch_change_weight;
  problem.pitch_smoothing = options_.pitch_change_smoothing;
  problem.min_press_change = kMinPressChange;
  const Eigen::Matrix3d start_in_hand = geometry::rotationAboutZ(-problem.initial_wrist) * start;
  const std::optional<WarmStructure> warm =
      warm_start != nullptr ? std::optional<WarmStructure>(warmStructure(problem, *warm_start))
                            : std::nullopt;

  // Each structure (0, 1, ... presses) is its own smooth problem; the cheapest plan wins, a
  // press costing press_seconds. A structure whose presses alone cost more than the best plan
  // so far is not tried.
  const int most_presses = std::min(options_.presses.max_presses, options_.intervals - 1);
  const double press_cost = options_.time_weight * options_.presses.press_seconds;
  std::vector<StructureSolve> solves;
  std::optional<std::size_t> best;
  double best_cost = std::numeric_limits<double>::infinity();
  double all_seconds = 0.0;
  std::ostringstream skipped;
  auto attempt = [&](int presses, detail::ShootingProblem structured,
                     const detail::ShootingControls& seed) {
    solves.push_back(solveStructure(options_, std::move(structured), seed, start_in_hand, presses));
    const StructureSolve& solve = solves.back();
    all_seconds += solve.seconds;
    const double allowed = (presses == 0 ? request.tolerance : 0.0) + options_.terminal_tolerance;
    const bool planned = solve.converged() && solve.terminal_error <= allowed;
    const double cost = solve.objective + presses * press_cost;
    if (planned && cost < best_cost) {
      best_cost = cost;
      best = solves.size() - 1;
    }
  };
  std::optional<detail::StructureSeed> deferred_straight;
  for (int presses = 0; presses <= most_presses; ++presses) {
    if (presses * press_cost >= best_cost) break;
    detail::ShootingProblem structured = problem;
    structured.segments = presses + 1;
    // Only a plan without a press may stop short; with a press the target is reachable
    // exactly. A box of half-width tolerance / sqrt(3) per component keeps the whole error
    // within the tolerance.
    if (presses == 0) structured.terminal_box = request.tolerance / std::sqrt(3.0);
    if (warm && warm->presses == presses) {
      structured.segment_of = warm->segment_of;
      structured.press_direction = warm->press_direction;
      attempt(presses, structured, warm->controls);
      continue;
    }
    std::optional<detail::StructureSeed> seed;
    if (presses == 0) {
      seed = detail::seedWithoutPress(problem, start_in_hand);
      // Rolling about the current axis and the wrist cannot get closer than this: leave it to
      // the structures with presses, unless none of them finds a plan.
      if (seed->error > request.tolerance + options_.terminal_tolerance && most_presses > 0) {
        skipped << "; without a press the closest reach is " << seed->error * kRadToDeg << " deg";
        deferred_straight = seed;
        continue;
      }
    } else {
      seed = detail::seedWithPresses(problem, start_in_hand, presses);
      if (!seed) {
        skipped << "; no seed with " << presses << " presses";
        continue;
      }
    }
    structured.segment_of = segmentOf(detail::allocateIntervals(problem, *seed));
    structured.press_direction.assign(static_cast<std::size_t>(presses) + 1, 0.0);
    for (int s = 1; s <= presses; ++s) {
      structured.press_direction[static_cast<std::size_t>(s)] =
          seed->pitch[static_cast<std::size_t>(s)] >= seed->pitch[static_cast<std::size_t>(s) - 1]
              ? 1.0
              : -1.0;
    }
    attempt(presses, structured, detail::layOut(structured, *seed));
  }
  if (!best && solves.empty() && deferred_straight) {
    detail::ShootingProblem structured = problem;
    structured.segment_of.assign(static_cast<std::size_t>(problem.intervals), 0);
    structured.press_direction = {0.0};
    structured.terminal_box = request.tolerance / std::sqrt(3.0);
    attempt(0, structured, detail::layOut(structured, *deferred_straight));
  }

  ReorientationPlanOutcome outcome;
  outcome.structures_solved = static_cast<int>(solves.size());
  outcome.solve_seconds = all_seconds;
  std::ostringstream reason;
  if (best) {
    const StructureSolve& chosen = solves[*best];
    ReorientationPlan plan =
        planFrom(chosen, problem, request.half_separation, model_.roller_radius, all_seconds);
    outcome.result = ReorientationPlanResult::kPlanned;
    outcome.solver_status = chosen.status_text;
    outcome.iterations = chosen.iterations;
    outcome.terminal_error = chosen.terminal_error;
    reason << "planned: " << plan.motionDuration() << " s of motion, " << plan.pitchChanges().size()
           << " pitch changes, Ipopt " << chosen.status_text << " after " << chosen.iterations
           << " iterations (" << solves.size() << " pitch structures solved)";
    outcome.reason = reason.str();
    outcome.plan = std::move(plan);
    return outcome;
  }
  if (solves.empty()) {
    outcome.result = ReorientationPlanResult::kUnreachable;
    outcome.terminal_error = std::numeric_limits<double>::infinity();
    reason << "reorientation plan failed: no pitch structure could be seeded" << skipped.str()
           << ": the target is not reachable within the joint and rate limits and "
           << options_.max_duration << " s";
    outcome.reason = reason.str();
    return outcome;
  }
  // No plan: report the structure with the most presses that was solved (it can do what the
  // others can). The target is unreachable only if every solved structure found it so.
  const StructureSolve& last = solves.back();
  bool unreachable = true;
  for (const StructureSolve& solve : solves)
    unreachable = unreachable && solve.infeasible();
  outcome.result =
      unreachable ? ReorientationPlanResult::kUnreachable : ReorientationPlanResult::kNotConverged;
  outcome.solver_status = last.status_text;
  outcome.iterations = last.iterations;
  outcome.terminal_error = last.terminal_error;
  reason << "reorientation plan failed: Ipopt " << last.status_text << " after " << last.iterations
         << " iterations with " << last.presses << " presses; the best plan ends "
         << last.terminal_error * kRadToDeg << " deg from the target (tolerance "
         << (request.tolerance + options_.terminal_tolerance) * kRadToDeg << " deg)"
         << skipped.str();
  if (unreachable) {
    reason << ": the target is not reachable within the joint and rate limits and "
           << options_.max_duration << " s";
  }
  outcome.reason = reason.str();
  return outcome;
}

}  // namespace tactex::control
