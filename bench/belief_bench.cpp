// Costs of the Gaussian-process shape belief on a 20 mm sphere scanned along three sections with
// 1 mm noise, next to scikit-learn's GaussianProcessRegressor on the same data in the same run
// (tests/belief/sklearn_reference.py, Debian's /usr/bin/python3). Ratios are printed at the end.
// Set TACTEX_BENCH_NO_SKLEARN=1 to skip the Python side.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <random>
#include <string>

#include "band_cloud.hpp"
#include "tactex/estimation/belief/gp_hyperparameter_fit.hpp"
#include "tactex/estimation/belief/gp_likelihood.hpp"
#include "tactex/estimation/belief/shape_belief.hpp"

namespace {

using namespace tactex::estimation;

constexpr double kRadius = 0.02;
const Eigen::Vector3d kCentre(0.003, -0.002, 0.001);

Eigen::Matrix3Xd sphereBands(int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  return tactex::bench::bandCloud(
      count, 0.003 / kRadius, 0.001, kCentre, [](const Eigen::Vector3d&) { return kRadius; }, rng);
}

struct Rays {
  Eigen::Matrix3Xd directions;
  Eigen::VectorXd radii;
};

Rays rays(int count) {
  const Eigen::Matrix3Xd points = sphereBands(count, 1000 + count);
  const Eigen::Matrix3Xd offsets = points.colwise() - Eigen::Vector3d(points.rowwise().mean());
  return {offsets.colwise().normalized(), offsets.colwise().norm().transpose()};
}

Eigen::Matrix3Xd queryDirections(int count) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal;
  Eigen::Matrix3Xd q(3, count);
  for (int i = 0; i < count; ++i)
    q.col(i) = Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
  return q.colwise().normalized();
}

// Hyperparameters near the sphere's optimum, used wherever they are held fixed.
const GpHyperparameters kFixed{0.8, 1e-7, 1e-6, kRadius};

void BM_FactorizeAndLikelihood(benchmark::State& state) {
  const Rays data = rays(static_cast<int>(state.range(0)));
  GpLikelihoodWorkspace workspace(data.directions, data.radii);
  GpLikelihood out;
  GpHyperparameters h = kFixed;
  for (auto _ : state) {
    h.length_scale = h.length_scale == 0.8 ? 0.8000001 : 0.8;  // defeat the factor cache
    benchmark::DoNotOptimize(workspace.evaluate(h, false, out));
  }
}
BENCHMARK(BM_FactorizeAndLikelihood)
    ->Arg(500)
    ->Arg(1000)
    ->Arg(2000)
    ->Arg(4000)
    ->Unit(benchmark::kMillisecond);

void BM_FactorizeLikelihoodGradient(benchmark::State& state) {
  const Rays data = rays(static_cast<int>(state.range(0)));
  GpLikelihoodWorkspace workspace(data.directions, data.radii);
  GpLikelihood out;
  GpHyperparameters h = kFixed;
  for (auto _ : state) {
    h.length_scale = h.length_scale == 0.8 ? 0.8000001 : 0.8;  // defeat the factor cache
    benchmark::DoNotOptimize(workspace.evaluate(h, true, out));
  }
}
BENCHMARK(BM_FactorizeLikelihoodGradient)
    ->Arg(500)
    ->Arg(1000)
    ->Arg(2000)
    ->Arg(4000)
    ->Unit(benchmark::kMillisecond);

ShapeBelief fixedBelief(int count) {
  ShapeBeliefOptions options;
  options.centre = kCentre;
  ShapeBelief belief(options);
  belief.fit(sphereBands(count, 2000 + count), kFixed);
  return belief;
}

// Fit at fixed hyperparameters plus mean and variance on 10,000 rays: what scikit-learn's
// fit(optimizer=None) + predict(return_std=True) does.
void BM_FitFixedAndPredict10k(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Eigen::Matrix3Xd points = sphereBands(n, 2000 + n);
  const Eigen::Matrix3Xd queries = queryDirections(10000);
  ShapeBeliefOptions options;
  options.centre = kCentre;
  Eigen::VectorXd mean, variance;
  for (auto _ : state) {
    ShapeBelief belief(options);
    belief.fit(points, kFixed);
    belief.predict(queries, mean, variance);
    benchmark::DoNotOptimize(variance.data());
  }
}
BENCHMARK(BM_FitFixedAndPredict10k)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond);

