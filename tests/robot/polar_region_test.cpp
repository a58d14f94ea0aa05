// The two questions an insertion asks of a polar region: how far a point sticks out of it, and
// the region grown by a margin. Checked against closed forms (a circle, a square) and, for an
// irregular star-shaped region, against the definition: every point of the grown boundary lies
// at exactly the margin from the region, and the brute-force distance agrees with the windowed
// one.
#include "tactex/robot/polar_region.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "robot/rectangle_radii.hpp"
#include "tactex/geometry/segment_distance.hpp"

namespace tactex::robot {
namespace {

constexpr double kTwoPi = 6.283185307179586;

Eigen::Vector2d at(double radius, double angle) {
  return radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
}

// A lumpy region with a thin arm: a 10 mm disc with a 2 mm wide, 30 mm long arm along +x
// and random bumps, sampled at 720 angles.
Eigen::VectorXd armRadii(int samples, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> bump(0.0, 0.002);
  Eigen::VectorXd radii(samples);
  for (int k = 0; k < samples; ++k) {
    const double angle = kTwoPi * k / samples;
    const double lateral = std::abs(0.03 * std::sin(angle));
    radii[k] = (std::cos(angle) > 0.0 && lateral < 0.001) ? 0.03 : 0.01 + bump(rng);
  }
  return radii;
}

double bruteDistance(const Eigen::VectorXd& radii, const Eigen::Vector2d& p) {
  const int n = static_cast<int>(radii.size());
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k) {
    best = std::min(
        best, geometry::distanceToSegment(p, at(radii[k], kTwoPi * k / n),
                                          at(radii[(k + 1) % n], kTwoPi * ((k + 1) % n) / n)));
  }
  return best;
}

TEST(PolarRegion, ACircleGrowsByTheMarginEverywhere) {
  const int n = 360;
  const Eigen::VectorXd circle = Eigen::VectorXd::Constant(n, 0.02);
  const Eigen::VectorXd grown = dilatePolarRegion(circle, 0.001, 180);
  // The polygon through the samples lies between the circle and the circle shrunk by its
  // chords' sagitta, and so does the grown polygon against the grown circle.
  const double sagitta = 0.02 * (1.0 - std::cos(M_PI / n));
  for (int k = 0; k < grown.size(); ++k) {
    EXPECT_LE(grown[k], 0.021 + 1e-12) << k;
    EXPECT_GE(grown[k], 0.021 - sagitta - 1e-12) << k;
  }
}

TEST(PolarRegion, ASquareGrowsIntoARoundedSquare) {
  const double a = 0.01;
  const double d = 0.002;
  const Eigen::VectorXd grown = dilatePolarRegion(test::rectangleRadii(a, a, 720), d, 8);
  // Across a side the margin adds straight; along a diagonal the corner's disc reaches out.
  EXPECT_NEAR(grown[0], a + d, 1e-9);
  EXPECT_NEAR(grown[2], a + d, 1e-9);
  EXPECT_NEAR(grown[1], a * std::sqrt(2.0) + d, 1e-9);
  EXPECT_NEAR(grown[3], a * std::sqrt(2.0) + d, 1e-9);
}

TEST(PolarRegion, TheGrownBoundaryLiesAtTheMarginFromTheRegion) {
  std::mt19937_64 rng(3);
  const Eigen::VectorXd radii = armRadii(720, rng);
  const double margin = 0.002;
  const Eigen::VectorXd grown = dilatePolarRegion(radii, margin, 720);
  for (int k = 0; k < grown.size(); ++k) {
    const Eigen::Vector2d boundary = at(grown[k], kTwoPi * k / 720);
    EXPECT_NEAR(bruteDistance(radii, boundary), margin, 1e-9) << "ray " << k;
  }
}

TEST(PolarRegion, AnArmsSlotIsWiderThanTheArmByTheMarginNotOnlyLonger) {
  std::mt19937_64 rng(4);
  const Eigen::VectorXd radii = armRadii(720, rng);
  const Eigen::VectorXd grown = dilatePolarRegion(radii, 0.002, 720);
  // The arm ends 1.91 degrees either side of +x, 30 mm out. The ray at 2 degrees (sample 4)
  // misses it by 0.05 mm, so the grown region reaches the arm's end and the margin beyond
  // (about 32 mm); adding the margin to that ray's own radius would reach 14 mm at most.
  ASSERT_LT(radii[4], 0.012 + 1e-12);
  ASSERT_EQ(radii[3], 0.03);
  EXPECT_GT(grown[4], 0.0319);
  EXPECT_LT(grown[4], 0.032 + 1e-12);
}

TEST(PolarRegion, DistanceIsZeroInsideAndTheNearestBoundaryPointOutside) {
  std::mt19937_64 rng(5);
  const Eigen::VectorXd radii = armRadii(720, rng);
  std::uniform_real_distribution<double> angle(0.0, kTwoPi);
  std::uniform_real_distribution<double> radius(0.0, 0.04);
  int outside = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector2d p = at(radius(rng), angle(rng));
    const double brute = bruteDistance(radii, p);
    const double windowed = PolarRegion(radii).distanceTo(p);
    // Inside, the distance to the boundary is positive but the distance to the region is 0.
    if (windowed == 0.0) continue;
    ++outside;
    EXPECT_NEAR(windowed, brute, 1e-12) << p.transpose();
  }
  EXPECT_GT(outside, 500);
  EXPECT_EQ(PolarRegion(radii).distanceTo(Eigen::Vector2d(0.005, 0.0)), 0.0);
  EXPECT_NEAR(PolarRegion(radii).distanceTo(Eigen::Vector2d(0.033, 0.0)), 0.003, 1e-9);
}

TEST(PolarRegion, BadInputIsNamed) {
  EXPECT_THAT([] { (void)PolarRegion(Eigen::VectorXd::Constant(2, 0.01)); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("2 radii")));
  const Eigen::VectorXd circle = Eigen::VectorXd::Constant(36, 0.01);
  EXPECT_THAT([&] { (void)dilatePolarRegion(circle, -0.001, 36); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("distance -0.001")));
  Eigen::VectorXd broken = circle;
  broken[7] = std::nan("");
  EXPECT_THAT([&] { (void)dilatePolarRegion(broken, 0.001, 36); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("radius 7")));
  EXPECT_THAT([&] { (void)dilatePolarRegion(circle, 0.001, 2); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("2 samples")));
}

}  // namespace
}  // namespace tactex::robot
