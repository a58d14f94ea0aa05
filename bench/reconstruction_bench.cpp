// Reconstruction speed: ICP between two neighbouring keyframes (both rollers' patches of the
// closed-form ellipsoid scene, 3 degrees apart, seeded 10% off) and a pose-graph optimization
// of one revolution (120 keyframes, chain of odometry + ICP edges, loop edges every 3rd).
#include <benchmark/benchmark.h>

#include <random>

#include "../tests/reconstruction/synthetic_scene.hpp"
#include "tactex/estimation/reconstruction/patch_registration.hpp"
#include "tactex/estimation/reconstruction/pose_graph.hpp"
#include "tactex/estimation/reconstruction/tactile_patch.hpp"
#include "tactex/geometry/se3.hpp"

namespace {

using namespace tactex;

using test::StackedPatches;

StackedPatches patchesOf(const robot::SensorFrame& frame, const robot::GripperModel& model) {
  StackedPatches stacked;
  for (robot::Side side : robot::kBothSides) {
    estimation::TactilePatch patch;
    estimation::backProjectMap(model, side, frame.joints, frame.tactile[robot::index(side)], patch);
    stacked.append(patch);
  }
  return stacked;
}

void BM_IcpNeighbouringMaps(benchmark::State& state) {
  const robot::GripperModel model;
  test::ScanSettings scan;
  scan.turn = 0.06;
  scan.roll_step = 0.055;  // one step ~ one keyframe (3 degrees)
  scan.depth_noise = 2e-5;
  const test::SyntheticScan frames = test::rollEllipsoid(model, test::Ellipsoid{}, scan, 1);
  const StackedPatches target = patchesOf(frames.frames[0], model);
  const StackedPatches source = patchesOf(frames.frames[1], model);
  const Eigen::Isometry3d truth = frames.object_in_hand[0] * frames.object_in_hand[1].inverse();
  const Eigen::Isometry3d seed =
      geometry::se3Exp(1.1 * geometry::se3Log(truth));  // odometry over-turns by slip
  estimation::PatchRegistration registration;
  registration.setTarget(target.points, target.normals);
  for (auto _ : state) {
    benchmark::DoNotOptimize(registration.align(source.points, source.normals, seed));
  }
  state.counters["points"] = static_cast<double>(source.points.cols());
}
BENCHMARK(BM_IcpNeighbouringMaps)->Unit(benchmark::kMillisecond);

void BM_PoseGraphOneRevolution(benchmark::State& state) {
  const int count = 120;
  std::mt19937_64 rng(2);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Eigen::Isometry3d> truth;
  for (int k = 0; k < count; ++k) {
    geometry::Vector6d twist = geometry::Vector6d::Zero();
    twist[1] = 2.0 * M_PI * k / count;
    truth.push_back(geometry::se3Exp(twist));
  }
  estimation::PoseGraph initial;
  Eigen::Isometry3d integrated = truth[0];
  initial.addNode(integrated);
  for (int k = 1; k < count; ++k) {
    geometry::Vector6d slip = geometry::Vector6d::Zero();
    slip[1] = 0.1 * 2.0 * M_PI / count;
    for (int i = 0; i < 6; ++i)
      slip[i] += 1e-3 * gauss(rng);
    const Eigen::Isometry3d measured = truth[k - 1].inverse() * truth[k] * geometry::se3Exp(slip);
    integrated = integrated * measured;
    initial.addNode(integrated);
    initial.addEdge({k - 1, k, measured, geometry::Matrix6d::Identity() * 1e4});
    initial.addEdge(
        {k - 1, k, truth[k - 1].inverse() * truth[k], geometry::Matrix6d::Identity() * 1e5});
  }
  for (int k = count / 2; k < count; k += 3) {
    initial.addEdge({k - count / 2, k, truth[k - count / 2].inverse() * truth[k],
                     geometry::Matrix6d::Identity() * 1e5});
  }
  for (auto _ : state) {
    estimation::PoseGraph graph = initial;
    benchmark::DoNotOptimize(graph.optimize());
  }
}
BENCHMARK(BM_PoseGraphOneRevolution)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
