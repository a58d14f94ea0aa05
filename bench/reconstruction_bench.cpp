// Reconstruction speed: ICP between two neighbouring keyframes (both rollers' patches of the
// closed-form ellipsoid scene, 3 degrees apart, seeded 10% off) and a pose-graph optimization
// of one revolution (120 keyframes, chain of odometry + ICP edges, loop edges every 3rd); and
// the closing of each section of a five-section kinematic scan, with every revolution moving
// at each closing and with only the newest one or two (ReconstructorOptions::moving_revolutions).
#include <benchmark/benchmark.h>

#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "../tests/reconstruction/synthetic_scene.hpp"
#include "tactex/estimation/reconstruction/patch_registration.hpp"
#include "tactex/estimation/reconstruction/pose_graph.hpp"
#include "tactex/estimation/reconstruction/tactile_patch.hpp"
#include "tactex/estimation/reconstruction/tactile_reconstructor.hpp"
#include "tactex/geometry/se3.hpp"
#include "tactex/sim/canonical_objects.hpp"
#include "tactex/sim/kinematic_world.hpp"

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

// Frames of canonical object 0 in the kinematic world (10% slip), scanned as the mission's
// exploration does: each section rolls until the reconstructor recognises the full turn and a
// tenth of a turn on (at most 1.6 turns), then the rollers pitch on to the next section. The
// closings happen after `closes_after[s]` frames.
struct SectionFrames {
  robot::GripperModel model;
  std::vector<robot::SensorFrame> frames;
  std::vector<std::size_t> closes_after;
};

const SectionFrames& fiveSections() {
  static const SectionFrames recorded = [] {
    constexpr double kPeriod = 0.01, kSqueeze = 0.005;
    sim::WorldConfig config;
    config.slip.fraction = 0.1;
    config.depth_noise_sigma = 2e-5;
    config.seed = 11;
    sim::KinematicWorld world(config, sim::canonicalTask(0).mesh, Eigen::Quaterniond::Identity());
    robot::RollerGrasper& grasper = world.grasper();
    estimation::TactileReconstructor reconstructor(grasper.model());
    SectionFrames out;
    out.model = grasper.model();
    const auto step = [&] {
      for (robot::Side side : robot::kBothSides) {
        grasper.commandFingerSetpoint(side,
                                      grasper.latest().joints[robot::fingerJoint(side)] - kSqueeze);
      }
      out.frames.push_back(grasper.step(kPeriod));
      reconstructor.addFrame(out.frames.back());
    };
    out.frames.push_back(grasper.latest());
    reconstructor.addFrame(out.frames.back());
    for (int section = 0; section < 5; ++section) {
      if (section > 0) {
        robot::JointRates pitch;
        pitch.pitch = {0.5, 0.5};
        grasper.commandJointRates(pitch);
        for (int frame = 0; frame < 90; ++frame)  // 0.45 rad
          step();
      }
      robot::JointRates roll;
      roll.roll = {M_PI, M_PI};
      grasper.commandJointRates(roll);
      const double start = reconstructor.turnedAngle();
      double until = start + 1.6 * 2.0 * M_PI;
      while (reconstructor.turnedAngle() < until) {
        step();
        if (reconstructor.fullTurnDetected()) {
          until = std::min(until, reconstructor.turnedAngle() + 0.1 * 2.0 * M_PI);
        }
      }
      grasper.commandJointRates(robot::JointRates{});
      static_cast<void>(reconstructor.closeRevolution());
      out.closes_after.push_back(out.frames.size());
    }
    return out;
  }();
  return recorded;
}

double processSeconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// Replays the frames; the time is the closings' CPU time alone, and counters close_s give each
// section's closing in CPU ms (s from 1), keyframes its keyframe count.
void BM_SectionClosings(benchmark::State& state) {
  const SectionFrames& recorded = fiveSections();
  estimation::ReconstructorOptions options;
  options.moving_revolutions = static_cast<int>(state.range(0));
  std::vector<double> per_section(recorded.closes_after.size(), 0.0);
  std::size_t keyframes = 0;
  for (auto _ : state) {
    estimation::TactileReconstructor reconstructor(recorded.model, options);
    double closing = 0.0;
    std::size_t next = 0;
    for (std::size_t s = 0; s < recorded.closes_after.size(); ++s) {
      for (; next < recorded.closes_after[s]; ++next)
        reconstructor.addFrame(recorded.frames[next]);
      const double start = processSeconds();
      benchmark::DoNotOptimize(reconstructor.closeRevolution());
      const double seconds = processSeconds() - start;
      per_section[s] += seconds;
      closing += seconds;
    }
    keyframes = reconstructor.keyframePoses().size();
    state.SetIterationTime(closing);
  }
  for (std::size_t s = 0; s < per_section.size(); ++s) {
    state.counters["close_" + std::to_string(s + 1)] =
        1e3 * per_section[s] / static_cast<double>(state.iterations());
  }
  state.counters["keyframes"] = static_cast<double>(keyframes);
}
BENCHMARK(BM_SectionClosings)
    ->ArgName("moving")
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(3)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
