// The kinematic world's configurable mismatch (issue 14): each departure from the model the
// estimator assumes is off by default and then leaves the frames as they were; switched on,
// each does what it is configured to do, measured from the world's own readings and true
// pose, and nothing else; its draws follow the seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "sim/kinematic_test_meshes.hpp"
#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/sim/kinematic_world.hpp"
#include "tactex/sim/simbody_world.hpp"

namespace tactex::sim {
namespace {

const robot::GripperModel kModel{};
constexpr double kRollRate = M_PI;  // rad/s: one roller revolution in 2 s
constexpr double kPeriod = 0.01;    // s per frame
constexpr int kRevolutionFrames = 200;
constexpr double kSphereRadius = 0.015;

WorldConfig quietConfig() {
  WorldConfig config;
  config.encoder_noise_sigma = 0.0;
  config.depth_noise_sigma = 0.0;
  return config;
}

// Every random draw the world made before the mismatch existed is on here.
WorldConfig noisyConfig() {
  WorldConfig config;
  config.depth_noise_sigma = 2e-5;
  config.slip.fraction = 0.1;
  config.slip.noise_sigma = 0.05;
  config.seed = 7;
  return config;
}

// One frame as the robot reads it and the object's true pose in the hand.
struct Sample {
  robot::SensorFrame frame;
  Eigen::Isometry3d in_hand;
};

// Rolls both rollers at kRollRate (plus, for `tilted`, the pitches and the wrist), fingers
// servoed closed so that the grasp holds whatever the object's width.
std::vector<Sample> record(const WorldConfig& config, const geometry::TriangleMesh& mesh,
                           const Eigen::Quaterniond& grasp, int frames, bool tilted = false) {
  KinematicWorld world(config, mesh, grasp);
  robot::JointRates rates;
  rates.roll = {kRollRate, kRollRate};
  if (tilted) {
    rates.pitch = {0.1, 0.1};
    rates.wrist = 0.2;
  }
  world.grasper().commandJointRates(rates);
  for (robot::Side side : robot::kBothSides)
    world.grasper().commandFingerSetpoint(side, kModel.limits.finger_min);
  std::vector<Sample> samples;
  for (int i = 0; i < frames; ++i) {
    samples.push_back({world.grasper().step(kPeriod), world.oracle().objectInHand()});
  }
  return samples;
}

geometry::TriangleMesh testBox() {
  return geometry::boxMesh(Eigen::Vector3d(0.024, 0.03, 0.018), 2);
}
Eigen::Quaterniond tiltedGrasp() {
  return Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
}

bool sameMap(const robot::TactileMap& a, const robot::TactileMap& b) {
  return a.depth == b.depth && a.valid == b.valid;
}

// Per frame, the object's turn about -y (the rolling direction at pitch 0), rad.
std::vector<double> turns(const std::vector<Sample>& samples, const Eigen::Quaterniond& start) {
  std::vector<double> result;
  Eigen::Quaterniond previous = start;
  for (const Sample& sample : samples) {
    const Eigen::Quaterniond now(sample.in_hand.linear());
    Eigen::Quaterniond step = now * previous.inverse();
    if (step.w() < 0.0) step.coeffs() = -step.coeffs();  // q and -q are the same rotation
    result.push_back(2.0 * std::atan2(-step.y(), step.w()));
    previous = now;
  }
  return result;
}

double mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values)
    sum += v;
  return sum / static_cast<double>(values.size());
}

// Least-squares fit of values[k] = c0 + c1 cos(phase[k]) + c2 sin(phase[k]); returns the
// offset c0, the amplitude hypot(c1, c2) and the RMS residual.
struct Harmonic {
  double offset = 0.0;
  double amplitude = 0.0;
  double residual = 0.0;
};
Harmonic fitHarmonic(const std::vector<double>& phase, const std::vector<double>& values) {
  Eigen::MatrixXd design(static_cast<Eigen::Index>(values.size()), 3);
  Eigen::VectorXd target(static_cast<Eigen::Index>(values.size()));
  for (std::size_t k = 0; k < values.size(); ++k) {
    const auto row = static_cast<Eigen::Index>(k);
    design.row(row) << 1.0, std::cos(phase[k]), std::sin(phase[k]);
    target[row] = values[k];
  }
  const Eigen::Vector3d c = design.colPivHouseholderQr().solve(target);
  Harmonic fit;
  fit.offset = c[0];
  fit.amplitude = std::hypot(c[1], c[2]);
  fit.residual =
      std::sqrt((design * c - target).squaredNorm() / static_cast<double>(values.size()));
  return fit;
}

