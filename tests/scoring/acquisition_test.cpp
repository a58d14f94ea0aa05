// The acquisition policies on beliefs whose uncertainty we control.
#include "tactex/estimation/scoring/acquisition.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <set>
#include <stdexcept>

#include "scoring/test_shapes.hpp"

namespace tactex::estimation {
namespace {

using testing::cylinderRadius;

constexpr double kRadius = 0.015;
constexpr double kHalfHeight = 0.02;

std::shared_ptr<const DirectionGrid> grid() {
  static const auto g = std::make_shared<const DirectionGrid>(DirectionGrid::latLong(48, 24));
  return g;
}

// Scored against the hole itself (a success error of 0), so an upright fit scores the 1 mm
// clearance.
FitScorer cylinderScorer() {
  ScoringOptions options;
  options.success_error = 0.0;
  return FitScorer(robot::HoleContour::circle(kRadius + 0.001), grid(),
                   OrientationGrid::tiltGrid(18.0, 10.0), options);
}

// The cylinder, with radii within `cap_angle` of the top pole scaled by independent smooth
// random factors of relative size `spread`: uncertainty on the top cap only. Upright, the cap
// projects well inside the mantle, so only orientations that show the cap in profile feel it.
SurfaceSamples uncertainCap(double spread, int count, std::mt19937_64& rng) {
  SurfaceSamples s = testing::exactSamples(
      grid(), [](const Eigen::Vector3d& d) { return cylinderRadius(kRadius, kHalfHeight, d); },
      count);
  const double cap_angle = 25.0 * M_PI / 180.0;
  for (int c = 0; c < count; ++c) {
    const testing::SmoothStarShape bump(1.0, spread, 4, rng);
    for (int i = 0; i < grid()->size(); ++i) {
      const Eigen::Vector3d d = grid()->directions().col(i);
      if (std::acos(d.z()) < cap_angle) s.radius(i, c) *= bump(d);
    }
  }
  return s;
}

const AcquisitionSettings kUcb{"ucb", 1.0};
const AcquisitionSettings kExploit{"exploit", 0.0};
const AcquisitionSettings kExplore{"explore", 0.0};
const AcquisitionSettings kRandom{"random", 0.0};

TEST(Acquisition, WithZeroVarianceEveryPolicyButRandomAgrees) {
  std::mt19937_64 rng(5);
  FitScorer scorer = cylinderScorer();
  const SurfaceSamples samples = uncertainCap(0.0, 4, rng);
  const OrientationScores scores = scorer.scoreOrientations(samples);
  ASSERT_EQ(scores.stddev.maxCoeff(), 0.0);
  const SectionChoice ucb = acquire(scorer, scores, samples, kUcb, rng);
  const SectionChoice exploit = acquire(scorer, scores, samples, kExploit, rng);
  const SectionChoice explore = acquire(scorer, scores, samples, kExplore, rng);
  const SectionChoice big_lambda =
      acquire(scorer, scores, samples, AcquisitionSettings{"ucb", 1e6}, rng);
  // The best orientation is upright, with the full clearance.
  EXPECT_NEAR(ucb.orientation_mean, 0.001, 1e-7);
  EXPECT_NEAR(ucb.angles.tilt_polar, 0.0, 1e-9);
  for (const SectionChoice& c : {exploit, explore, big_lambda}) {
    EXPECT_EQ(c.orientation_index, ucb.orientation_index) << c.policy;
    EXPECT_EQ(c.section_index, ucb.section_index) << c.policy;
  }
  // Random spreads over orientations and sections.
  std::set<int> random_orientations;
  for (int k = 0; k < 40; ++k) {
    random_orientations.insert(acquire(scorer, scores, samples, kRandom, rng).orientation_index);
  }
  EXPECT_GT(random_orientations.size(), 30u);
}

// A sphere of 15 mm in a 16 mm hole, its radii within 25 degrees of the +z pole scaled by
// smooth random factors of relative size `spread`: uncertainty in one region only. Where the
// cap projects inside the outline (near upright) nothing is uncertain; where it is seen in
// profile it decides the score.
constexpr double kCapAngle = 25.0 * M_PI / 180.0;

SurfaceSamples sphereWithUncertainCap(double spread, int count, std::mt19937_64& rng) {
  SurfaceSamples s = testing::exactSamples(
      grid(), [](const Eigen::Vector3d&) { return kRadius; }, count);
  for (int c = 0; c < count; ++c) {
    const testing::SmoothStarShape bump(1.0, spread, 4, rng);
    for (int i = 0; i < grid()->size(); ++i) {
      const Eigen::Vector3d d = grid()->directions().col(i);
      if (std::acos(d.z()) < kCapAngle) s.radius(i, c) *= bump(d);
    }
  }
  return s;
}

TEST(Acquisition, ExploreGoesWhereVarianceGrowsAndExploitDoesNot) {
  FitScorer scorer(robot::HoleContour::circle(kRadius + 0.001), grid(),
                   OrientationGrid::tiltGrid(18.0, 10.0));
  const OrientationGrid& orientations = scorer.orientations();
  double previous_explore_sigma = 0.0;
  for (double spread : {0.05, 0.1, 0.2}) {
    std::mt19937_64 rng(17);
    const SurfaceSamples samples = sphereWithUncertainCap(spread, 24, rng);
    const OrientationScores scores = scorer.scoreOrientations(samples);
    const SectionChoice exploit = acquire(scorer, scores, samples, kExploit, rng);
    const SectionChoice explore = acquire(scorer, scores, samples, kExplore, rng);
    // Exploit stays where the belief is certain and the fit is best.
    EXPECT_EQ(exploit.orientation_stddev, 0.0) << "spread " << spread;
    EXPECT_EQ(exploit.orientation_mean, scores.mean.maxCoeff());
    // Explore goes to the most uncertain orientation, the cap in profile, and its spread
    // grows with the cap's.
    EXPECT_EQ(explore.orientation_stddev, scores.stddev.maxCoeff());
    EXPECT_GT(explore.angles.tilt_polar, 45.0 * M_PI / 180.0) << "spread " << spread;
    EXPECT_GT(explore.orientation_stddev, 1.5 * previous_explore_sigma) << "spread " << spread;
    previous_explore_sigma = explore.orientation_stddev;
    // ... and to a section through the cap: its slab overlaps the cap's world z range.
    const SectionScores sections = scorer.scoreSections(samples, explore.orientation_index);
    EXPECT_EQ(explore.section_stddev, sections.stddev.maxCoeff());
    EXPECT_GT(explore.section_stddev, 0.0);
    const Eigen::Matrix3d r = orientations.rotation(explore.orientation_index);
    double cap_low = 1.0, cap_high = -1.0;
    for (int i = 0; i < grid()->size(); ++i) {
      const Eigen::Vector3d d = grid()->directions().col(i);
      if (std::acos(d.z()) >= kCapAngle) continue;
      for (int c = 0; c < samples.sampleCount(); ++c) {
        const double z = (r * (samples.radius(i, c) * d)).z();
        cap_low = std::min(cap_low, z);
        cap_high = std::max(cap_high, z);
      }
    }
    const double half = 0.5 * explore.section_width;
    EXPECT_LT(explore.section_height - half, cap_high) << "spread " << spread;
    EXPECT_GT(explore.section_height + half, cap_low) << "spread " << spread;
  }
}

TEST(Acquisition, UcbTradesMeanAgainstSpread) {
  std::mt19937_64 rng(1);
  const Eigen::VectorXd mean = (Eigen::VectorXd(3) << 0.002, 0.001, -0.004).finished();
  const Eigen::VectorXd stddev = (Eigen::VectorXd(3) << 0.0, 0.0015, 0.003).finished();
  EXPECT_EQ(chooseOrientation(mean, stddev, {"ucb", 0.0}, rng), 0);
  EXPECT_EQ(chooseOrientation(mean, stddev, {"ucb", 1.0}, rng), 1);  // 2.5 mm > 2 mm
  EXPECT_EQ(chooseOrientation(mean, stddev, {"ucb", 4.0}, rng), 2);  // 8 mm > 7 mm
  EXPECT_EQ(chooseOrientation(mean, stddev, {"explore", 0.0}, rng), 2);
  // Sections: eq. 6 seeks the most likely interference (lowest mean) plus spread.
  EXPECT_EQ(chooseSection(mean, stddev, {"exploit", 0.0}, rng), 2);
  EXPECT_EQ(chooseSection(-mean, stddev, {"ucb", 0.1}, rng), 0);
}

TEST(Acquisition, RandomIsUniformAndSeeded) {
  const Eigen::VectorXd mean = Eigen::VectorXd::Zero(5);
  const Eigen::VectorXd stddev = Eigen::VectorXd::Zero(5);
  std::mt19937_64 a(99), b(99);
  std::vector<int> counts(5, 0);
  const int draws = 5000;
  for (int k = 0; k < draws; ++k) {
    const int i = chooseOrientation(mean, stddev, kRandom, a);
    EXPECT_EQ(i, chooseOrientation(mean, stddev, kRandom, b));
    ++counts[i];
  }
  // Binomial(5000, 0.2): sd 28; 5 sd either side.
  for (int c : counts)
    EXPECT_NEAR(c, draws / 5, 140);
}

TEST(Acquisition, InitialSectionsAreTheTwelveBySixGrid) {
  const std::vector<InitialSection> grasps = initialSections();
  ASSERT_EQ(grasps.size(), 72u);
  std::set<std::pair<long, long>> distinct;
  for (const InitialSection& g : grasps) {
    // The orientation brings the named object axis onto the insertion axis.
    const Eigen::Vector3d axis(std::sin(g.angles.tilt_polar) * std::cos(g.angles.tilt_azimuth),
                               std::sin(g.angles.tilt_polar) * std::sin(g.angles.tilt_azimuth),
                               std::cos(g.angles.tilt_polar));
    EXPECT_LT((g.orientation * axis - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
    EXPECT_EQ(g.section_height, 0.0);
    distinct.insert(
        {std::lround(g.angles.tilt_polar * 1e6), std::lround(g.angles.tilt_azimuth * 1e6)});
  }
  EXPECT_EQ(distinct.size(), 72u);
}

TEST(Acquisition, BadInputGivesClearErrors) {
  std::mt19937_64 rng(0);
  const Eigen::VectorXd three = Eigen::VectorXd::Zero(3);
  const auto message = [&](const AcquisitionSettings& s, const Eigen::VectorXd& m,
                           const Eigen::VectorXd& d) {
    try {
      (void)chooseOrientation(m, d, s, rng);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NE(message({"ucb", nan}, three, three).find("lambda nan"), std::string::npos);
  EXPECT_NE(message({"ucb", inf}, three, three).find("lambda inf"), std::string::npos);
  EXPECT_NE(message({"ucb", -1.0}, three, three).find("expected a finite value >= 0"),
            std::string::npos);
  EXPECT_NE(message(kUcb, Eigen::VectorXd(), Eigen::VectorXd()).find("no orientation scores"),
            std::string::npos);
  EXPECT_NE(message(kUcb, three, Eigen::VectorXd::Zero(2)).find("differ in size"),
            std::string::npos);
  const PolicyRegistry& policies = acquisitionPolicies();
  EXPECT_THROW((void)policies.canonicalName("greedy"), std::invalid_argument);
  EXPECT_EQ(policies.canonicalName("bo"), "ucb");
  for (const std::string p : {"ucb", "exploit", "explore", "random"}) {
    EXPECT_EQ(policies.canonicalName(p), p);
  }
}

}  // namespace
}  // namespace tactex::estimation
