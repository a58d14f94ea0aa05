// Cost of one fit-scoring pass (all orientations of the default grid, 510 tilts x 72 axial
// steps, all samples) and of one acquisition step (UCB choice plus the exact section scores of
// the chosen orientation), on a smooth random star-shaped belief with correlated per-sample
// perturbations. Run in Release on one core. The Time/CPU columns are ms per pass or step;
// counters: orientation x sample pairs scored per second and time per pair; the argument sweeps
// show how the time grows with the direction-grid size (first argument: latLong(a, a / 2)) and with
// the sample count (second).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cmath>
#include <memory>
#include <random>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "tactex/estimation/scoring/acquisition.hpp"
#include "tactex/estimation/scoring/fit_scorer.hpp"

namespace {

using namespace tactex::estimation;

// A smooth star-shaped radius function: mean radius times exp of random harmonics.
class StarShape {
 public:
  StarShape(double mean_radius, double amplitude, std::mt19937_64& rng) : radius_(mean_radius) {
    std::normal_distribution<double> normal(0.0, 1.0);
    for (int t = 0; t < 8; ++t) {
      axes_[t] = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
      phases_[t] = normal(rng);
      amplitudes_[t] = amplitude * normal(rng) / std::sqrt(8.0);
    }
  }
  double operator()(const Eigen::Vector3d& d) const {
    double e = 0.0;
    for (int t = 0; t < 8; ++t) {
      e += amplitudes_[t] * std::cos((1 + t % 3) * M_PI * axes_[t].dot(d) + phases_[t]);
    }
    return radius_ * std::exp(e);
  }