std::string messageOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

// The frames the world gave before the mismatch model existed (the same roll of the same box
// with the same settings), summarised: sums of the joint readings and of each roller's depths,
// contact pixel counts, the final true pose. Any change of a draw or of the motion moves these
// by far more than the tolerances, which only allow for another compiler's or libm's last bits.
struct Reference {
  std::array<double, 7> joint_sums;
  std::array<double, 2> depth_sums;
  std::array<long, 2> contact_pixels;
  std::array<double, 4> rotation_wxyz;
  std::array<double, 3> position;
};

void expectMatches(const std::vector<Sample>& samples, const Reference& reference) {
  std::array<double, 7> joint_sums{};
  std::array<double, 2> depth_sums{};
  std::array<long, 2> contact_pixels{};
  for (const Sample& sample : samples) {
    for (int j = 0; j < robot::kJointCount; ++j)
      joint_sums[j] += sample.frame.joints[j];
    for (int s = 0; s < 2; ++s) {
      depth_sums[s] += sample.frame.tactile[s].depth.cast<double>().sum();
      contact_pixels[s] += sample.frame.tactile[s].contactPixelCount();
    }
  }
  for (int j = 0; j < robot::kJointCount; ++j)
    EXPECT_NEAR(joint_sums[j], reference.joint_sums[j], 1e-9) << "joint " << j;
  for (int s = 0; s < 2; ++s) {
    EXPECT_NEAR(depth_sums[s], reference.depth_sums[s], 1e-9) << "roller " << s;
    EXPECT_EQ(contact_pixels[s], reference.contact_pixels[s]) << "roller " << s;
  }
  const Eigen::Quaterniond rotation(samples.back().in_hand.linear());
  const Eigen::Quaterniond expected(reference.rotation_wxyz[0], reference.rotation_wxyz[1],
                                    reference.rotation_wxyz[2], reference.rotation_wxyz[3]);
  EXPECT_LT(rotation.angularDistance(expected), 1e-9);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(samples.back().in_hand.translation()[k], reference.position[k], 1e-12);
}

TEST(KinematicMismatchTest, OffByDefaultAndThenTheFramesAreTheWorldsWithoutIt) {
  const WorldConfig defaults;
  EXPECT_FALSE(defaults.hasKinematicMismatch());
  EXPECT_FALSE(noisyConfig().hasKinematicMismatch());
  // Recorded with the kinematic world of commit b72b82c (before the mismatch model).
  expectMatches(
      record(defaults, testBox(), tiltedGrasp(), 150, true),
      {{22.650165644306238, -1.5951194014351622, -1.5931124984854559, 11.326248433470832,
        11.326189327315912, 355.78492869935104, 355.78596686364835},
       {2.8396845946468758, 2.8984701184745703},
       {8710, 8834},
       {0.93536381951812242, 0.15184812688690574, 0.27184989203006005, 0.16773284621877765},
       {0.00060749864680369366, 0.0, -0.0050000000000000001}});
  expectMatches(
      record(noisyConfig(), testBox(), tiltedGrasp(), 150, true),
      {{22.650668698044598, -1.5893046061538403, -1.5876800659759185, 11.324672167422344,
        11.324898540915967, 355.78418397872144, 355.78476218587309},
       {3.0247298990283049, 2.714032040410018},
       {9275, 8308},
       {0.81015856754993276, 0.18160891505157967, 0.53464188853129124, 0.15754157681997324},
       {0.0011072531198056661, 0.0, -0.0050000000000000001}});
}

