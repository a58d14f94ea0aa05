// The reconstruction evaluation's measuring pieces on clouds whose answer is known (the true
// contacts themselves, moved rigidly, pushed off a sphere), the closure checks on a synthetic
// roll, the grasp grid's even subsets, and one case end to end.
#include "tactex/evaluation/reconstruction_evaluation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "tactex/estimation/reconstruction/cloud_merge.hpp"
#include "tactex/evaluation/grasp_grid.hpp"
#include "tactex/geometry/so3.hpp"

namespace tactex::evaluation {
namespace {

constexpr double kDegree = M_PI / 180.0;

// The truth of a short roll of canonical object 2 from grasp 0 in the kinematic world.
const SectionRoll& shortRoll() {
  static const SectionRoll roll = [] {
    SectionRollSpec spec;
    spec.object_in_hand = initialGraspInHand(0);
    spec.seconds = 1.5;
    return rollSection(sim::canonicalTask(2), spec);
  }();
  return roll;
}

Eigen::Matrix3Xd everyNth(const Eigen::Matrix3Xd& points, Eigen::Index n) {
  Eigen::Matrix3Xd out(3, (points.cols() + n - 1) / n);
  for (Eigen::Index i = 0; i < out.cols(); ++i)
    out.col(i) = points.col(i * n);
  return out;
}

// Points spread evenly over a sphere of `radius` about the origin (a Fibonacci lattice).
Eigen::Matrix3Xd spherePoints(int count, double radius) {
  Eigen::Matrix3Xd points(3, count);
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / count;
    const double r = std::sqrt(1.0 - z * z);
    points.col(i) = radius * Eigen::Vector3d(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return points;
}

Eigen::Isometry3d knownMotion() {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.linear() =
      Eigen::AngleAxisd(8.0 * kDegree, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  motion.translation() = Eigen::Vector3d(0.002, -0.001, 0.0015);
  return motion;
}

TEST(ReconstructionEvaluation, ThePerfectCloudHasNoErrorAndNoDrift) {
  const SectionRoll& roll = shortRoll();
  ASSERT_GT(roll.truth.contacts.cols(), 1000);
  // The true contacts as the reconstruction, in the true frame, and the true pose as the
  // estimate.
  const Eigen::Matrix3Xd cloud = everyNth(roll.truth.contacts, 3);
  const CloudComparison comparison =
      compareCloud(cloud, roll.truth.contacts, {Eigen::Isometry3d::Identity()});
  EXPECT_EQ(comparison.points, cloud.cols());
  // The search tree holds floats: what is left is their rounding.
  EXPECT_LT(comparison.median, 1e-6);
  EXPECT_LT(comparison.p90, 1e-6);
  EXPECT_EQ(comparison.beyond_share, 0.0);
  EXPECT_EQ(comparison.coverage, 1.0);
  EXPECT_TRUE(holds(comparison, {}));
  // The true poses as the estimate.
  const SectionRollTruth& truth = roll.truth;
  EXPECT_LT(orientationDrift(truth.object_in_hand.front(), truth.object_in_hand.front(),
                             truth.object_in_hand.back(), truth.object_in_hand.back()),
            1e-12);
}

// An ellipsoid with three different axes: every rigid motion of it shows.
Eigen::Matrix3Xd ellipsoidPoints(int count) {
  Eigen::Matrix3Xd points = spherePoints(count, 1.0);
  points.row(0) *= 0.020;
  points.row(1) *= 0.015;
  points.row(2) *= 0.012;
  return points;
}

TEST(ReconstructionEvaluation, ARigidlyDisplacedCloudAlignsBack) {
  // The reconstruction's frame is the truth's moved by `motion`, and the seed does not know it;
  // the cloud samples the surface elsewhere than the truth does.
  const Eigen::Isometry3d motion = knownMotion();
  const Eigen::Matrix3Xd truth = ellipsoidPoints(30000);
  const Eigen::Matrix3Xd cloud = ellipsoidPoints(999);
  const CloudComparison in_place = compareCloud(cloud, truth, {Eigen::Isometry3d::Identity()});
  const CloudComparison moved =
      compareCloud(motion * cloud, truth, {Eigen::Isometry3d::Identity()});
  // What is left is the truth's sampling (points about 0.25 mm apart), as without the motion.
  EXPECT_LT(in_place.median, 2e-4);
  EXPECT_LT(moved.median, in_place.median + 1e-5);
  EXPECT_EQ(moved.beyond_share, 0.0);
  // Nearest-point ICP on a sampled surface stops within a fraction of a degree of the motion:
  // closer, the sampling's offsets outweigh what the surface's shape adds.
  const Eigen::Isometry3d residual = moved.truth_from_reconstruction * motion;
  EXPECT_LT(geometry::rotationAngle(residual.linear()), 1.0 * kDegree);
  EXPECT_LT(residual.translation().norm(), 1e-4);
}

TEST(ReconstructionEvaluation, DriftIsHowFarTheEstimateTurnedAwayFromTheTruth) {
  const SectionRollTruth& truth = shortRoll().truth;
  const Eigen::Isometry3d& true_start = truth.object_in_hand.front();
  const Eigen::Isometry3d& true_end = truth.object_in_hand.back();
  ASSERT_GT(geometry::angularDistance(true_start.linear(), true_end.linear()), 0.5);
  // An estimate in another frame (the reconstruction's own) that follows every true turn has
  // no drift.
  const Eigen::Isometry3d frame = knownMotion().inverse();  // true object <- estimated object
  EXPECT_LT(orientationDrift(true_start * frame, true_start, true_end * frame, true_end), 1e-9);
  // One that ends turned 5 degrees more than the truth, about any axis, has 5.
  for (const Eigen::Vector3d& axis : {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, -2, 0.5)}) {
    const Eigen::Isometry3d turned =
        Eigen::Isometry3d(Eigen::AngleAxisd(5.0 * kDegree, axis.normalized())) * true_end * frame;
    EXPECT_NEAR(orientationDrift(true_start * frame, true_start, turned, true_end) / kDegree, 5.0,
                1e-9);
  }
}

TEST(ReconstructionEvaluation, ADisplacedRollAlignsBackToItsContacts) {
  // The true contacts of a roll, merged on the reconstruction's voxel grid and moved: no
  // alignment error is left beyond the merge's own (points at voxel centroids, 1 mm voxels).
  const SectionRoll& roll = shortRoll();
  const Eigen::Isometry3d motion = knownMotion();
  const Eigen::Matrix3Xd merged = estimation::voxelDownsample(roll.truth.contacts, 0.001);
  const CloudComparison moved =
      compareCloud(motion * merged, roll.truth.contacts, {Eigen::Isometry3d::Identity()});
  const CloudComparison in_place =
      compareCloud(merged, roll.truth.contacts, {Eigen::Isometry3d::Identity()});
  EXPECT_LT(in_place.median, 2e-4);
  EXPECT_LT(moved.median, in_place.median + 5e-5);
  EXPECT_EQ(moved.beyond_share, 0.0);
}

TEST(ReconstructionEvaluation, APatchOnTheTruthCoversLittleOfIt) {
  // One frame's contacts: right on the truth, a small part of the section.
  const SectionRoll& roll = shortRoll();
  const Eigen::Matrix3Xd patch = roll.truth.frameContacts(roll.truth.object_in_hand.size() / 2);
  ASSERT_GT(patch.cols(), 10);
  const CloudComparison comparison =
      compareCloud(patch, roll.truth.contacts, {Eigen::Isometry3d::Identity()});
  EXPECT_LT(comparison.median, 1e-6);
  EXPECT_LT(comparison.coverage, 0.2);
  EXPECT_GT(comparison.coverage, 0.0);
}

TEST(ReconstructionEvaluation, AKnownRadialErrorIsTheMedian) {
  const double radius = 0.02;
  const Eigen::Matrix3Xd truth = spherePoints(20000, radius);
  for (double error : {0.001, 0.002}) {
    // Other directions than the truth's, pushed out by `error`.
    const Eigen::Matrix3Xd cloud = spherePoints(1999, radius + error);
    const CloudComparison comparison = compareCloud(cloud, truth, {Eigen::Isometry3d::Identity()});
    EXPECT_NEAR(comparison.median, error, 1e-4) << error;
    EXPECT_NEAR(comparison.p90, error, 1.5e-4) << error;
    EXPECT_EQ(comparison.beyond_share, 0.0) << error;
    // 1 mm holds, 2 mm is beyond the 1.5 mm median the bar allows.
    EXPECT_EQ(holds(comparison, {}), error < 0.0015) << error;
  }
}

TEST(ReconstructionEvaluation, TheBestOfSeveralSeedsIsKept) {
  const double radius = 0.02;
  const Eigen::Matrix3Xd truth = spherePoints(8000, radius);
  Eigen::Matrix3Xd cloud = spherePoints(999, radius);
  cloud.row(0) *= 1.5;  // an ellipsoid over a sphere: no alignment makes it fit
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(0.1, 0.0, 0.0);  // beyond every correspondence distance
  const CloudComparison from_far = compareCloud(cloud, truth, {far});
  const CloudComparison both = compareCloud(cloud, truth, {far, Eigen::Isometry3d::Identity()});
  EXPECT_GT(from_far.median, 0.05);
  EXPECT_LT(both.median, 0.01);
}

TEST(ReconstructionEvaluation, AnEmptyCloudHasNoStatisticsAndDoesNotHold) {
  const CloudComparison comparison = compareCloud(Eigen::Matrix3Xd(3, 0), spherePoints(100, 0.02),
                                                  {Eigen::Isometry3d::Identity()});
  EXPECT_EQ(comparison.points, 0);
  EXPECT_TRUE(std::isnan(comparison.median));
  EXPECT_FALSE(holds(comparison, {}));
  EXPECT_THROW(static_cast<void>(compareCloud(spherePoints(10, 0.02), Eigen::Matrix3Xd(3, 0),
                                              {Eigen::Isometry3d::Identity()})),
               std::invalid_argument);
  EXPECT_THROW(static_cast<void>(compareCloud(spherePoints(10, 0.02), spherePoints(10, 0.02), {})),
               std::invalid_argument);
}

TEST(ReconstructionEvaluation, RefusesOptionsOutOfRange) {
  TruthComparisonOptions options;
  options.alignment_distances.clear();
  EXPECT_THROW(options.validate(), std::invalid_argument);
  options = {};
  options.hold_beyond_share = 1.5;
  try {
    options.validate();
    FAIL() << "a share of 1.5 was accepted";
  } catch (const std::invalid_argument& refusal) {
    EXPECT_NE(std::string(refusal.what()).find("hold_beyond_share = 1.5"), std::string::npos)
        << refusal.what();
  }
}

// ---- closures against a synthetic roll ----

// An ellipsoid turning about hand y at a constant rate, touched where the hand's +-x axis
// meets it; a keyframe every `stride` frames.
struct SyntheticRoll {
  SectionRollTruth truth;
  std::vector<estimation::FrameRecord> records;
  int stride = 5;
};

// `step(f)`: rad the object turns before frame f.
template <typename Step>
SyntheticRoll syntheticRoll(int frames, Step step);

SyntheticRoll syntheticRoll(int frames, double step) {
  return syntheticRoll(frames, [step](int f) { return f > 0 ? step : 0.0; });
}

template <typename Step>
SyntheticRoll syntheticRoll(int frames, Step step) {
  Eigen::Matrix3Xd surface = spherePoints(20000, 1.0);
  surface.row(0) *= 0.020;
  surface.row(1) *= 0.015;
  surface.row(2) *= 0.012;
  SyntheticRoll roll;
  std::vector<Eigen::Vector3d> contacts;
  roll.truth.contact_offsets.push_back(0);
  double turned = 0.0;
  for (int f = 0; f < frames; ++f) {
    turned += step(f);
    const Eigen::Isometry3d in_hand(Eigen::AngleAxisd(turned, Eigen::Vector3d::UnitY()));
    roll.truth.times.push_back(0.01 * f);
    roll.truth.object_in_hand.push_back(in_hand);
    for (Eigen::Index i = 0; i < surface.cols(); ++i) {
      const Eigen::Vector3d in_hand_point = in_hand * surface.col(i);
      if (std::abs(in_hand_point.y()) < 0.003 &&
          std::abs(in_hand_point.z()) < 0.004 * std::abs(in_hand_point.x()) / 0.012) {
        contacts.push_back(surface.col(i));
      }
    }
    roll.truth.contact_offsets.push_back(static_cast<Eigen::Index>(contacts.size()));
    estimation::FrameRecord record;
    record.time = 0.01 * f;
    record.use =
        f % roll.stride == 0 ? estimation::FrameUse::kIcp : estimation::FrameUse::kOdometry;
    record.keyframe = f % roll.stride == 0 ? f / roll.stride : -1;
    roll.records.push_back(record);
  }
  roll.truth.contacts.resize(3, static_cast<Eigen::Index>(contacts.size()));
  for (std::size_t i = 0; i < contacts.size(); ++i)
    roll.truth.contacts.col(static_cast<Eigen::Index>(i)) = contacts[i];
  return roll;
}

estimation::LoopClosureRecord closure(const SyntheticRoll& roll, int earlier, int later,
                                      bool full_turn, const Eigen::Isometry3d& error) {
  estimation::LoopClosureRecord record;
  record.earlier = earlier;
  record.later = later;
  record.full_turn = full_turn;
  record.in_graph = true;
  record.status = estimation::RegistrationStatus::kConstrained;
  const auto frame = [&](int keyframe) { return static_cast<std::size_t>(keyframe * roll.stride); };
  // The true relation of the two hand frames for the same object points, then the error.
  record.earlier_from_later = error * roll.truth.object_in_hand[frame(earlier)] *
                              roll.truth.object_in_hand[frame(later)].inverse();
  return record;
}

TEST(ReconstructionEvaluation, AFullTurnIsFalseWhenTheTrueTurnIsNotOne) {
  // 2 degrees per frame, a keyframe every 10 degrees: keyframe 36 is one full turn after 0,
  // keyframe 33 only 330 degrees.
  const SyntheticRoll roll = syntheticRoll(200, 2.0 * kDegree);
  const Eigen::Isometry3d none = Eigen::Isometry3d::Identity();
  const std::vector<ClosureCheck> checks =
      checkClosures({closure(roll, 0, 36, true, none), closure(roll, 1, 34, true, none)},
                    roll.records, roll.truth);
  ASSERT_EQ(checks.size(), 2U);
  EXPECT_NEAR(checks[0].true_turn / kDegree, 360.0, 1e-6);
  EXPECT_NEAR(checks[0].full_turn_error, 0.0, 1e-6);
  EXPECT_TRUE(checks[0].in_graph);
  EXPECT_FALSE(checks[0].is_false);
  EXPECT_NEAR(checks[1].true_turn / kDegree, 330.0, 1e-6);
  EXPECT_NEAR(checks[1].full_turn_error / kDegree, 30.0, 1e-6);
  EXPECT_TRUE(checks[1].is_false);
}

// One full turn (keyframe 0 to 36) over which the object also turned 8 degrees about `axis`
// (hand frame): checked for a closure that measured it and one that kept "back where it was".
std::vector<ClosureCheck> checkTurnedFullTurn(const Eigen::Vector3d& axis) {
  SyntheticRoll roll = syntheticRoll(200, 2.0 * kDegree);
  const std::size_t later_frame = 36 * static_cast<std::size_t>(roll.stride);
  const Eigen::AngleAxisd tilt(8.0 * kDegree, axis);
  for (std::size_t f = later_frame; f < roll.truth.object_in_hand.size(); ++f)
    roll.truth.object_in_hand[f].prerotate(tilt);
  const estimation::LoopClosureRecord measured =
      closure(roll, 0, 36, true, Eigen::Isometry3d::Identity());
  estimation::LoopClosureRecord assumed = measured;
  assumed.status = estimation::RegistrationStatus::kRejected;
  assumed.earlier_from_later = Eigen::Isometry3d::Identity();
  const std::vector<ClosureCheck> checks =
      checkClosures({measured, assumed}, roll.records, roll.truth);
  EXPECT_EQ(checks.size(), 2U);
  for (const ClosureCheck& check : checks) {
    EXPECT_NEAR(check.true_turn / kDegree, 360.0, 0.5);
    EXPECT_NEAR(check.pose_change / kDegree, 8.0, 1e-6);
    EXPECT_TRUE(check.in_graph);
  }
  EXPECT_TRUE(checks[0].registered);
  EXPECT_FALSE(checks[1].registered);
  return checks;
}

TEST(ReconstructionEvaluation, AFullTurnOfATiltedObjectIsFalseOnlyIfTheClosureMissedTheTilt) {
  // About the hand's z: the contacts move along the rollers, the closure should have seen it.
  const std::vector<ClosureCheck> checks = checkTurnedFullTurn(Eigen::Vector3d::UnitZ());
  ASSERT_EQ(checks.size(), 2U);
  EXPECT_LT(checks[0].full_turn_error / kDegree, 0.5);
  EXPECT_FALSE(checks[0].is_false);
  EXPECT_NEAR(checks[1].full_turn_error / kDegree, 8.0, 0.5);
  EXPECT_NEAR(checks[1].grasp_axis_twist / kDegree, 0.0, 0.5);
  EXPECT_TRUE(checks[1].is_false);
}

TEST(ReconstructionEvaluation, ATwistAboutTheGraspAxisIsReportedApartFromTheFullTurnError) {
  // About the hand's x, through both contacts: they stay where they were.
  const std::vector<ClosureCheck> checks = checkTurnedFullTurn(Eigen::Vector3d::UnitX());
  ASSERT_EQ(checks.size(), 2U);
  EXPECT_NEAR(checks[1].grasp_axis_twist / kDegree, 8.0, 1e-6);
  EXPECT_LT(checks[1].full_turn_error / kDegree, 0.5);
  EXPECT_FALSE(checks[1].is_false);
  EXPECT_NEAR(checks[0].grasp_axis_twist / kDegree, 0.0, 1e-6);
}

TEST(ReconstructionEvaluation, AFullTurnOfAStalledObjectIsFalse) {
  // The object turns 40 degrees in the first 20 frames, then stalls while the rollers turn on:
  // its contacts repeat, and its pose in the hand is what it was, after no turn at all.
  const SyntheticRoll roll =
      syntheticRoll(200, [](int f) { return f > 0 && f <= 20 ? 2.0 * kDegree : 0.0; });
  const std::vector<ClosureCheck> checks = checkClosures(
      {closure(roll, 5, 36, true, Eigen::Isometry3d::Identity())}, roll.records, roll.truth);
  ASSERT_EQ(checks.size(), 1U);
  EXPECT_NEAR(checks[0].true_turn, 0.0, 1e-9);
  EXPECT_NEAR(checks[0].full_turn_error, 2.0 * M_PI, 1e-9);
  EXPECT_TRUE(checks[0].is_false);
}

TEST(ReconstructionEvaluation, ARevisitIsFalseWhenItsMeasurementLeavesTheSurface) {
  const SyntheticRoll roll = syntheticRoll(200, 2.0 * kDegree);
  // Keyframe 18 is half a turn after keyframe 0: the other side touches the same spot.
  Eigen::Isometry3d off = Eigen::Isometry3d::Identity();
  off.translation() = Eigen::Vector3d(0.003, 0.0, 0.0);  // along the contact normals
  estimation::LoopClosureRecord rejected = closure(roll, 0, 18, false, off);
  rejected.status = estimation::RegistrationStatus::kRejected;
  rejected.in_graph = false;  // a revisit ICP rejects stays out of the graph
  const std::vector<ClosureCheck> checks =
      checkClosures({closure(roll, 0, 18, false, Eigen::Isometry3d::Identity()),
                     closure(roll, 0, 18, false, off), rejected},
                    roll.records, roll.truth);
  ASSERT_EQ(checks.size(), 3U);
  EXPECT_NEAR(checks[0].true_turn / kDegree, 180.0, 1e-6);
  EXPECT_LT(checks[0].revisit_distance, 2e-4);
  EXPECT_FALSE(checks[0].is_false);
  EXPECT_GT(checks[1].revisit_distance, 0.002);
  EXPECT_TRUE(checks[1].is_false);
  // Not in the graph: measured, but not counted against the reconstruction.
  EXPECT_FALSE(checks[2].in_graph);
  EXPECT_FALSE(checks[2].is_false);
}

TEST(ReconstructionEvaluation, ClosureChecksRefuseRecordsOfAnotherRoll) {
  const SyntheticRoll roll = syntheticRoll(50, 2.0 * kDegree);
  std::vector<estimation::FrameRecord> fewer(roll.records.begin(), roll.records.end() - 1);
  EXPECT_THROW(static_cast<void>(checkClosures({}, fewer, roll.truth)), std::invalid_argument);
  const Eigen::Isometry3d none = Eigen::Isometry3d::Identity();
  estimation::LoopClosureRecord unknown = closure(roll, 0, 5, true, none);
  unknown.later = 40;  // no frame holds keyframe 40
  EXPECT_THROW(static_cast<void>(checkClosures({unknown}, roll.records, roll.truth)),
               std::invalid_argument);
}

// ---- keyframes against a synthetic roll ----

// The true pose of every keyframe of `roll` (hand <- object).
std::vector<Eigen::Isometry3d> trueKeyframePoses(const SyntheticRoll& roll) {
  std::vector<Eigen::Isometry3d> poses;
  for (const estimation::FrameRecord& record : roll.records) {
    if (record.keyframe >= 0) {
      poses.push_back(roll.truth.object_in_hand[static_cast<std::size_t>(record.keyframe) *
                                                static_cast<std::size_t>(roll.stride)]);
    }
  }
  return poses;
}

TEST(ReconstructionEvaluation, AKeyframeCheckMeasuresTheErrorOfThatKeyframeAlone) {
  const SyntheticRoll roll = syntheticRoll(100, 2.0 * kDegree);
  std::vector<Eigen::Isometry3d> poses = trueKeyframePoses(roll);
  ASSERT_EQ(poses.size(), 20U);
  // Keyframe 4 placed 2 mm too low in the hand, keyframe 9 turned 3 degrees too far about the
  // roll axis (through the object's centroid, which then stays where it is).
  const Eigen::Vector3d low(0.0, 0.0, -0.002);
  poses[4] = Eigen::Translation3d(low) * poses[4];
  poses[9] = Eigen::AngleAxisd(3.0 * kDegree, Eigen::Vector3d::UnitY()) * poses[9];
  const std::vector<KeyframeCheck> checks =
      checkKeyframes(poses, roll.records, roll.truth, Eigen::Isometry3d::Identity());
  ASSERT_EQ(checks.size(), poses.size());
  for (const KeyframeCheck& check : checks) {
    SCOPED_TRACE("keyframe " + std::to_string(check.keyframe));
    // 2 degrees per frame, a keyframe every 5 frames.
    EXPECT_NEAR(check.true_turn / kDegree, 10.0 * check.keyframe, 1e-9);
    EXPECT_DOUBLE_EQ(check.time, 0.05 * check.keyframe);
    if (check.keyframe == 4) {
      // Every point of the patch moves by the offset; the estimate holds the centroid 2 mm low.
      EXPECT_NEAR(check.placement_error, 0.002, 1e-12);
      EXPECT_NEAR((check.centre_error - low).norm(), 0.0, 1e-12);
      EXPECT_NEAR(check.rotation_error, 0.0, 1e-12);
    } else if (check.keyframe == 9) {
      // A contact on the hand's x axis at about the ellipsoid's 12-20 mm radius moves by its
      // radius times the angle; the centroid stays.
      EXPECT_NEAR(check.rotation_error / kDegree, 3.0, 1e-9);
      EXPECT_GT(check.placement_error, 0.012 * 3.0 * kDegree);
      EXPECT_LT(check.placement_error, 0.020 * 3.0 * kDegree);
      EXPECT_NEAR(check.centre_error.norm(), 0.0, 1e-12);
    } else {
      EXPECT_NEAR(check.placement_error, 0.0, 1e-12);
      EXPECT_NEAR(check.rotation_error, 0.0, 1e-7);
    }
  }
  // The alignment the cloud comparison found enters every keyframe: a reconstruction frame
  // shifted 1 mm against the truth's, aligned back, has no error left.
  const Eigen::Isometry3d shifted(Eigen::Translation3d(0.001, 0.0, 0.0));
  std::vector<Eigen::Isometry3d> in_shifted_frame = trueKeyframePoses(roll);
  for (Eigen::Isometry3d& pose : in_shifted_frame)
    pose = pose * shifted.inverse();
  for (const KeyframeCheck& check :
       checkKeyframes(in_shifted_frame, roll.records, roll.truth, shifted.inverse())) {
    EXPECT_NEAR(check.placement_error, 0.0, 1e-12) << "keyframe " << check.keyframe;
  }
}

TEST(ReconstructionEvaluation, KeyframeChecksRefuseRecordsOfAnotherRoll) {
  const SyntheticRoll roll = syntheticRoll(50, 2.0 * kDegree);
  std::vector<estimation::FrameRecord> fewer(roll.records.begin(), roll.records.end() - 1);
  try {
    static_cast<void>(
        checkKeyframes(trueKeyframePoses(roll), fewer, roll.truth, Eigen::Isometry3d::Identity()));
    FAIL() << "expected a refusal";
  } catch (const std::invalid_argument& refusal) {
    EXPECT_NE(std::string(refusal.what()).find("checkKeyframes: 49 frame records"),
              std::string::npos)
        << refusal.what();
  }
}

// ---- the grasp grid ----

double lineAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
  return std::min(angle, M_PI - angle);
}

TEST(GraspGrid, EachGraspRollsAboutItsSectionAxis) {
  ASSERT_EQ(graspGridSize(), 72);
  for (int k = 0; k < graspGridSize(); ++k) {
    // The rollers turn the object about hand y: the section axis must lie along it.
    const Eigen::Vector3d in_hand = initialGraspInHand(k) * graspSectionAxis(k);
    EXPECT_LT((in_hand - Eigen::Vector3d::UnitY()).norm(), 1e-9) << "grasp " << k;
  }
  EXPECT_THROW(static_cast<void>(initialGraspInHand(72)), std::out_of_range);
  EXPECT_THROW(static_cast<void>(initialGraspInHand(-1)), std::out_of_range);
}

TEST(GraspGrid, SubsetsAreDeterministicNestedAndCoverTheGrid) {
  const std::vector<int> all = evenGraspSubset(72);
  EXPECT_EQ(evenGraspSubset(72), all);
  std::vector<int> sorted = all;
  std::sort(sorted.begin(), sorted.end());
  for (int k = 0; k < 72; ++k)
    EXPECT_EQ(sorted[static_cast<std::size_t>(k)], k);
  for (int count : {1, 3, 12, 36}) {
    const std::vector<int> subset = evenGraspSubset(count);
    ASSERT_EQ(static_cast<int>(subset.size()), count);
    EXPECT_TRUE(std::equal(subset.begin(), subset.end(), all.begin())) << count;
  }
  EXPECT_THROW(static_cast<void>(evenGraspSubset(0)), std::invalid_argument);
  EXPECT_THROW(static_cast<void>(evenGraspSubset(73)), std::invalid_argument);
}

TEST(GraspGrid, SubsetsAreEven) {
  // The first 36 are 36 different sections: no two axes on one line.
  const std::vector<int> sections = evenGraspSubset(36);
  for (std::size_t i = 0; i < sections.size(); ++i) {
    for (std::size_t j = i + 1; j < sections.size(); ++j) {
      EXPECT_GT(lineAngle(graspSectionAxis(sections[i]), graspSectionAxis(sections[j])), 1e-6)
          << sections[i] << " and " << sections[j];
    }
  }
  // Evenly spread: no two taken sections are closer than the farthest any grid section lies
  // from the taken ones, and that gap is far below what a stride through the grid's indices
  // leaves (every sixth grasp of 72 is one azimuth pair per polar ring).
  const auto closest_pair = [](const std::vector<int>& taken) {
    double closest = M_PI;
    for (std::size_t i = 0; i < taken.size(); ++i) {
      for (std::size_t j = i + 1; j < taken.size(); ++j)
        closest =
            std::min(closest, lineAngle(graspSectionAxis(taken[i]), graspSectionAxis(taken[j])));
    }
    return closest;
  };
  const auto covering = [](const std::vector<int>& taken) {
    double farthest = 0.0;
    for (int k = 0; k < graspGridSize(); ++k) {
      double nearest = M_PI;
      for (int t : taken)
        nearest = std::min(nearest, lineAngle(graspSectionAxis(k), graspSectionAxis(t)));
      farthest = std::max(farthest, nearest);
    }
    return farthest;
  };
  for (int count : {3, 6, 12}) {
    const std::vector<int> subset = evenGraspSubset(count);
    EXPECT_GE(closest_pair(subset), covering(subset) - 1e-9) << count;
  }
  const std::vector<int> twelve = evenGraspSubset(12);
  std::vector<int> strided;
  for (int k = 0; k < 72; k += 6)
    strided.push_back(k);
  EXPECT_LE(covering(twelve), 30.0 * kDegree);
  EXPECT_LT(covering(twelve), 0.5 * covering(strided));
  // Three grasps: three nearly perpendicular sections.
  EXPECT_GT(closest_pair(evenGraspSubset(3)), 70.0 * kDegree);
}

// ---- one case end to end ----

TEST(ReconstructionEvaluation, OneCaseEndToEndIsDeterministic) {
  ReconstructionSettings settings;
  settings.seconds = 2.5;
  const sim::InsertionTask task = sim::canonicalTask(2);
  const ReconstructionEvaluation first = evaluateReconstruction(task, 0, settings);
  EXPECT_EQ(first.grasp, 0);
  EXPECT_NEAR(first.grasp_polar / kDegree, 15.0, 1e-9);
  EXPECT_EQ(first.frames, 250);
  EXPECT_GT(first.keyframes, 10);
  EXPECT_GT(first.cloud.points, 100);
  EXPECT_EQ(first.cloud_in_truth.cols(), first.cloud.points);
  EXPECT_TRUE(std::isfinite(first.drift));
  // 2.5 s at 3.14 rad/s per roller turn object 2 more than once.
  EXPECT_GT(first.true_turn, 2.0 * M_PI);
  EXPECT_GT(first.cloud.coverage, 0.5);
  int in_graph = 0;
  for (const ClosureCheck& check : first.closures)
    in_graph += check.in_graph ? 1 : 0;
  EXPECT_EQ(first.closures_in_graph, in_graph);
  const ReconstructionEvaluation second = evaluateReconstruction(task, 0, settings);
  EXPECT_EQ(second.cloud.points, first.cloud.points);
  EXPECT_EQ(second.cloud.median, first.cloud.median);
  EXPECT_EQ(second.closures_in_graph, first.closures_in_graph);
  EXPECT_THROW(static_cast<void>(evaluateReconstruction(task, 72, settings)), std::out_of_range);
  settings.seconds = -1.0;
  EXPECT_THROW(static_cast<void>(evaluateReconstruction(task, 0, settings)), std::invalid_argument);
}

}  // namespace
}  // namespace tactex::evaluation
