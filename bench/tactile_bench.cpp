// Speed of the kinematic mode: frames per second of KinematicWorld::step (64 x 32 pixels per
// roller, both rollers, encoder/depth/slip noise on) while rolling a ~2000-face box, and of
// the tactile renderer alone. Target: >= 10,000 frames/s on one core. Run in Release.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/sim/kinematic_world.hpp"
#include "tactex/sim/tactile_renderer.hpp"

namespace {

using namespace tactex;

// 6 faces x 13 x 13 squares x 2 = 2028 triangles, edges of about 1.4-2.3 mm.
geometry::TriangleMesh benchObject() {
  return geometry::boxMesh(2.0 * Eigen::Vector3d(0.012, 0.015, 0.009), 13);
}

sim::WorldConfig noisyConfig() {
  sim::WorldConfig config;
  config.depth_noise_sigma = 2e-4;
  config.slip.fraction = 0.1;
  config.slip.noise_sigma = 0.05;
  return config;
}

void BM_KinematicWorldStep(benchmark::State& state) {
  sim::KinematicWorld world(noisyConfig(), benchObject(),
                            Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX())));
  robot::RollerGrasper& grasper = world.grasper();
  robot::JointRates rates;
  rates.roll = {3.0, 3.0};
  rates.pitch = {state.range(0) ? 0.2 : 0.0, state.range(0) ? 0.2 : 0.0};
  grasper.commandJointRates(rates);
  int frames = 0;
  for (auto _ : state) {
    // Sweep the pitch back and forth so it never sits at a limit.
    if (state.range(0) && ++frames % 200 == 0) {
      rates.pitch = {-rates.pitch[0], -rates.pitch[1]};
      grasper.commandJointRates(rates);
    }
    benchmark::DoNotOptimize(grasper.step(0.01).tactile[0].depth.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_KinematicWorldStep)->Arg(0)->Arg(1)->ArgName("pitching");

// Both rollers' maps for poses recorded from a rolling world, cycled.
void BM_TactileRenderBothRollers(benchmark::State& state) {
  const geometry::TriangleMesh mesh = benchObject();
  sim::WorldConfig config;
  sim::KinematicWorld world(config, mesh, Eigen::Quaterniond::Identity());
  robot::JointRates rates;
  rates.roll = {3.0, 3.0};
  world.grasper().commandJointRates(rates);
  std::vector<std::array<Eigen::Isometry3d, 2>> poses;
  for (int i = 0; i < 256; ++i) {
    const robot::SensorFrame& frame = world.grasper().step(0.01);
    std::array<Eigen::Isometry3d, 2> pair;
    for (robot::Side side : robot::kBothSides) {
      pair[robot::index(side)] =
          config.gripper.rollerFrame(side, frame.joints).inverse() * world.oracle().objectInHand();
    }
    poses.push_back(pair);
  }
  const sim::TactileRenderer renderer(config.gripper, world.oracle().objectMesh());
  std::mt19937_64 rng(1);
  std::array<robot::TactileMap, 2> maps;
  std::size_t next = 0;
  for (auto _ : state) {
    const auto& pair = poses[next++ % poses.size()];
    renderer.render(pair[0], 2e-4, rng, maps[0]);
    renderer.render(pair[1], 2e-4, rng, maps[1]);
    benchmark::DoNotOptimize(maps[0].depth.data());
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TactileRenderBothRollers);

}  // namespace

BENCHMARK_MAIN();