// The sensing mismatches draw from a stream of their own: switched on, they leave the motion
// and every other reading bit for bit as it was.
TEST(KinematicMismatchTest, SensingMismatchesChangeOnlyTheReadingsTheyModel) {
  const std::vector<Sample> base = record(noisyConfig(), testBox(), tiltedGrasp(), 150, true);

  WorldConfig encoder = noisyConfig();
  encoder.revolute_encoder_noise_sigma = 0.0087;
  const std::vector<Sample> noisy = record(encoder, testBox(), tiltedGrasp(), 150, true);
  for (std::size_t k = 0; k < base.size(); ++k) {
    ASSERT_TRUE(noisy[k].in_hand.isApprox(base[k].in_hand, 0.0)) << "frame " << k;
    for (int j : {robot::kLeftFinger, robot::kRightFinger})
      ASSERT_EQ(noisy[k].frame.joints[j], base[k].frame.joints[j]) << "frame " << k;
    for (int j : {robot::kWrist, robot::kLeftPitch, robot::kRightPitch, robot::kLeftRoll,
                  robot::kRightRoll})
      ASSERT_NE(noisy[k].frame.joints[j], base[k].frame.joints[j]) << "frame " << k;
    for (int s = 0; s < 2; ++s)
      ASSERT_TRUE(sameMap(noisy[k].frame.tactile[s], base[k].frame.tactile[s])) << "frame " << k;
  }

  WorldConfig dropout = noisyConfig();
  dropout.contact_dropout = 0.3;
  const std::vector<Sample> gappy = record(dropout, testBox(), tiltedGrasp(), 150, true);
  int dropped = 0;
  for (std::size_t k = 0; k < base.size(); ++k) {
    ASSERT_TRUE(gappy[k].in_hand.isApprox(base[k].in_hand, 0.0)) << "frame " << k;
    ASSERT_EQ(gappy[k].frame.joints, base[k].frame.joints) << "frame " << k;
    for (int s = 0; s < 2; ++s) {
      const robot::TactileMap& map = gappy[k].frame.tactile[s];
      if (sameMap(map, base[k].frame.tactile[s])) continue;
      // A dropped map is empty, where the world without dropout saw contact.
      ++dropped;
      EXPECT_EQ(map.contactPixelCount(), 0) << "frame " << k;
      EXPECT_EQ(map.depth.cwiseAbs().maxCoeff(), 0.0f) << "frame " << k;
      EXPECT_GT(base[k].frame.tactile[s].contactPixelCount(), 0) << "frame " << k;
    }
  }
  EXPECT_GT(dropped, 0);
}

// A sphere's contacts do not move as it turns, so its rate per frame over the rate of the same
// sphere without slip is the transmitted share at that frame, to the faceting.
TEST(KinematicMismatchTest, SlipVariesWithTheContactWithinItsBandAroundTheMeanSlip) {
  const geometry::TriangleMesh sphere = geometry::sphereMesh(kSphereRadius, 5);
  const int frames = 2 * kRevolutionFrames;  // whole roller revolutions
  const std::vector<double> ideal =
      turns(record(quietConfig(), sphere, {1, 0, 0, 0}, frames), Eigen::Quaterniond::Identity());
  const double no_slip = mean(ideal);
  // The facets move each contact around its roller a little (a flat facet's support point
  // jumps between its vertices), which changes the no-slip rate from frame to frame by this
  // share: the resolution of every check below.
  double facet_scatter = 0.0;
  for (double turn : ideal)
    facet_scatter = std::max(facet_scatter, std::abs(turn / no_slip - 1.0));
  ASSERT_LT(facet_scatter, 0.005);

  constexpr double kMeanSlip = 0.2, kVariation = 0.5;
  WorldConfig varying = quietConfig();
  varying.slip.fraction = kMeanSlip;
  varying.slip.variation = kVariation;
  const std::vector<Sample> samples = record(varying, sphere, {1, 0, 0, 0}, frames);
  const std::vector<double> turned = turns(samples, Eigen::Quaterniond::Identity());
  std::vector<double> share, roll_angle;
  for (std::size_t k = 0; k < turned.size(); ++k) {
    share.push_back(turned[k] / no_slip);
    roll_angle.push_back(kRollRate * kPeriod * static_cast<double>(k));  // at the frame's start
  }
  const double tolerance = 1.5 * facet_scatter;
  const double low = 1.0 - kMeanSlip * (1.0 + kVariation);
  const double high = 1.0 - kMeanSlip * (1.0 - kVariation);
  const auto [least, most] = std::minmax_element(share.begin(), share.end());
  EXPECT_GE(*least, low - tolerance);
  EXPECT_LE(*most, high + tolerance);
  // The band is used, not merely respected: 200 frames a revolution reach its edges to within
  // 1 - cos(pi / 200) of the amplitude.
  EXPECT_GT(*most - *least, (high - low) * 0.999 - 2.0 * tolerance);
  // Over whole revolutions the variation averages out: the mean share is 1 - mean slip. The
  // deterministic part averages to zero exactly over these samples, so what is left is the
  // faceting.
  EXPECT_NEAR(mean(share), 1.0 - kMeanSlip, tolerance);
  // The slip follows the roller angle once per revolution (the gel's stiffness around it):
  // a single harmonic of the roll angle explains the share to the faceting.
  const Harmonic fit = fitHarmonic(roll_angle, share);
  EXPECT_NEAR(fit.offset, 1.0 - kMeanSlip, tolerance);
  EXPECT_NEAR(fit.amplitude, kMeanSlip * kVariation, tolerance);
  EXPECT_LT(fit.residual, tolerance);
}

