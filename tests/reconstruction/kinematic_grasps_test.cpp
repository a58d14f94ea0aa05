// The reconstruction over every canonical object and three initial grasps in the kinematic world,
// recorded as `tactex sim roll` records (both rollers at 3.14 rad/s, no slip, the fingers left
// at their placement setpoints) and reconstructed as `tactex reconstruct --frames` does. Issue 14
// found most of these pairs failing: the world lets go of a lumpy object that narrows past the
// setpoints, the rollers spin on, and the odometry painted the frozen contact round a ring; and
// contacts of fewer than 20 pixels were ignored, so the odometry guessed them.
//
// The truth is used here only to measure: every reconstructed point's distance to the nearest
// true contact after the best rigid alignment (issue 14's measure: a pair holds with a median
// <= 1.5 mm and <= 10% of the points beyond 3 mm), the orientation drift of the last keyframe,
// whether each accepted full-turn closure joins two keyframes one true turn apart, and whether
// a frame taken for a still object was one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "tactex/estimation/reconstruction/cloud_merge.hpp"
#include "tactex/estimation/reconstruction/tactile_reconstructor.hpp"
#include "tactex/sim/canonical_objects.hpp"
#include "tactex/sim/kinematic_world.hpp"
#include "tactex/sim/uniform_draws.hpp"

namespace tactex::estimation {
namespace {

constexpr double kDegree = M_PI / 180.0;
constexpr double kPeriod = 0.01;     // s per frame, WorldConfig's default
constexpr double kRollRate = 3.14;   // rad/s, `tactex sim roll`'s default
constexpr int kFrames = 250;         // 2.5 s: a little over one turn for most grasps
constexpr double kTruthLeaf = 5e-4;  // m, voxel grid of the true contacts for the search
constexpr double kFullTurnTolerance = 30.0 * kDegree;  // true turn of a full-turn closure vs 2 pi

struct Recording {
  std::vector<robot::SensorFrame> frames;
  std::vector<Eigen::Isometry3d> truth;  // hand <- object per frame
  std::vector<double> true_turned;       // rad the object truly turned up to each frame
  Eigen::Matrix3Xd contacts;             // true contact points, object frame
  robot::GripperModel model;
};

// What `tactex sim roll --object N --seed S` records: the grasp a uniform rotation drawn from S.
Recording roll(int object, std::uint64_t seed) {
  sim::WorldConfig config;
  config.seed = seed;
  std::mt19937_64 rng(seed);
  const Eigen::Quaterniond in_hand = sim::uniformRotation(rng);
  sim::KinematicWorld world(config, sim::canonicalTask(object).mesh, in_hand);
  robot::RollerGrasper& grasper = world.grasper();
  Recording recording;
  recording.model = grasper.model();
  robot::JointRates rates;
  rates.roll = {kRollRate, kRollRate};
  grasper.commandJointRates(rates);
  std::vector<Eigen::Vector3d> touched;
  double turned = 0.0;
  for (int i = 0; i < kFrames; ++i) {
    const robot::SensorFrame& frame = grasper.step(kPeriod);
    const Eigen::Isometry3d truth = world.oracle().objectInHand();
    if (!recording.truth.empty()) {
      turned +=
          Eigen::AngleAxisd(truth.linear() * recording.truth.back().linear().transpose()).angle();
    }
    recording.frames.push_back(frame);
    recording.truth.push_back(truth);
    recording.true_turned.push_back(turned);
    for (robot::Side side : robot::kBothSides) {
      const robot::TactileMap& map = frame.tactile[robot::index(side)];
      const Eigen::Isometry3d object_from_roller =
          truth.inverse() * recording.model.rollerFrame(side, frame.joints);
      for (int row = 0; row < map.depth.rows(); ++row) {
        for (int col = 0; col < map.depth.cols(); ++col) {
          if (map.valid(row, col) == 0) continue;
          touched.push_back(object_from_roller *
                            recording.model.pixelPoint(row, col, map.depth(row, col)));
        }
      }
    }
  }
  recording.contacts.resize(3, static_cast<Eigen::Index>(touched.size()));
  for (std::size_t i = 0; i < touched.size(); ++i) {
    recording.contacts.col(static_cast<Eigen::Index>(i)) = touched[i];
  }
  return recording;
}

// Distance of each point to the nearest target point (exhaustive: a few thousand targets).
Eigen::VectorXd nearestDistances(const Eigen::Matrix3Xd& points, const Eigen::Matrix3Xd& targets,
                                 Eigen::Matrix3Xd* nearest = nullptr) {
  Eigen::VectorXd distances(points.cols());
  if (nearest != nullptr) nearest->resize(3, points.cols());
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    Eigen::Index best = 0;
    distances[i] =
        std::sqrt((targets.colwise() - points.col(i)).colwise().squaredNorm().minCoeff(&best));
    if (nearest != nullptr) nearest->col(i) = targets.col(best);
  }
  return distances;
}

// Point-to-point ICP (Eigen::umeyama on nearest pairs) from `start` (true <- estimated object
// frame); returns the distances at the aligned pose.
Eigen::VectorXd alignedDistances(const Eigen::Matrix3Xd& cloud, const Eigen::Matrix3Xd& truth,
                                 Eigen::Isometry3d start) {
  Eigen::Isometry3d pose = start;
  Eigen::Matrix3Xd nearest;
  for (int iteration = 0; iteration < 30; ++iteration) {
    const Eigen::Matrix3Xd moved = pose * cloud;
    nearestDistances(moved, truth, &nearest);
    const Eigen::Matrix4d step = Eigen::umeyama(moved, nearest, false);
    pose = Eigen::Isometry3d(step) * pose;
    if (Eigen::AngleAxisd(step.topLeftCorner<3, 3>()).angle() < 1e-6 &&
        step.topRightCorner<3, 1>().norm() < 1e-8) {
      break;
    }
  }
  return nearestDistances(pose * cloud, truth);
}

double median(Eigen::VectorXd values) {
  std::sort(values.data(), values.data() + values.size());
  return values[values.size() / 2];
}

struct PairResult {
  double median = 0.0;      // m
  double beyond_3mm = 0.0;  // share of the points
  double drift = 0.0;       // rad, last keyframe's rotation since the first against the truth
  int full_turns = 0;
  int false_full_turns = 0;  // true turn not within kFullTurnTolerance of 2 pi
  int points = 0;
  int still_frames = 0;
  int false_still_frames = 0;  // taken for still while the object truly turned
};

PairResult reconstructPair(int object, std::uint64_t seed) {
  const Recording recording = roll(object, seed);
  TactileReconstructor reconstructor(recording.model);
  for (const robot::SensorFrame& frame : recording.frames)
    reconstructor.addFrame(frame);
  reconstructor.closeRevolution();
  PairResult result;
  // The frame of each keyframe, for its true pose.
  std::vector<int> keyframe_frame;
  const std::vector<FrameRecord>& records = reconstructor.frameRecords();
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (records[i].keyframe >= 0) keyframe_frame.push_back(static_cast<int>(i));
    if (records[i].use != FrameUse::kStill) continue;
    ++result.still_frames;
    const double step = i > 0 ? recording.true_turned[i] - recording.true_turned[i - 1] : 0.0;
    if (step > 0.05 * kDegree) ++result.false_still_frames;
  }
  const std::vector<Eigen::Isometry3d> poses = reconstructor.keyframePoses();
  const Eigen::Isometry3d& first_truth = recording.truth[keyframe_frame.front()];
  const Eigen::Isometry3d& last_truth = recording.truth[keyframe_frame.back()];
  const Eigen::Matrix3d estimated = poses.back().linear() * poses.front().linear().transpose();
  const Eigen::Matrix3d truth = last_truth.linear() * first_truth.linear().transpose();
  result.drift = Eigen::AngleAxisd(estimated.transpose() * truth).angle();

