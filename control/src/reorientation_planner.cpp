#include "tactex/control/reorientation_planner.hpp"

#include <IpIpoptApplication.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "reorientation_nlp.hpp"
#include "tactex/geometry/so3.hpp"

namespace tactex::control {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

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

double wrapAngle(double angle) {
  return std::remainder(angle, 2.0 * M_PI);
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
}

// One rolling axis and one wrist turn reach any target: the target is Rz(wrist) * Exp(beta *
// a(p)) * start-in-hand exactly when Rz(-wrist) * M turns about an axis with no grasp-axis
// part, which fixes the wrist angle up to two roots. The cheapest valid root seeds Ipopt.
detail::ShootingControls analyticSeed(const detail::ShootingProblem& problem,
                                      const Eigen::Matrix3d& start_in_flange,
                                      const TrajectoryOptions& options) {
  const double wrist0 = problem.initial_wrist;
  const Eigen::Matrix3d m =
      problem.target * start_in_flange.transpose() * geometry::rotationAboutZ(wrist0);
  const double a = m(1, 2);
  const double b = -m(0, 2);
  const double c = m(2, 1);
  const double rho = std::hypot(a, b);
  std::vector<double> wrist_candidates;
  if (rho > 1e-9) {
    const double centre = std::atan2(b, a);
    const double spread = std::acos(std::clamp(c / rho, -1.0, 1.0));
    wrist_candidates = {centre + spread, centre - spread};
  } else {
    // M keeps z (up to sign): any wrist angle works; sample a few.
    for (int i = 0; i < 8; ++i)
      wrist_candidates.push_back(2.0 * M_PI * i / 8.0);
  }

  double best_cost = std::numeric_limits<double>::infinity();
  double best_turn = 0.0, best_pitch = problem.initial_pitch, best_wrist = 0.0;
  const double roll_speed = std::abs(problem.rolling_gain) * problem.roll_sum_max;
  for (double candidate : wrist_candidates) {
    const double wrist_turn = wrapAngle(candidate - wrist0);
    const Eigen::Vector3d rotation = geometry::logMap<double>(
        Eigen::Matrix3d(geometry::rotationAboutZ(-(wrist0 + wrist_turn)) * m));
    double turn = rotation.norm();
    double pitch = std::clamp(problem.initial_pitch, problem.pitch_min, problem.pitch_max);
    if (turn > 1e-9) {
      Eigen::Vector3d axis = rotation / turn;
      if (std::abs(axis.x()) > 1e-6) continue;  // not a root after all (clamped acos)
      if (axis.y() < 0.0) {
        axis = -axis;
        turn = -turn;
      }
      pitch = std::atan2(axis.z(), axis.y());
      if (pitch > problem.pitch_max + 1e-9) {
        pitch -= M_PI;
        turn = -turn;
      }
      if (pitch < problem.pitch_min - 1e-9 || pitch > problem.pitch_max + 1e-9) continue;
    }
    const double pitch_move = std::abs(pitch - problem.initial_pitch);
    const double motion_time =
        std::max(std::abs(turn) / roll_speed, std::abs(wrist_turn) / problem.wrist_rate_max);
    const double cost = options.time_weight * (motion_time + pitch_move / problem.pitch_rate_max) +
                        options.pitch_change_weight * pitch_move;
    if (cost < best_cost) {
      best_cost = cost;
      best_turn = turn;
      best_pitch = pitch;
      best_wrist = wrist_turn;
    }
  }

  detail::ShootingControls seed;
  const int n = problem.intervals;
  const double motion_time =
      std::max(std::abs(best_turn) / roll_speed, std::abs(best_wrist) / problem.wrist_rate_max);
  seed.interval = std::clamp(1.02 * motion_time / n, problem.interval_min, problem.interval_max);
  // A seed that reaches the target needs the object's own rotation sign: object angle per
  // roll-sum radian is rolling_gain.
  const double roll_sum = best_turn / (problem.rolling_gain * n * seed.interval);
  seed.pitch.assign(n, best_pitch);
  seed.roll_sum.assign(n, std::clamp(roll_sum, -problem.roll_sum_max, problem.roll_sum_max));
  seed.wrist_rate.assign(n, std::clamp(best_wrist / (n * seed.interval), -problem.wrist_rate_max,
                                       problem.wrist_rate_max));
  return seed;
}

detail::ShootingControls warmSeed(const detail::ShootingProblem& problem,
                                  const ReorientationPlan& previous) {
  if (previous.intervalCount() != problem.intervals) {
    std::ostringstream message;
    message << "warm start has " << previous.intervalCount() << " intervals, the planner uses "
            << problem.intervals;
    throw std::invalid_argument(message.str());
  }
  detail::ShootingControls seed;
  seed.interval = std::clamp(previous.interval, problem.interval_min, problem.interval_max);
  for (int k = 0; k < problem.intervals; ++k) {
    seed.pitch.push_back(std::clamp(previous.pitch[k], problem.pitch_min, problem.pitch_max));
    seed.roll_sum.push_back(
        std::clamp(previous.roll_sum_rate[k], -problem.roll_sum_max, problem.roll_sum_max));
    seed.wrist_rate.push_back(
        std::clamp(previous.wrist_rate[k], -problem.wrist_rate_max, problem.wrist_rate_max));
  }
  return seed;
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

void TrajectoryOptions::validate() const {
  parameters().validate(*this);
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

  const detail::ShootingControls seed = warm_start != nullptr
                                            ? warmSeed(problem, *warm_start)
                                            : analyticSeed(problem, start, options_);
  const Eigen::Matrix3d start_in_hand = geometry::rotationAboutZ(-problem.initial_wrist) * start;
  problem.reference = detail::integrateHandOrientations(problem, start_in_hand, seed);

  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  configureSolver(*app, options_);
  // No options file: an ipopt.opt lying in the working directory must not change the plans.
  if (app->Initialize("") != Ipopt::Solve_Succeeded) {
    throw std::runtime_error("ReorientationPlanner: Ipopt failed to initialise");
  }
  Ipopt::SmartPtr<detail::ReorientationNlp> nlp = new detail::ReorientationNlp(problem, seed);
  const auto clock_start = std::chrono::steady_clock::now();
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
  const std::string status_text = statusName(status);

  // The plan is rebuilt from the solved controls by exact integration, so the reported
  // terminal error does not depend on the solver's chart coordinates.
  const detail::ShootingControls& solved = nlp->solution();
  ReorientationPlan plan;
  plan.interval = solved.interval;
  plan.initial_pitch = problem.initial_pitch;
  plan.initial_wrist = problem.initial_wrist;
  plan.half_separation = request.half_separation;
  plan.roller_radius = model_.roller_radius;
  plan.pitch = solved.pitch;
  plan.roll_sum_rate = solved.roll_sum;
  plan.wrist_rate = solved.wrist_rate;
  plan.solver_status = status_text;
  plan.iterations = nlp->iterations();
  plan.solve_seconds = seconds;
  plan.objective = nlp->objective();
  double wrist = problem.initial_wrist;
  const std::vector<Eigen::Matrix3d> in_hand =
      solved.pitch.empty() ? std::vector<Eigen::Matrix3d>{}
                           : detail::integrateHandOrientations(problem, start_in_hand, solved);
  for (std::size_t k = 0; k < in_hand.size(); ++k) {
    plan.object_in_flange.emplace_back(geometry::rotationAboutZ(wrist) * in_hand[k]);
    if (k < solved.wrist_rate.size()) wrist += solved.interval * solved.wrist_rate[k];
  }
  plan.terminal_error =
      in_hand.empty()
          ? std::numeric_limits<double>::infinity()
          : geometry::angularDistance(plan.object_in_flange.back().toRotationMatrix(), target);

  ReorientationPlanOutcome outcome;
  outcome.solver_status = status_text;
  outcome.iterations = plan.iterations;
  outcome.solve_seconds = seconds;
  outcome.terminal_error = plan.terminal_error;
  const bool converged =
      status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  std::ostringstream reason;
  if (converged && plan.terminal_error <= options_.terminal_tolerance) {
    outcome.result = ReorientationPlanResult::kPlanned;
    reason << "planned: " << plan.motionDuration() << " s of motion, " << plan.pitchChanges().size()
           << " pitch changes, Ipopt " << status_text << " after " << plan.iterations
           << " iterations";
    outcome.reason = reason.str();
    outcome.plan = std::move(plan);
    return outcome;
  }
  const bool unreachable = status == Ipopt::Infeasible_Problem_Detected ||
                           status == Ipopt::Restoration_Failed || converged;
  outcome.result =
      unreachable ? ReorientationPlanResult::kUnreachable : ReorientationPlanResult::kNotConverged;
  reason << "reorientation plan failed: Ipopt " << status_text << " after " << plan.iterations
         << " iterations; the best plan ends " << plan.terminal_error * kRadToDeg
         << " deg from the target (tolerance " << options_.terminal_tolerance * kRadToDeg
         << " deg)";
  if (unreachable) {
    reason << ": the target is not reachable within the joint and rate limits and "
           << options_.max_duration << " s";
  }
  outcome.reason = reason.str();
  return outcome;
}

}  // namespace tactex::control