TEST(KinematicMismatchTest, RollingRatioErrorScalesTheTurnOverARevolution) {
  const geometry::TriangleMesh sphere = geometry::sphereMesh(kSphereRadius, 5);
  const double facet_share = (kSphereRadius - test::inscribedRadius(sphere)) / kSphereRadius;
  auto revolutionTurn = [&](double error) {
    WorldConfig config = quietConfig();
    config.slip.fraction = 0.1;
    config.slip.rolling_ratio_error = error;
    return mean(turns(record(config, sphere, {1, 0, 0, 0}, kRevolutionFrames),
                      Eigen::Quaterniond::Identity())) *
           kRevolutionFrames;
  };
  const double nominal = revolutionTurn(0.0);
  // The two runs pass different facets, so the contact offset agrees to the faceting; CVODE's
  // tolerance (1e-8) is far below that.
  for (double error : {0.05, -0.05, 0.02}) {
    EXPECT_NEAR(revolutionTurn(error) / nominal, 1.0 + error, 2.0 * facet_share) << "e = " << error;
  }
}

// Wobble: the centroid's offset along the roller axes against the object's accumulated in-hand
// rotation is a sine of the configured amplitude, and the tactile contacts move with it.
TEST(KinematicMismatchTest, AxialWobbleHasTheConfiguredAmplitude) {
  const geometry::TriangleMesh sphere = geometry::sphereMesh(kSphereRadius, 4);
  const int frames = 2 * kRevolutionFrames;  // about 2.7 turns of the sphere
  for (const Sample& sample : record(quietConfig(), sphere, {1, 0, 0, 0}, frames))
    ASSERT_EQ(sample.in_hand.translation().y(), 0.0);

  constexpr double kAmplitude = 0.002;
  WorldConfig wobbly = quietConfig();
  wobbly.axial_wobble = kAmplitude;
  const std::vector<Sample> samples = record(wobbly, sphere, {1, 0, 0, 0}, frames);
  std::vector<double> turned{0.0}, offset{}, contact_axial{};
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (k > 0) {
      const Eigen::Quaterniond before(samples[k - 1].in_hand.linear());
      turned.push_back(turned.back() +
                       Eigen::Quaterniond(samples[k].in_hand.linear()).angularDistance(before));
    }
    offset.push_back(samples[k].in_hand.translation().y());
    // Depth-weighted axial centre of the left roller's contact, in its frame.
    const robot::TactileMap& map = samples[k].frame.tactile[0];
    double weight = 0.0, moment = 0.0;
    for (int row = 0; row < map.depth.rows(); ++row) {
      for (int col = 0; col < map.depth.cols(); ++col) {
        weight += map.depth(row, col);
        moment += map.depth(row, col) * kModel.sensor.axialPosition(col);
      }
    }
    ASSERT_GT(weight, 0.0) << "frame " << k;
    contact_axial.push_back(moment / weight);
  }
  ASSERT_GT(turned.back(), 2.0 * M_PI);
  // The wobble's phase is the object's in-hand rotation accumulated step by step, which is
  // what the oracle's poses add up here (one step a frame), up to a constant phase: the sine
  // fits to rounding.
  const Harmonic fit = fitHarmonic(turned, offset);
  EXPECT_NEAR(fit.amplitude, kAmplitude, 1e-6 * kAmplitude);
  EXPECT_NEAR(fit.offset, 0.0, 1e-6 * kAmplitude);
  EXPECT_LT(fit.residual, 1e-6 * kAmplitude);
  // The contact patch moves by the same amount along the roller, seen through the pixels
  // (0.625 mm apart; the depth-weighted centre of the patch resolves a small part of that).
  const Harmonic seen = fitHarmonic(turned, contact_axial);
  EXPECT_NEAR(seen.amplitude, kAmplitude, 0.02e-3);
  EXPECT_LT(seen.residual, 0.02e-3);
}