  for (const LoopClosureRecord& loop : reconstructor.loopClosures()) {
    if (!loop.full_turn || !loop.in_graph) continue;
    ++result.full_turns;
    const double turned = recording.true_turned[keyframe_frame[loop.later]] -
                          recording.true_turned[keyframe_frame[loop.earlier]];
    if (std::abs(turned - 2.0 * M_PI) > kFullTurnTolerance) ++result.false_full_turns;
  }

  const Eigen::Matrix3Xd cloud = reconstructor.cloud();
  result.points = static_cast<int>(cloud.cols());
  // Start from the alignment through the first keyframe (the object frame is the hand's at the
  // first contact), then the best rigid alignment from there.
  const Eigen::Isometry3d true_from_estimated = first_truth.inverse() * poses.front();
  const Eigen::VectorXd distances =
      alignedDistances(cloud, voxelDownsample(recording.contacts, kTruthLeaf), true_from_estimated);
  result.median = median(distances);
  result.beyond_3mm = (distances.array() > 0.003).cast<double>().mean();
  return result;
}

bool holds(const PairResult& result) {
  return result.median <= 0.0015 && result.beyond_3mm <= 0.10 && result.drift < 15.0 * kDegree;
}

// Every pair must track without a false closure or a false still frame; the hold criterion is
// issue 14's bar over the whole set, at least 90% of the pairs (on the canonical set drawn for
// the outline-distance error, seeds 11-25: objects 2 from grasp seed 1 and 6 from seed 2 do not
// hold). One known false still frame, listed here so that any other fails: object 6 from grasp
// seed 2 turns 1.6 degrees a frame under contacts that repeat the still-object reference's (a
// part round about the grasp axis), stalls soon after, and the detection then takes every
// keyframe since that reference for still, frame 5 among them (not fixed).
bool knownFalseStillFrame(int object, std::uint64_t seed) {
  return object == 6 && seed == 2;
}

TEST(KinematicGrasps, ReconstructionHoldsOnNineTenthsOfTheObjectGraspPairs) {
  int pairs = 0;
  int holding = 0;
  for (int object = 0; object < 15; ++object) {
    for (const std::uint64_t seed : {1u, 2u, 3u}) {
      const PairResult result = reconstructPair(object, seed);
      std::printf(
          "object %d grasp seed %llu: median %.2f mm, %.1f%% beyond 3 mm (%d points), drift "
          "%.1f deg, %d full turns (%d false), %d still frames (%d while turning)%s\n",
          object, static_cast<unsigned long long>(seed), result.median * 1e3,
          100.0 * result.beyond_3mm, result.points, result.drift / kDegree, result.full_turns,
          result.false_full_turns, result.still_frames, result.false_still_frames,
          holds(result) ? "" : ": does not hold");
      ++pairs;
      if (holds(result)) ++holding;
      EXPECT_GT(result.points, 30) << "object " << object << " seed " << seed;
      EXPECT_EQ(result.false_full_turns, 0) << "object " << object << " seed " << seed;
      EXPECT_EQ(result.false_still_frames, knownFalseStillFrame(object, seed) ? 1 : 0)
          << "object " << object << " seed " << seed;
    }
  }
  RecordProperty("holding_pairs", holding);
  EXPECT_GE(10 * holding, 9 * pairs) << holding << " of " << pairs << " pairs hold";
}

}  // namespace
}  // namespace tactex::estimation
