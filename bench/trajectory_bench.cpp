// Ipopt reorientation planning: solve time over 50 seeded random start/target pairs (with
// random pitch, wrist and grasp width, as in the planner test), cold start from the analytic
// seeds and warm start from a previous plan. Each benchmark run solves every pair exactly once,
// so the counters are the median and spread over the same 50 problems, not a mean dominated
// by a few slow solves. Times are per solve, wall clock and thread CPU time, in milliseconds;
// run on one core (taskset -c 0, OPENBLAS_NUM_THREADS=1) for the headline number.
//
// BM_ReorientKinematic is the whole motion: a canonical object held in a random orientation
// in the kinematic world reoriented to a random target by ReorientationMotion (plan, execute,
// replan; the estimate is the true orientation), one (object, held, target) triple per
// iteration. Counters: simulated seconds of the motion, presses, plans, wall milliseconds
// (planning and simulation) and the share of targets reached within 2 degrees.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#include "tactex/control/reorientation_motion.hpp"
#include "tactex/control/reorientation_planner.hpp"
#include "tactex/sim/canonical_objects.hpp"
#include "tactex/sim/kinematic_world.hpp"

namespace {

using tactex::control::ReorientationPlan;
using tactex::control::ReorientationPlanner;
using tactex::control::ReorientationPlanOutcome;
using tactex::control::ReorientationRequest;
using tactex::control::TrajectoryOptions;
namespace robot = tactex::robot;

constexpr int kPairs = 50;

std::vector<ReorientationRequest> randomRequests(int count) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> pitch(-1.2, 1.2);
  std::uniform_real_distribution<double> wrist(-3.0, 3.0);
  std::uniform_real_distribution<double> separation(0.01, 0.025);
  std::vector<ReorientationRequest> requests(count);
  for (ReorientationRequest& request : requests) {
    request.start =
        Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
    request.target =
        Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
    request.joints[robot::kLeftPitch] = request.joints[robot::kRightPitch] = pitch(rng);
    request.joints[robot::kWrist] = wrist(rng);
    request.half_separation = separation(rng);
  }
  return requests;
}

double threadCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(position);
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return values[below] + fraction * (values[above] - values[below]);
}

// Per-solve samples of one benchmark run, turned into counters at the end.
struct SolveSamples {
  std::vector<double> wall_ms, cpu_ms, iterations;
  int failures = 0;

  void report(benchmark::State& state) const {
    state.counters["median_ms"] = quantile(wall_ms, 0.5);
    state.counters["p10_ms"] = quantile(wall_ms, 0.1);
    state.counters["p90_ms"] = quantile(wall_ms, 0.9);
    state.counters["max_ms"] = quantile(wall_ms, 1.0);
    state.counters["median_cpu_ms"] = quantile(cpu_ms, 0.5);
    state.counters["median_iter"] = quantile(iterations, 0.5);
    state.counters["max_iter"] = quantile(iterations, 1.0);
    state.counters["failures"] = failures;
  }
};

// Solves `request` once, timing it; a failed solve is counted (the planner test is where
// correctness is checked), never hidden.
void timedSolve(const ReorientationPlanner& planner, const ReorientationRequest& request,
                const ReorientationPlan* warm_start, SolveSamples& samples) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = threadCpuSeconds();
  const ReorientationPlanOutcome outcome = planner.plan(request, warm_start);
  samples.cpu_ms.push_back(1e3 * (threadCpuSeconds() - cpu_start));
  samples.wall_ms.push_back(
      1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count());
  samples.iterations.push_back(outcome.iterations);
  if (!outcome.success()) ++samples.failures;
  benchmark::DoNotOptimize(outcome.terminal_error);
}

void BM_PlanColdStart(benchmark::State& state) {
  TrajectoryOptions options;
  options.intervals = static_cast<int>(state.range(0));
  const ReorientationPlanner planner(robot::GripperModel{}, options);
  const std::vector<ReorientationRequest> requests = randomRequests(kPairs);
  SolveSamples samples;
  std::size_t next = 0;
  for (auto _ : state)
    timedSolve(planner, requests[next++ % requests.size()], nullptr, samples);
  samples.report(state);
}
BENCHMARK(BM_PlanColdStart)->Arg(20)->Arg(40)->Iterations(kPairs)->Unit(benchmark::kMillisecond);