 private:
  double radius_;
  Eigen::Vector3d axes_[8];
  double phases_[8], amplitudes_[8];
};

long minorFaults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

// Returns the heap's free pages to the system, so the next allocations fault them in again.
void releaseFreedMemory() {
#ifdef __GLIBC__
  malloc_trim(0);
#endif
}

struct Problem {
  std::shared_ptr<const DirectionGrid> grid;
  SurfaceSamples samples;
  tactex::robot::HoleContour hole = tactex::robot::HoleContour::circle(0.02);
};

// Belief on a latLong(azimuths, azimuths / 2) grid; the hole is the mean shape's upright
// outline dilated by 1 mm, so some orientations fit and the pruning sees a realistic hole.
Problem makeProblem(int azimuths, int samples) {
  std::mt19937_64 rng(42);
  Problem p;
  p.grid = std::make_shared<const DirectionGrid>(DirectionGrid::latLong(azimuths, azimuths / 2));
  const StarShape shape(0.016, 0.35, rng);
  p.samples.grid = p.grid;
  p.samples.radius.resize(p.grid->size(), samples);
  for (int s = 0; s < samples; ++s) {
    const StarShape bump(1.0, 0.04, rng);
    for (int i = 0; i < p.grid->size(); ++i) {
      const Eigen::Vector3d d = p.grid->directions().col(i);
      p.samples.radius(i, s) = shape(d) * bump(d);
    }
  }
  const SectionContourer contourer(p.grid, 720);
  Eigen::Matrix3Xd points;
  Eigen::VectorXd mean_radius(p.grid->size());
  for (int i = 0; i < p.grid->size(); ++i)
    mean_radius[i] = shape(p.grid->directions().col(i));
  contourer.surfacePoints(Eigen::Matrix3d::Identity(), mean_radius, points);
  Eigen::VectorXd outline;
  contourer.outline(points, outline);
  p.hole = tactex::robot::HoleContour::fromUniformRadii(outline.array() + 0.001, 0.001);
  return p;
}

void BM_ScoringPass(benchmark::State& state) {
  const Problem p = makeProblem(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  FitScorer scorer(p.hole, p.grid, OrientationGrid::tiltGrid());
  OrientationScores scores;
  for (auto _ : state) {
    scorer.scoreOrientations(p.samples, scores);
    benchmark::DoNotOptimize(scores.mean.data());
  }
  const double pairs = static_cast<double>(scorer.orientations().size()) * state.range(1);
  state.counters["directions"] = p.grid->size();
  state.counters["samples"] = static_cast<double>(state.range(1));
  state.counters["orientations"] = scorer.orientations().size();
  state.counters["ori_x_samples_per_s"] =
      benchmark::Counter(pairs, benchmark::Counter::kIsIterationInvariantRate);
  // An inverted rate: seconds per pair, printed with an SI prefix.
  state.counters["time_per_ori_x_sample"] = benchmark::Counter(
      pairs, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetLabel("latLong(" + std::to_string(state.range(0)) + "," +
                 std::to_string(state.range(0) / 2) + ")");
}
// Default resolution first (2,050 directions, 64 samples); then growth with grid resolution
// (514 to 8,194 directions) and with sample count (16 to 256).
BENCHMARK(BM_ScoringPass)
    ->Args({64, 64})
    ->Args({32, 64})
    ->Args({48, 64})
    ->Args({96, 64})
    ->Args({128, 64})
    ->Args({64, 16})
    ->Args({64, 32})
    ->Args({64, 128})
    ->Args({64, 256})
    ->Unit(benchmark::kMillisecond);

void BM_Acquisition(benchmark::State& state) {
  const Problem p = makeProblem(64, 64);
  FitScorer scorer(p.hole, p.grid, OrientationGrid::tiltGrid());
  const OrientationScores scores = scorer.scoreOrientations(p.samples);
  std::mt19937_64 rng(3);
  const AcquisitionSettings settings{"ucb", 1.0};
  for (auto _ : state) {
    const SectionChoice choice = acquire(scorer, scores, p.samples, settings, rng);
    benchmark::DoNotOptimize(choice.section_height);
  }
}
BENCHMARK(BM_Acquisition)->Unit(benchmark::kMillisecond);

// Building the model and a scorer, `fresh_memory`: with the freed memory handed back to the
// system before every build, as a process's first build finds it, so that the page faults of
// fresh memory are part of the cost. Counter minor_faults: page faults per build.
void constructScorers(benchmark::State& state, bool fresh_memory) {
  const Problem p = makeProblem(64, 1);
  long faults = 0;
  for (auto _ : state) {
    if (fresh_memory) {
      state.PauseTiming();
      releaseFreedMemory();
      state.ResumeTiming();
    }
    const long before = minorFaults();
    FitScorer scorer(p.hole, p.grid, OrientationGrid::tiltGrid());
    benchmark::DoNotOptimize(&scorer);
    faults += minorFaults() - before;
  }
  state.counters["minor_faults"] =
      benchmark::Counter(static_cast<double>(faults), benchmark::Counter::kAvgIterations);
}

// Rebuilding in memory the process already holds.
void BM_ScorerConstruction(benchmark::State& state) {
  constructScorers(state, false);
}
BENCHMARK(BM_ScorerConstruction)->Unit(benchmark::kMillisecond);

// What a further thread pays to score against a model that is already built: its buffers.
void BM_ScorerOnSharedModel(benchmark::State& state) {
  const Problem p = makeProblem(64, 1);
  const auto model =
      std::make_shared<const FitScorerModel>(p.hole, p.grid, OrientationGrid::tiltGrid());
  long faults = 0;
  for (auto _ : state) {
    const long before = minorFaults();
    FitScorer scorer(model);
    benchmark::DoNotOptimize(&scorer);
    faults += minorFaults() - before;
  }
  state.counters["minor_faults"] =
      benchmark::Counter(static_cast<double>(faults), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_ScorerOnSharedModel)->Unit(benchmark::kMicrosecond);

// A process's first build. Last, since it leaves the heap trimmed for whatever runs next.
void BM_ScorerConstructionInFreshMemory(benchmark::State& state) {
  constructScorers(state, true);
}
BENCHMARK(BM_ScorerConstructionInFreshMemory)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
