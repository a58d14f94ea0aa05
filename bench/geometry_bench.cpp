// Object generation and the ground-truth insertion error: how long one object takes to mesh,
// and how many orientations per second the measure evaluates (a campaign scores every
// orientation of the scorer's grid, and the hole generator scans ~300,000 per object).
#include <benchmark/benchmark.h>

#include <random>

#include "tactex/sim/canonical_objects.hpp"
#include "tactex/sim/hole_generator.hpp"
#include "tactex/sim/insertion_error.hpp"
#include "tactex/sim/object_generator.hpp"

namespace {

using namespace tactex;

const sim::InsertionTask& task() {
  static const sim::InsertionTask canonical = sim::canonicalTask(0);
  return canonical;
}

std::vector<Eigen::Matrix3d> orientations(int count) {
  std::mt19937_64 rng(17);
  std::vector<Eigen::Matrix3d> out;
  for (int i = 0; i < count; ++i)
    out.push_back(sim::uniformRotation(rng).toRotationMatrix());
  return out;
}

void BM_GenerateObject(benchmark::State& state) {
  std::uint64_t seed = 1000;
  for (auto _ : state)
    benchmark::DoNotOptimize(sim::generateObject(seed++));
}
BENCHMARK(BM_GenerateObject)->Unit(benchmark::kMillisecond)->Iterations(10);

void BM_Outline(benchmark::State& state) {
  sim::PolarProjector projector(task().mesh, 720);
  const auto rotations = orientations(256);
  Eigen::VectorXd outline;
  std::size_t i = 0;
  for (auto _ : state) {
    projector.outline(rotations[i++ % rotations.size()], outline);
    benchmark::DoNotOptimize(outline.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["faces"] = task().mesh.faceCount();
}
BENCHMARK(BM_Outline)->Unit(benchmark::kMicrosecond);

void BM_InsertionErrorWithSections(benchmark::State& state) {
  sim::InsertionErrorEvaluator evaluator(task().mesh, task().hole);
  const auto rotations = orientations(256);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(evaluator.evaluate(rotations[i++ % rotations.size()]));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_InsertionErrorWithSections)->Unit(benchmark::kMicrosecond);

void BM_CheckFitFamilyFullScan(benchmark::State& state) {
  const Eigen::Matrix3d target = task().target.toRotationMatrix();
  int checked = 0;
  for (auto _ : state) {
    const sim::FitFamilyReport report = sim::checkFitFamily(task().mesh, task().hole, target);
    checked = report.orientations_checked;
    benchmark::DoNotOptimize(report);
  }
  state.counters["orientations"] = checked;
  state.counters["orientations_per_s"] = benchmark::Counter(
      static_cast<double>(checked) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CheckFitFamilyFullScan)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