void BM_Predict10k(benchmark::State& state) {
  const ShapeBelief belief = fixedBelief(static_cast<int>(state.range(0)));
  const Eigen::Matrix3Xd queries = queryDirections(10000);
  Eigen::VectorXd mean, variance;
  for (auto _ : state) {
    belief.predict(queries, mean, variance);
    benchmark::DoNotOptimize(variance.data());
  }
}
BENCHMARK(BM_Predict10k)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond);

// `added` new points into a belief of `existing` points, hyperparameters kept (mean and scale
// profiled in closed form). The copy that restores the starting belief is not timed.
void updateBenchmark(benchmark::State& state, int existing, int added,
                     const std::string& kernel = "squared_exponential") {
  const Eigen::Matrix3Xd points = sphereBands(existing + added, 3000 + existing);
  ShapeBeliefOptions options;
  options.centre = kCentre;
  options.kernel = kernel;
  ShapeBelief start(options);
  std::mt19937_64 rng(1);
  start.fit(points.leftCols(existing), rng);
  const Eigen::Matrix3Xd revolution = points.rightCols(added);
  for (auto _ : state) {
    state.PauseTiming();
    ShapeBelief belief = start;
    state.ResumeTiming();
    belief.addPoints(revolution);
    benchmark::DoNotOptimize(belief.logMarginalLikelihood());
  }
  // What keeping length scale and noise ratio costs: the likelihood after a full-data refit
  // warm-started from the updated belief, minus the updated belief's.
  ShapeBelief updated = start;
  updated.addPoints(revolution);
  ShapeBelief refit = updated;
  refit.refitHyperparameters(rng);
  state.counters["lml_update"] = updated.logMarginalLikelihood();
  state.counters["lml_gap_to_refit"] =
      refit.logMarginalLikelihood() - updated.logMarginalLikelihood();
}

void BM_Update500Into1500(benchmark::State& state) {
  updateBenchmark(state, 1500, 500);
}
BENCHMARK(BM_Update500Into1500)->Unit(benchmark::kMillisecond)->Iterations(5);