// Replanning after 2 degrees of drift, seeded with the plan it replaces (40 intervals).
void BM_ReplanWarmStart(benchmark::State& state) {
  const ReorientationPlanner planner(robot::GripperModel{});
  const std::vector<ReorientationRequest> requests = randomRequests(kPairs);
  std::vector<ReorientationRequest> drifted;
  std::vector<ReorientationPlan> previous;
  for (const ReorientationRequest& request : requests) {
    ReorientationPlanOutcome outcome = planner.plan(request);
    if (!outcome.plan) continue;  // counted by the cold-start benchmark
    previous.push_back(std::move(*outcome.plan));
    drifted.push_back(request);
    drifted.back().start =
        Eigen::Quaterniond(Eigen::AngleAxisd(0.035, Eigen::Vector3d::UnitX())) * request.start;
  }
  SolveSamples samples;
  std::size_t next = 0;
  for (auto _ : state) {
    const std::size_t i = next++ % drifted.size();
    timedSolve(planner, drifted[i], &previous[i], samples);
  }
  samples.report(state);
}
BENCHMARK(BM_ReplanWarmStart)->Iterations(kPairs)->Unit(benchmark::kMillisecond);

// One whole reorientation per iteration, over 20 seeded (object, held, target) triples.
void BM_ReorientKinematic(benchmark::State& state) {
  const std::vector<tactex::sim::InsertionTask> tasks = tactex::sim::canonicalTasks();
  std::mt19937_64 rng(77);
  std::normal_distribution<double> normal;
  std::uniform_int_distribution<std::size_t> pick(0, tasks.size() - 1);
  auto randomRotation = [&] {
    return Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
  };
  std::vector<double> seconds, presses, plans, wall_ms;
  int reached = 0;
  int runs = 0;
  for (auto _ : state) {
    const tactex::sim::InsertionTask& task = tasks[pick(rng)];
    const Eigen::Quaterniond held = randomRotation();
    const Eigen::Quaterniond target = randomRotation();
    tactex::sim::WorldConfig config;
    config.seed = static_cast<std::uint64_t>(runs) + 1;
    tactex::sim::KinematicWorld world(config, task.mesh, held);
    robot::RollerGrasper& grasper = world.grasper();
    grasper.step(0.01);
    auto truth = [&] {
      return Eigen::Quaterniond(grasper.latest().flange_pose.linear().transpose() *
                                world.oracle().objectPose().linear());
    };
    const auto wall_start = std::chrono::steady_clock::now();
    tactex::control::ReorientationMotion motion(grasper.model());
    motion.start(grasper, target, truth(), 0.02);
    while (motion.tick(truth()) == tactex::control::MotionStatus::kRunning) {
    }
    wall_ms.push_back(
        1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count());
    const tactex::control::ReorientationMotionReport& report = motion.report();
    seconds.push_back(report.seconds);
    presses.push_back(report.presses);
    plans.push_back(report.plans);
    reached += report.success() ? 1 : 0;
    ++runs;
  }
  state.counters["median_sim_s"] = quantile(seconds, 0.5);
  state.counters["max_sim_s"] = quantile(seconds, 1.0);
  state.counters["mean_presses"] =
      std::accumulate(presses.begin(), presses.end(), 0.0) / static_cast<double>(runs);
  state.counters["max_presses"] = quantile(presses, 1.0);
  state.counters["mean_plans"] =
      std::accumulate(plans.begin(), plans.end(), 0.0) / static_cast<double>(runs);
  state.counters["median_wall_ms"] = quantile(wall_ms, 0.5);
  state.counters["reached"] = static_cast<double>(reached) / runs;
}
BENCHMARK(BM_ReorientKinematic)->Iterations(20)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
