// Joint posterior samples of the shape belief for the scorer: 64 samples on the default
// 2,050-direction grid (latLong(64, 32)), from a belief of N points on three sections of an
// ellipsoid (semi-axes 25, 18 and 12 mm) with 0.5 mm noise, with the hyperparameters a fit finds
// on them. (A sphere is a poor stand-in: its radius carries no signal, and the fit then settles
// on a degenerate length scale.) The kernel argument indexes gpKernelNames(): 0 the paper's
// squared exponential, 1 Matern 5/2, 2 Matern 3/2.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>

#include "band_cloud.hpp"
#include "tactex/estimation/belief/shape_belief.hpp"

namespace {

using namespace tactex::estimation;

// Three sections of an ellipsoid (semi-axes 25, 18 and 12 mm), 0.5 mm noise.
Eigen::Matrix3Xd threeSections(int count, std::mt19937_64& rng) {
  const Eigen::Vector3d semi_axes(0.025, 0.018, 0.012);
  return tactex::bench::bandCloud(
      count, 0.2, 0.0005, Eigen::Vector3d::Zero(),
      [&](const Eigen::Vector3d& u) { return 1.0 / u.cwiseQuotient(semi_axes).norm(); }, rng);
}

void BM_JointSamplesOnDefaultGrid(benchmark::State& state) {
  std::mt19937_64 rng(3);
  ShapeBeliefOptions options;
  options.centre = Eigen::Vector3d::Zero();
  if (state.range(1) > 0) options.fourier_features = static_cast<int>(state.range(1));
  options.kernel = gpKernelNames().at(static_cast<std::size_t>(state.range(2)));
  ShapeBelief belief(options);
  belief.fit(threeSections(static_cast<int>(state.range(0)), rng), rng);
  const auto grid = std::make_shared<const DirectionGrid>(DirectionGrid::latLong(64, 32));
  for (auto _ : state) {
    SurfaceSamples samples = belief.sample(grid, 64, rng);
    benchmark::DoNotOptimize(samples.radius.data());
  }
  state.counters["points"] = static_cast<double>(belief.pointCount());
  state.counters["directions"] = static_cast<double>(grid->size());
  state.counters["length_scale"] = belief.hyperparameters().length_scale;
  state.counters["features"] = belief.options().fourier_features;
}
// Points N with the default features (0) for each kernel (600: the belief a mission keeps at
// step 5, UpdateBelief's max_points), then the feature count F at N = 500.
BENCHMARK(BM_JointSamplesOnDefaultGrid)
    ->ArgNames({"points", "features", "kernel"})
    ->ArgsProduct({{150, 500, 600, 1000, 2000}, {0}, {0, 1, 2}})
    ->Args({500, 512, 0})
    ->Args({500, 2048, 0})
    ->Args({500, 4096, 0})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
