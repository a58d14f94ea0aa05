// Full-turn closures from contact signatures and the hand-frame rotation centre, on synthetic
// data written out here (independent of the simulator).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "tactex/estimation/reconstruction/loop_closure.hpp"
#include "tactex/estimation/reconstruction/rotation_centre.hpp"

namespace tactex::estimation {
namespace {

constexpr double kTransmission = 0.88;  // object turn per odometric turn (12% slip)
constexpr double kStep = 0.05;          // rad of odometric turn between keyframes

// Contacts of a lumpy object turned by phi: periodic in phi with period 2 pi, and not periodic
// with any shorter period.
ContactSignature signatureAt(double turned, double pitch = 0.0) {
  const double phi = kTransmission * turned;
  ContactSignature signature;
  signature.turned = turned;
  signature.touching = {true, true};
  signature.pitch = {pitch, pitch};
  signature.contact[0] = 1e-3 * Eigen::Vector3d(-20.0 - 3.0 * std::cos(phi), 0.0,
                                                4.0 * std::sin(phi) + 1.5 * std::cos(2.0 * phi));
  signature.contact[1] =
      1e-3 * Eigen::Vector3d(20.0 + 2.0 * std::sin(phi), 0.0, -3.0 * std::cos(phi + 0.4));
  return signature;
}

std::vector<ContactSignature> scan(double odometric_turn) {
  std::vector<ContactSignature> signatures;
  for (double turned = 0.0; turned <= odometric_turn; turned += kStep)
    signatures.push_back(signatureAt(turned));
  return signatures;
}

TEST(FullTurnClosure, MatchesTheKeyframeOneTrueTurnBefore) {
  const std::vector<ContactSignature> signatures = scan(1.3 * 2.0 * M_PI);
  const std::vector<LoopCandidate> candidates =
      findRevolutionCandidates(signatures, 0, RevolutionClosureOptions{});
  ASSERT_FALSE(candidates.empty());
  for (const LoopCandidate& candidate : candidates) {
    const double apart =
        kTransmission * (signatures[candidate.later].turned - signatures[candidate.earlier].turned);
    if (candidate.earlier > 0) {
      // The nearest keyframe to one true turn before: within half a keyframe step.
      EXPECT_NEAR(apart, 2.0 * M_PI, 0.5 * kTransmission * kStep + 1e-9);
    } else {
      // Just short of a full turn the scan's first keyframe is the closest one available (the
      // partner would lie before the scan began): accepted while the contacts are within
      // max_distance, i.e. here within 0.1 rad of a turn (README: reconstruction, on why these
      // closures are kept).
      EXPECT_NEAR(apart, 2.0 * M_PI, 0.1);
    }
  }
}

TEST(FullTurnClosure, NoMatchAcrossAPitchChangeOrOnARoundObject) {
  std::vector<ContactSignature> signatures = scan(1.3 * 2.0 * M_PI);
  std::vector<ContactSignature> pitched = signatures;
  for (ContactSignature& signature : pitched)
    if (signature.turned > M_PI) signature.pitch = {0.3, 0.3};
  EXPECT_TRUE(findRevolutionCandidates(pitched, 0, RevolutionClosureOptions{}).empty());

  // Round about the roll axis: the contacts do not move, so no turn can be told apart.
  for (ContactSignature& signature : signatures)
    signature.contact = signatureAt(0.0).contact;
  EXPECT_TRUE(findRevolutionCandidates(signatures, 0, RevolutionClosureOptions{}).empty());
}

// A roll of one true turn yields a match or two: too few to check their spans against
// each other, so they are marked for ICP to confirm; a longer roll's are cross-checked.
TEST(FullTurnClosure, MarksTheMatchesOfARevolutionTooShortToCrossCheck) {
  const std::vector<ContactSignature> short_roll = scan(2.0 * M_PI / kTransmission);
  const std::vector<LoopCandidate> few = findRevolutionCandidates(short_roll, 0, {});
  ASSERT_FALSE(few.empty());
  ASSERT_LT(few.size(), 3U);
  for (const LoopCandidate& candidate : few)
    EXPECT_FALSE(candidate.cross_checked);

  const std::vector<LoopCandidate> many =
      findRevolutionCandidates(scan(1.3 * 2.0 * M_PI), 0, RevolutionClosureOptions{});
  ASSERT_GE(many.size(), 3U);
  for (const LoopCandidate& candidate : many)
    EXPECT_TRUE(candidate.cross_checked);
}

// Pitch encoders read with 0.5 degree noise (the kinematic world's realistic mismatch): two
// readings of an unchanged pitch differ by 0.7 degree RMS, so a pitch window narrower than that
// would leave out most keyframes, the one truly a turn before among them, and match a neighbour.
TEST(FullTurnClosure, PitchEncoderNoiseDoesNotHideTheKeyframeOneTurnBefore) {
  std::vector<ContactSignature> signatures = scan(1.3 * 2.0 * M_PI);
  const std::size_t noise_free = findRevolutionCandidates(signatures, 0, {}).size();
  std::mt19937 generator(5);
  std::normal_distribution<double> half_degree(0.0, 0.5 * M_PI / 180.0);
  for (ContactSignature& signature : signatures)
    signature.pitch = {half_degree(generator), half_degree(generator)};

  const std::vector<LoopCandidate> candidates = findRevolutionCandidates(signatures, 0, {});
  EXPECT_GE(candidates.size(), noise_free - 1);
  for (const LoopCandidate& candidate : candidates) {
    if (candidate.earlier == 0) continue;  // the scan's first keyframe, as above
    const double apart =
        kTransmission * (signatures[candidate.later].turned - signatures[candidate.earlier].turned);
    EXPECT_NEAR(apart, 2.0 * M_PI, 0.5 * kTransmission * kStep + 1e-9);
  }
}

// A later keyframe whose contacts happen to repeat those of a keyframe 4% more than one turn
// back (a shape whose outline nearly repeats a few degrees away): its match pairs keyframes that
// are not one turn apart, which only the span the other matches agree on gives away.
TEST(FullTurnClosure, DropsAMatchWhoseSpanDisagreesWithTheRevolution) {
  std::vector<ContactSignature> signatures = scan(1.3 * 2.0 * M_PI);
  const int later = static_cast<int>(signatures.size()) - 3;
  const double false_span = 1.04 * 2.0 * M_PI / kTransmission;
  signatures[later].contact = signatureAt(signatures[later].turned - false_span).contact;
  const auto span_of = [&](const LoopCandidate& candidate) {
    return signatures[candidate.later].turned - signatures[candidate.earlier].turned;
  };

  RevolutionClosureOptions options;
  options.max_span_deviation = 0.0;
  const std::vector<LoopCandidate> all = findRevolutionCandidates(signatures, 0, options);
  const auto fooled = std::find_if(all.begin(), all.end(), [&](const LoopCandidate& candidate) {
    return candidate.later == later;
  });
  ASSERT_NE(fooled, all.end());
  EXPECT_NEAR(span_of(*fooled), false_span, kStep);

  // The default (1.5%) lies between a keyframe step's 0.7% and the false match's 4%.
  const std::vector<LoopCandidate> consistent =
      findRevolutionCandidates(signatures, 0, RevolutionClosureOptions{});
  EXPECT_EQ(consistent.size(), all.size() - 1);
  for (const LoopCandidate& candidate : consistent) {
    EXPECT_NE(candidate.later, later);
    EXPECT_NEAR(span_of(candidate), 2.0 * M_PI / kTransmission, 0.1 / kTransmission);
  }
}

// Hand-frame patches of an ellipsoid turned about the hand's y axis through `centre`, at its
// extremes along x (where the rollers touch it), and poses that turn it about the origin.
struct TurnedScan {
  std::vector<Eigen::Isometry3d> poses;
  std::vector<Eigen::Matrix3Xd> hand_points;
};

TurnedScan turnAbout(const Eigen::Vector3d& centre) {
  TurnedScan scan;
  const Eigen::Vector3d semi_axes(0.024, 0.018, 0.015);
  for (int k = 0; k < 120; ++k) {
    const Eigen::Matrix3d turn =
        Eigen::AngleAxisd(2.0 * M_PI * k / 120.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
    Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
    truth.linear() = turn;
    truth.translation() = centre;
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i < 40; ++i) {
      for (int j = 0; j < 80; ++j) {
        const double theta = M_PI * (i + 0.5) / 40.0, phi = 2.0 * M_PI * j / 80.0;
        const Eigen::Vector3d surface(semi_axes.x() * std::sin(theta) * std::cos(phi),
                                      semi_axes.y() * std::cos(theta),
                                      semi_axes.z() * std::sin(theta) * std::sin(phi));
        points.push_back(truth * surface);
      }
    }
    double lowest = INFINITY, highest = -INFINITY;
    for (const Eigen::Vector3d& p : points) {
      lowest = std::min(lowest, p.x());
      highest = std::max(highest, p.x());
    }
    std::vector<Eigen::Vector3d> patch;
    for (const Eigen::Vector3d& p : points)
      if (p.x() < lowest + 0.001 || p.x() > highest - 0.001) patch.push_back(p);
    Eigen::Matrix3Xd hand(3, static_cast<Eigen::Index>(patch.size()));
    for (std::size_t i = 0; i < patch.size(); ++i)
      hand.col(static_cast<Eigen::Index>(i)) = patch[i];
    scan.hand_points.push_back(hand);
    Eigen::Isometry3d about_origin = Eigen::Isometry3d::Identity();
    about_origin.linear() = turn;
    about_origin.translation() = centre;  // right at k = 0 only
    about_origin.translation() = turn * centre;
    scan.poses.push_back(about_origin);
  }
  return scan;
}

TEST(RotationCentre, CompactnessFindsTheHeightOfTheCentre) {
  const Eigen::Vector3d centre(0.0, 0.0, -0.005);
  TurnedScan scan = turnAbout(centre);
  const Eigen::Vector3d found = estimateRotationCentre(
      scan.poses, scan.hand_points, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  // Within two search steps (0.5 mm each).
  EXPECT_NEAR(found.z(), centre.z(), 1e-3);
  const std::vector<Eigen::Isometry3d> moved = aboutFixedCentre(scan.poses, found);
  for (std::size_t k = 1; k < moved.size(); ++k) {
    // Every hand-frame motion from the first pose leaves the centre where it is.
    const Eigen::Isometry3d motion = moved[k] * moved[0].inverse();
    EXPECT_LT((motion * found - found).norm(), 1e-12);
    EXPECT_TRUE(moved[k].linear().isApprox(scan.poses[k].linear(), 1e-12));
  }
}

// The odometry runs fast or slow over part of a turn (a contact leaving its map), and a full-turn
// closure cannot see it (it repeats every turn): each pose's rotation is off by up to 4 degrees,
// periodically in the turn, so each patch is misplaced along the surface by up to 1.7 mm. The
// centre is still found within two search steps (coarse cells, then the refinement).
TEST(RotationCentre, CompactnessFindsTheCentreThroughTangentiallyMisplacedPatches) {
  const Eigen::Vector3d centre(0.0, 0.0, -0.005);
  TurnedScan scan = turnAbout(centre);
  for (std::size_t k = 0; k < scan.poses.size(); ++k) {
    const double turn =
        2.0 * M_PI * static_cast<double>(k) / static_cast<double>(scan.poses.size());
    const Eigen::AngleAxisd error(4.0 * M_PI / 180.0 * std::sin(turn) * std::sin(turn),
                                  Eigen::Vector3d::UnitY());
    scan.poses[k].linear() = error.toRotationMatrix() * scan.poses[k].linear();
  }
  const Eigen::Vector3d found = estimateRotationCentre(
      scan.poses, scan.hand_points, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(found.z(), centre.z(), 1e-3);
}

// A lumpy section turned about the hand's y axis (4 degrees a keyframe, a full turn in 90) with
// its centre `height` below the hand's x axis, held between two fingers that close on its
// extremes along x: the hand shifts it along x by minus the middle of its extent. Each keyframe
// sees the points within 0.3 mm of its two extremes.
struct LumpyScan {
  std::vector<Eigen::Isometry3d> truth;         // hand <- object
  std::vector<Eigen::Isometry3d> fixed_centre;  // the true rotations, no translation
  std::vector<Eigen::Matrix3Xd> hand_points;
  std::vector<double> midpoints;  // of the two contacts along x
  double largest_shift = 0.0;     // m along x
};

LumpyScan lumpyScan(double height) {
  constexpr int kSamples = 720;
  Eigen::Matrix3Xd outline(3, kSamples);
  for (int i = 0; i < kSamples; ++i) {
    const double a = 2.0 * M_PI * i / kSamples;
    const double r = 0.02 + 0.004 * std::cos(3.0 * a) + 0.003 * std::sin(a);
    outline.col(i) = Eigen::Vector3d(r * std::cos(a), 0.0, r * std::sin(a));
  }
  LumpyScan scan;
  for (int k = 0; k < 90; ++k) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(k * 4.0 * M_PI / 180.0, Eigen::Vector3d::UnitY()).matrix();
    const Eigen::RowVectorXd along = pose.linear().row(0) * outline;
    pose.translation() = Eigen::Vector3d(-0.5 * (along.maxCoeff() + along.minCoeff()), 0.0, height);
    scan.largest_shift = std::max(scan.largest_shift, std::abs(pose.translation().x()));
    scan.truth.push_back(pose);
    Eigen::Isometry3d unshifted = pose;
    unshifted.translation().setZero();
    scan.fixed_centre.push_back(unshifted);
    const Eigen::Matrix3Xd in_hand = pose * outline;
    const double low = in_hand.row(0).minCoeff(), high = in_hand.row(0).maxCoeff();
    std::vector<int> near;
    for (int i = 0; i < kSamples; ++i) {
      if (in_hand(0, i) < low + 3e-4 || in_hand(0, i) > high - 3e-4) near.push_back(i);
    }
    Eigen::Matrix3Xd patch(3, static_cast<Eigen::Index>(near.size()));
    for (std::size_t j = 0; j < near.size(); ++j)
      patch.col(static_cast<Eigen::Index>(j)) = in_hand.col(near[j]);
    scan.hand_points.push_back(patch);
    scan.midpoints.push_back(0.5 * (low + high));
  }
  return scan;
}

// Starting from the fixed-centre poses (no shift), each round of the centring brings the poses
// closer to the true shifts.
TEST(RotationCentre, CentringBetweenTheContactsConvergesToTheAxialShift) {
  const LumpyScan scan = lumpyScan(0.0);
  const std::vector<Eigen::Isometry3d>& truth = scan.truth;
  const std::vector<Eigen::Isometry3d>& fixed_centre = scan.fixed_centre;
  const std::vector<Eigen::Matrix3Xd>& hand_points = scan.hand_points;
  const std::vector<double>& midpoints = scan.midpoints;
  const double largest_shift = scan.largest_shift;
  ASSERT_GT(largest_shift, 0.002);  // the shape is lumpy enough to matter
  auto worstError = [&](const std::vector<Eigen::Isometry3d>& start, int iterations) {
    const std::vector<Eigen::Isometry3d> centred =
        centredBetweenContacts(start, hand_points, midpoints, iterations, 2.5e-4);
    double worst = 0.0;
    for (std::size_t k = 0; k < truth.size(); ++k) {
      worst = std::max(worst, std::abs(centred[k].translation().x() - truth[k].translation().x()));
      EXPECT_TRUE(centred[k].linear().isApprox(truth[k].linear(), 1e-12));
    }
    return worst;
  };
  // The true poses stay where they are: no other keyframe's points stick out past a contact
  // (to the patches' 0.3 mm width and the voxel size).
  EXPECT_LT(worstError(truth, 3), 5e-4);
  // From the fixed centre, every round pushes each pose by half of what the others' points
  // stick out past its contacts: the error falls with every round, to half by three.
  double previous = largest_shift;
  for (int iterations : {1, 3, 10, 30}) {
    const double error = worstError(fixed_centre, iterations);
    EXPECT_LT(error, previous) << iterations << " rounds";
    previous = error;
    if (iterations == 3) {
      EXPECT_LT(error, 0.5 * largest_shift);
    }
  }
  EXPECT_THROW(static_cast<void>(centredBetweenContacts(fixed_centre, hand_points, {0.0}, 3, 1e-3)),
               std::invalid_argument);
}

// Once the centring's shifts are known, the centre is found along x as well as z: from a guess
// 3 mm off along x and 2 mm along z, within two search steps of the true one. The search along
// z alone cannot move the guess's x, and a centre 3 mm off along x misplaces each patch by up
// to 3 mm along z, periodically in the turn.
TEST(RotationCentre, WithTheShiftsKnownTheCentreIsFoundAlongTheGraspAxisToo) {
  const double height = -0.005;
  const LumpyScan scan = lumpyScan(height);
  // The estimate's object frame is the first keyframe's: its pose is the true one, and the
  // true motion is a turn about the centre there plus each keyframe's shift since.
  std::vector<Eigen::Isometry3d> poses = scan.truth;
  const Eigen::Vector3d centre = scan.truth.front().translation();
  std::vector<double> shifts;
  for (const Eigen::Isometry3d& pose : scan.truth)
    shifts.push_back(pose.translation().x() - centre.x());
  const Eigen::Vector3d guess = centre + Eigen::Vector3d(0.003, 0.0, 0.002);
  const Eigen::Vector3d found =
      estimateShiftedRotationCentre(poses, scan.hand_points, shifts, guess);
  EXPECT_NEAR(found.x(), centre.x(), 1e-3);
  EXPECT_NEAR(found.z(), centre.z(), 1e-3);
  // The poses it gives, shifted, are the true ones.
  std::vector<Eigen::Isometry3d> placed = aboutFixedCentre(poses, found);
  for (std::size_t k = 0; k < placed.size(); ++k) {
    placed[k].translation().x() += shifts[k];
    EXPECT_LT((placed[k].translation() - scan.truth[k].translation()).norm(), 2.5e-3) << k;
  }
  EXPECT_THROW(
      static_cast<void>(estimateShiftedRotationCentre(poses, scan.hand_points, {0.0}, guess)),
      std::invalid_argument);
}

TEST(RotationCentre, RejectsMismatchedInput) {
  std::vector<Eigen::Isometry3d> poses(3, Eigen::Isometry3d::Identity());
  std::vector<Eigen::Matrix3Xd> points(2, Eigen::Matrix3Xd(3, 0));
  EXPECT_THROW(static_cast<void>(estimateRotationCentre(poses, points, Eigen::Vector3d::Zero(),
                                                        Eigen::Vector3d::UnitZ())),
               std::invalid_argument);
}

}  // namespace
}  // namespace tactex::estimation