TEST(KinematicMismatchTest, RevoluteEncoderNoiseHasTheConfiguredSigma) {
  constexpr double kHalfDegree = 0.5 * M_PI / 180.0;
  WorldConfig config = quietConfig();
  config.encoder_noise_sigma = 1e-4;
  config.revolute_encoder_noise_sigma = kHalfDegree;
  ASSERT_NO_THROW(config.validate());
  const int frames = 1000;
  const std::vector<Sample> samples =
      record(config, geometry::sphereMesh(kSphereRadius, 3), {1, 0, 0, 0}, frames);
  // The true revolute joints: wrist and pitches still at 0, the rolls at rate * time.
  const int revolute[] = {robot::kWrist, robot::kLeftPitch, robot::kRightPitch, robot::kLeftRoll,
                          robot::kRightRoll};
  const double expected = std::hypot(1e-4, kHalfDegree);
  double pooled = 0.0;
  for (int joint : revolute) {
    double sum = 0.0, squares = 0.0;
    for (int k = 0; k < frames; ++k) {
      const double truth = (joint == robot::kLeftRoll || joint == robot::kRightRoll)
                               ? kRollRate * kPeriod * (k + 1)
                               : 0.0;
      const double error = samples[static_cast<std::size_t>(k)].frame.joints[joint] - truth;
      sum += error;
      squares += error * error;
    }
    // The mean within 5 standard errors; the variance's estimate has relative standard
    // deviation sqrt(2 / n) (chi-square with n degrees of freedom): within 5 of them.
    EXPECT_NEAR(sum / frames, 0.0, 5.0 * expected / std::sqrt(frames)) << "joint " << joint;
    EXPECT_NEAR(squares / frames / (expected * expected), 1.0, 5.0 * std::sqrt(2.0 / frames))
        << "joint " << joint;
    pooled += squares;
  }
  const double n = 5.0 * frames;
  EXPECT_NEAR(pooled / n / (expected * expected), 1.0, 5.0 * std::sqrt(2.0 / n));
  // The fingers keep the base sigma: 0.1 mm, not 8.7 mm.
  double finger_squares = 0.0;
  for (int k = 1; k < frames; ++k) {
    const double step = samples[static_cast<std::size_t>(k)].frame.joints[robot::kLeftFinger] -
                        samples[static_cast<std::size_t>(k - 1)].frame.joints[robot::kLeftFinger];
    finger_squares += step * step;
  }
  // Differences of two readings: twice the variance (the sphere's facets add far less).
  EXPECT_LT(std::sqrt(finger_squares / (frames - 1) / 2.0), 1.5e-4);

  config.revolute_encoder_noise_sigma = -1e-3;
  EXPECT_EQ(messageOf([&] { config.validate(); }),
            "WorldConfig.revolute_encoder_noise_sigma = -0.001 rad, expected >= 0 rad");
}

TEST(KinematicMismatchTest, ContactDropoutRateMatchesItsProbability) {
  constexpr double kProbability = 0.1;
  WorldConfig config = quietConfig();
  config.contact_dropout = kProbability;
  const int frames = 1000;
  int empty = 0;
  for (const Sample& sample :
       record(config, geometry::sphereMesh(kSphereRadius, 3), {1, 0, 0, 0}, frames)) {
    for (const robot::TactileMap& map : sample.frame.tactile)
      empty += map.contactPixelCount() == 0 ? 1 : 0;  // the sphere never leaves a roller
  }
  // Binomial over 2000 maps: within 5 standard deviations of n p.
  const double trials = 2.0 * frames;
  EXPECT_NEAR(empty, trials * kProbability,
              5.0 * std::sqrt(trials * kProbability * (1.0 - kProbability)));
}

