// Ipopt reorientation planning: solve time for random start/target pairs (40 intervals by
// default), cold start from the analytic seed and warm start from a previous plan.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "tactex/control/reorientation_planner.hpp"

namespace {

using tactex::control::ReorientationPlan;
using tactex::control::ReorientationPlanner;
using tactex::control::ReorientationRequest;
using tactex::control::TrajectoryOptions;

std::vector<ReorientationRequest> randomRequests(int count) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> normal;
  std::vector<ReorientationRequest> requests(count);
  for (ReorientationRequest& request : requests) {
    request.start =
        Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
    request.target =
        Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
  }
  return requests;
}

void BM_PlanColdStart(benchmark::State& state) {
  TrajectoryOptions options;
  options.intervals = static_cast<int>(state.range(0));
  const ReorientationPlanner planner(tactex::robot::GripperModel{}, options);
  const std::vector<ReorientationRequest> requests = randomRequests(16);
  std::size_t next = 0;
  double iterations = 0.0;
  for (auto _ : state) {
    const ReorientationPlan plan = planner.plan(requests[next++ % requests.size()]);
    iterations += plan.iterations;
    benchmark::DoNotOptimize(plan.interval);
  }
  state.counters["ipopt_iterations"] =
      benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_PlanColdStart)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);

// Replanning after 2 degrees of drift, seeded with the plan it replaces.
void BM_ReplanWarmStart(benchmark::State& state) {
  const ReorientationPlanner planner(tactex::robot::GripperModel{});
  const std::vector<ReorientationRequest> requests = randomRequests(8);
  std::vector<ReorientationPlan> previous;
  for (const ReorientationRequest& request : requests)
    previous.push_back(planner.plan(request));
  std::size_t next = 0;
  for (auto _ : state) {
    const std::size_t i = next++ % requests.size();
    ReorientationRequest drifted = requests[i];
    drifted.start =
        Eigen::Quaterniond(Eigen::AngleAxisd(0.035, Eigen::Vector3d::UnitX())) * drifted.start;
    const ReorientationPlan plan = planner.plan(drifted, &previous[i]);
    benchmark::DoNotOptimize(plan.interval);
  }
}
BENCHMARK(BM_ReplanWarmStart)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
