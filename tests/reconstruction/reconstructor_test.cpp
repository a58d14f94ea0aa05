// The whole chain on the closed-form ellipsoid scene: drift with and without ICP and loop
// closure, cloud accuracy, and what a bad frame does to the state.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

#include "reconstruction/synthetic_scene.hpp"
#include "tactex/estimation/reconstruction/tactile_reconstructor.hpp"

namespace tactex::estimation {
namespace {

constexpr double kDegree = M_PI / 180.0;

struct RevolutionResult {
  double odometry_drift = 0.0;  // rad
  double tracked_drift = 0.0;   // rad, after loop closure
  double cloud_rms = 0.0;       // m, distance of cloud points to the true surface
  double cloud_max = 0.0;
  int loop_closures = 0;
  int icp_keyframes = 0;
  int keyframes = 0;
};

RevolutionResult scanAndReconstruct(const test::Ellipsoid& object, const test::ScanSettings& scan,
                                    std::uint64_t seed) {
  const robot::GripperModel model;
  const test::SyntheticScan frames = test::rollEllipsoid(model, object, scan, seed);
  // The synthetic ellipsoid's contacts (~500 pixels at 1.2 mm) are large enough for ICP between
  // neighbouring keyframes, which is off by default (see ReconstructorOptions::sequential_icp).
  ReconstructorOptions options;
  options.sequential_icp = true;
  TactileReconstructor reconstructor(model, options);
  for (const robot::SensorFrame& frame : frames.frames)
    reconstructor.addFrame(frame);
  RevolutionResult result;
  const Eigen::Isometry3d first = reconstructor.keyframePoses().front();
  result.odometry_drift =
      test::rotationDrift(first, reconstructor.odometryPose(), frames.object_in_hand.front(),
                          frames.object_in_hand.back());
  const RevolutionSummary summary = reconstructor.closeRevolution();
  result.loop_closures = summary.loop_closures;
  result.tracked_drift =
      test::rotationDrift(reconstructor.keyframePoses().front(), reconstructor.currentPose(),
                          frames.object_in_hand.front(), frames.object_in_hand.back());
  for (const FrameRecord& record : reconstructor.frameRecords()) {
    if (record.keyframe >= 0) ++result.keyframes;
    if (record.use == FrameUse::kIcp || record.use == FrameUse::kIcpPartial) ++result.icp_keyframes;
  }
  // Estimated object frame -> true object frame, through the first frame.
  const Eigen::Isometry3d true_from_estimated =
      frames.object_in_hand.front().inverse() * reconstructor.keyframePoses().front();
  const Eigen::Matrix3Xd cloud = reconstructor.cloud();
  double sum = 0.0;
  for (Eigen::Index i = 0; i < cloud.cols(); ++i) {
    const double distance = std::abs(object.signedDistance(true_from_estimated * cloud.col(i)));
    sum += distance * distance;
    result.cloud_max = std::max(result.cloud_max, distance);
  }
  result.cloud_rms = std::sqrt(sum / std::max<Eigen::Index>(1, cloud.cols()));
  return result;
}

// A full revolution with 10% slip and sequential ICP. The chain composes over a hundred
// keyframe steps, so it also checks that the poses stay on SO(3): Isometry3d's inverse
// transposes the rotation, which amplifies rounding from keyframe to keyframe unless the
// poses are re-orthonormalized, and sheared ICP seeds would then fail the registrations.
TEST(TactileReconstructor, LoopClosureRemovesSlipDriftOnAnEllipsoid) {
  test::ScanSettings scan;
  scan.slip = 0.1;
  scan.depth_noise = 2e-5;
  const RevolutionResult result = scanAndReconstruct(test::Ellipsoid{}, scan, 7);
  RecordProperty("odometry_drift_deg", std::to_string(result.odometry_drift / kDegree));
  RecordProperty("icp_loop_drift_deg", std::to_string(result.tracked_drift / kDegree));
  std::printf(
      "odometry drift %.2f deg, ICP + loop closure %.2f deg, %d loops, %d/%d ICP keyframes,"
      " cloud rms %.3f mm max %.3f mm\n",
      result.odometry_drift / kDegree, result.tracked_drift / kDegree, result.loop_closures,
      result.icp_keyframes, result.keyframes, result.cloud_rms * 1e3, result.cloud_max * 1e3);
  // 10% slip over a full turn loses about 0.1 * 2 pi of rotation to odometry.
  EXPECT_GT(result.odometry_drift, 0.05 * 2.0 * M_PI);
  EXPECT_LT(result.tracked_drift, 0.1 * result.odometry_drift);
  EXPECT_GT(result.loop_closures, 0);
  EXPECT_GT(result.icp_keyframes, result.keyframes * 3 / 4);
  // Points on the true surface within a few noise sigmas after the loop is closed.
  EXPECT_LT(result.cloud_rms, 3e-4);
}

TEST(TactileReconstructor, NanFrameIsRefusedAndLeavesTheStateIntact) {
  const robot::GripperModel model;
  test::ScanSettings scan;
  scan.turn = 0.6;
  const test::SyntheticScan frames = test::rollEllipsoid(model, test::Ellipsoid{}, scan, 3);
  TactileReconstructor with_bad_frame(model);
  TactileReconstructor reference(model);
  const std::size_t half = frames.frames.size() / 2;
  for (std::size_t k = 0; k < half; ++k) {
    with_bad_frame.addFrame(frames.frames[k]);
    reference.addFrame(frames.frames[k]);
  }
  robot::SensorFrame bad = frames.frames[half];
  bad.tactile[1].depth(5, 7) = std::numeric_limits<float>::quiet_NaN();
  const auto records_before = with_bad_frame.frameRecords().size();
  const Eigen::Isometry3d pose_before = with_bad_frame.currentPose();
  try {
    with_bad_frame.addFrame(bad);
    FAIL() << "a NaN depth was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("row 5, col 7"), std::string::npos) << error.what();
  }
  EXPECT_EQ(with_bad_frame.frameRecords().size(), records_before);
  EXPECT_TRUE(with_bad_frame.currentPose().isApprox(pose_before, 0.0));
  // Continuing gives exactly what a run that never saw the bad frame gives.
  for (std::size_t k = half; k < frames.frames.size(); ++k) {
    with_bad_frame.addFrame(frames.frames[k]);
    reference.addFrame(frames.frames[k]);
  }
  EXPECT_TRUE(with_bad_frame.currentPose().isApprox(reference.currentPose(), 0.0));
  EXPECT_EQ(with_bad_frame.keyframePoses().size(), reference.keyframePoses().size());
}

// A dropped object: the rollers keep turning, the fingers close past each other (the
// contacts cross, so nothing can be between them) and the maps go blank. The estimate must
// neither throw nor turn with the rollers.
TEST(TactileReconstructor, FramesWithTheRollersClosedOnNothingLeaveThePose) {
  const robot::GripperModel model;
  test::ScanSettings scan;
  scan.turn = 0.6;
  const test::SyntheticScan frames = test::rollEllipsoid(model, test::Ellipsoid{}, scan, 3);
  TactileReconstructor reconstructor(model);
  const std::size_t half = frames.frames.size() / 2;
  for (std::size_t k = 0; k < half; ++k)
    reconstructor.addFrame(frames.frames[k]);
  const Eigen::Isometry3d pose_before = reconstructor.currentPose();
  const double turned_before = reconstructor.turnedAngle();
  // At finger_min each roller's surface lies past the grasp centre.
  ASSERT_LT(model.finger_offset + model.limits.finger_min, model.roller_radius);
  for (std::size_t k = half; k < frames.frames.size(); ++k) {
    robot::SensorFrame empty = frames.frames[k];
    for (robot::Side side : robot::kBothSides) {
      empty.joints[robot::fingerJoint(side)] = model.limits.finger_min;
      empty.tactile[robot::index(side)].valid.setZero();
      empty.tactile[robot::index(side)].depth.setZero();
    }
    ASSERT_NO_THROW(reconstructor.addFrame(empty)) << "frame " << k;
    EXPECT_EQ(reconstructor.frameRecords().back().use, FrameUse::kEmptyGrasp) << "frame " << k;
  }
  EXPECT_TRUE(reconstructor.currentPose().isApprox(pose_before, 0.0));
  EXPECT_EQ(reconstructor.turnedAngle(), turned_before);
  EXPECT_STREQ(toString(FrameUse::kEmptyGrasp), "empty grasp");
}

TEST(TactileReconstructor, TimeGoingBackwardsIsRefused) {
  const robot::GripperModel model;
  test::ScanSettings scan;
  scan.turn = 0.1;
  const test::SyntheticScan frames = test::rollEllipsoid(model, test::Ellipsoid{}, scan, 3);
  TactileReconstructor reconstructor(model);
  reconstructor.addFrame(frames.frames[3]);
  EXPECT_THROW(reconstructor.addFrame(frames.frames[1]), std::invalid_argument);
  EXPECT_EQ(reconstructor.frameRecords().size(), 1U);
}

TEST(TactileReconstructor, ShortScanCloudLiesOnTheSurface) {
  // Forty degrees without slip or noise: the cloud in the true object frame lies on the
  // ellipsoid to within the discretization of the maps.
  const robot::GripperModel model;
  const test::Ellipsoid object;
  test::ScanSettings scan;
  scan.turn = 0.7;
  scan.slip = 0.0;
  const test::SyntheticScan frames = test::rollEllipsoid(model, object, scan, 3);
  const FrameReconstruction result = reconstructFromFrames(frames.frames, model);
  ASSERT_GT(result.cloud.cols(), 100);
  const Eigen::Isometry3d true_from_estimated =
      frames.object_in_hand.front().inverse() * result.keyframe_poses.front();
  double worst = 0.0;
  for (Eigen::Index i = 0; i < result.cloud.cols(); ++i) {
    worst =
        std::max(worst, std::abs(object.signedDistance(true_from_estimated * result.cloud.col(i))));
  }
  EXPECT_LT(worst, 5e-4);
}

}  // namespace
}  // namespace tactex::estimation