// One exploration step at N = 2000: a 10-step budget reaching 2000 points adds 200 per
// revolution; range(0) is the number added, range(1) the kernel (gpKernelNames(): 0 the
// paper's squared exponential, 1 Matern 5/2, 2 Matern 3/2).
void BM_PerStepUpdateTo2000(benchmark::State& state) {
  const int added = static_cast<int>(state.range(0));
  updateBenchmark(state, 2000 - added, added,
                  gpKernelNames().at(static_cast<std::size_t>(state.range(1))));
}
BENCHMARK(BM_PerStepUpdateTo2000)
    ->ArgNames({"added", "kernel"})
    ->ArgsProduct({{200, 400}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);

std::map<int, double> our_fit_lml;
constexpr int kFitsPerMeasurement = 3;

void BM_FitFromScratch(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Rays data = rays(n);
  const auto bounds = GpHyperparameterBounds::forRadii(data.radii);
  GpFitResult result;
  for (auto _ : state) {
    std::mt19937_64 rng(7);
    result = fitGpHyperparameters(data.directions, data.radii, bounds, std::nullopt, GpFitOptions{},
                                  rng);
  }
  our_fit_lml[n] = result.log_marginal_likelihood;
  state.counters["lml"] = result.log_marginal_likelihood;
  state.counters["full_evaluations"] = result.evaluations;
  state.counters["subset_evaluations"] = result.subset_evaluations;
}
// Three fits averaged: a belief refits again and again, and only the first fit of a process
// also pays the page faults of a freshly mapped N x N matrix (about 25 ms at N = 1000 on the
// VM this was measured on), which the allocator then keeps.
BENCHMARK(BM_FitFromScratch)
    ->Arg(500)
    ->Arg(1000)
    ->Arg(2000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(kFitsPerMeasurement);

// Records each run's CPU time per iteration (ms) for the ratio table: on a shared machine CPU
// time is steadier than wall time, and both sides run single-threaded BLAS-free or reference
// BLAS code unless OpenBLAS is installed (then scikit-learn's CPU time sums its threads).
class RecordingReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> milliseconds;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      milliseconds[run.benchmark_name()] =
          run.GetAdjustedCPUTime() * benchmark::GetTimeUnitMultiplier(benchmark::kMillisecond) /
          benchmark::GetTimeUnitMultiplier(run.time_unit);
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

std::map<std::string, double> runSklearn(int n) {
  const Rays data = rays(n);
  const auto dir =
      std::filesystem::temp_directory_path() / ("tactex_belief_bench_" + std::to_string(n));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "directions.txt") << std::setprecision(17) << data.directions.transpose();
  std::ofstream(dir / "radii.txt") << std::setprecision(17) << data.radii;
  std::ofstream(dir / "queries.txt") << std::setprecision(17) << queryDirections(10000).transpose();
  const auto bounds = GpHyperparameterBounds::forRadii(data.radii);
  // The fit starts where ours does (fitGpHyperparameters' default start) with our mean removed.
  const double spread = (data.radii.array() - data.radii.mean()).square().mean();
  std::ofstream params(dir / "params.txt");
  params << std::setprecision(17) << "length_scale 0.5\nsignal_variance " << spread
         << "\nnoise_variance " << 0.1 * spread << "\nmean " << data.radii.mean()
         << "\nmin_length_scale " << bounds.min_length_scale << "\nmax_length_scale "
         << bounds.max_length_scale << "\nmin_signal_variance " << bounds.min_signal_variance
         << "\nmax_signal_variance " << bounds.max_signal_variance << "\nmin_noise_variance "
         << bounds.min_noise_variance << "\nmax_noise_variance " << bounds.max_noise_variance
         << "\nrestarts 0\nrepeats 3\n";
  params.close();
  const std::string script =
      (std::filesystem::path(TACTEX_SOURCE_DIR) / "tests/belief/sklearn_reference.py").string();
  const std::string command = "/usr/bin/python3 " + script + " time " + dir.string();
  std::map<std::string, double> values;
  if (std::system(command.c_str()) != 0) {
    std::fprintf(stderr, "scikit-learn timing failed: %s\n", command.c_str());
    return values;
  }
  std::ifstream in(dir / "result.txt");
  std::string key;
  double value = 0.0;
  while (in >> key >> value)
    values[key] = value;
  std::filesystem::remove_all(dir);
  return values;
}

void printRatios(const std::map<std::string, double>& ours) {
  std::printf("\nscikit-learn %s on the same data (ratio = sklearn time / tactex time)\n",
              "1.2 via /usr/bin/python3, CPU time");
  std::printf("%6s %-34s %12s %12s %8s\n", "N", "measure", "tactex ms", "sklearn ms", "ratio");
  for (int n : {500, 1000, 2000}) {
    const auto sk = runSklearn(n);
    if (sk.empty()) continue;
    auto row = [&](const char* what, const std::string& name, double sklearn_ms) {
      const auto it = ours.find(name);
      if (it == ours.end()) return;
      std::printf("%6d %-34s %12.2f %12.2f %8.1f\n", n, what, it->second, sklearn_ms,
                  sklearn_ms / it->second);
    };
    const std::string arg = "/" + std::to_string(n);
    row("LML + gradient (fixed)", "BM_FactorizeLikelihoodGradient" + arg + "",
        1e3 * sk.at("lml_gradient_seconds"));
    row("fit fixed + predict 10k", "BM_FitFixedAndPredict10k" + arg,
        1e3 * sk.at("fit_predict_seconds"));
    row("hyperparameter fit from scratch",
        "BM_FitFromScratch" + arg + "/iterations:" + std::to_string(kFitsPerMeasurement),
        1e3 * sk.at("fit_seconds"));
    if (our_fit_lml.count(n)) {
      std::printf("%6d   optimum LML: tactex %.6f, sklearn %.6f (difference %+.2e)\n", n,
                  our_fit_lml[n], sk.at("fit_log_marginal_likelihood"),
                  our_fit_lml[n] - sk.at("fit_log_marginal_likelihood"));
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RecordingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  if (!std::getenv("TACTEX_BENCH_NO_SKLEARN")) printRatios(reporter.milliseconds);
  benchmark::Shutdown();
  return 0;
}