TEST(KinematicMismatchTest, TheSeedFixesEveryDraw) {
  WorldConfig config = WorldConfig{}.withRealisticMismatch();
  config.seed = 5;
  const std::vector<Sample> first = record(config, testBox(), tiltedGrasp(), 120, true);
  const std::vector<Sample> again = record(config, testBox(), tiltedGrasp(), 120, true);
  config.seed = 6;
  const std::vector<Sample> other = record(config, testBox(), tiltedGrasp(), 120, true);
  int differing_joints = 0, differing_poses = 0;
  for (std::size_t k = 0; k < first.size(); ++k) {
    ASSERT_EQ(first[k].frame.joints, again[k].frame.joints) << "frame " << k;
    ASSERT_TRUE(first[k].in_hand.isApprox(again[k].in_hand, 0.0)) << "frame " << k;
    for (int s = 0; s < 2; ++s)
      ASSERT_TRUE(sameMap(first[k].frame.tactile[s], again[k].frame.tactile[s])) << "frame " << k;
    differing_joints += first[k].frame.joints == other[k].frame.joints ? 0 : 1;
    differing_poses += first[k].in_hand.isApprox(other[k].in_hand, 0.0) ? 0 : 1;
  }
  EXPECT_EQ(differing_joints, static_cast<int>(first.size()));
  // The slip's phase around the rollers and the wobble's come from the seed as well.
  EXPECT_GT(differing_poses, static_cast<int>(first.size()) / 2);
}

TEST(KinematicMismatchTest, ThePresetSwitchesOnTheIssuesLevel) {
  const WorldConfig realistic = WorldConfig{}.withMismatch("realistic");
  ASSERT_NO_THROW(realistic.validate());
  EXPECT_TRUE(realistic.hasKinematicMismatch());
  EXPECT_GE(realistic.slip.variation, 0.3);
  EXPECT_GT(realistic.slip.fraction, 0.0);
  EXPECT_NEAR(realistic.revolute_encoder_noise_sigma, 0.5 * M_PI / 180.0, 1e-12);
  EXPECT_GT(std::abs(realistic.slip.rolling_ratio_error), 0.01);
  EXPECT_LT(std::abs(realistic.slip.rolling_ratio_error), 0.1);
  EXPECT_EQ(realistic.seed, WorldConfig{}.seed);  // the rest is kept
  const WorldConfig none = realistic.withMismatch("none");
  EXPECT_FALSE(none.hasKinematicMismatch());
  EXPECT_EQ(none.slip.fraction, realistic.slip.fraction);
  EXPECT_EQ(messageOf([&] { (void)realistic.withMismatch("harsh"); }),
            "WorldConfig mismatch preset 'harsh' is unknown, known: none, realistic");

  // The slip of a contact cannot exceed the whole roll.
  WorldConfig config;
  config.slip.fraction = 0.8;
  config.slip.variation = 0.5;
  EXPECT_EQ(messageOf([&] { config.validate(); }),
            "WorldConfig.slip.variation = 0.5 with fraction = 0.8, expected fraction * (1 + "
            "variation) <= 1 (a contact cannot lose more than the roll)");
  // The Simbody world does not model these and says so rather than ignoring them.
  EXPECT_EQ(messageOf([&] {
              SimbodyWorld(realistic, geometry::sphereMesh(0.015, 2),
                           Eigen::Quaterniond::Identity());
            }),
            "WorldConfig.slip.variation = 0.3, expected 0 in the Simbody world (a kinematic world "
            "mismatch)");
  for (const std::string& name : {std::string("variation"), std::string("rolling_ratio_error")})
    EXPECT_FALSE(SlipModel::parameters().info(name).description.empty()) << name;
  EXPECT_EQ(WorldConfig::parameters().info("axial_wobble").unit, "m");
  EXPECT_EQ(WorldConfig::parameters().info("contact_dropout").range_text, "in [0, 1]");
}

}  // namespace
}  // namespace tactex::sim
