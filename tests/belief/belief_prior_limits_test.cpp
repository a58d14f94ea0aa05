// The fit's floor on the signal spread and ceiling on the length scale: one band of a sphere
// is explained best by a calm, smooth surface that claims to know the whole object; with the
// limits the unexplored pole keeps about the prior's spread.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <random>

#include "belief_test_support.hpp"
#include "tactex/estimation/belief/shape_belief.hpp"

namespace tactex::estimation {
namespace {

constexpr double kRadius = 0.02;
constexpr double kHalfWidth = 0.0025;  // the ideal mode's band

// One band of half-width kHalfWidth about the great circle normal to x.
Eigen::Matrix3Xd equatorBand(std::mt19937_64& rng) {
  const Eigen::Matrix3Xd bands =
      testing::sphereBands(Eigen::Vector3d::Zero(), kRadius, 150, kHalfWidth, 5e-5, rng);
  return bands.leftCols(150);
}

double poleStandardDeviation(const ShapeBelief& belief) {
  Eigen::VectorXd mean, variance;
  belief.predict(Eigen::Vector3d::UnitX(), mean, variance);
  return std::sqrt(variance[0]);
}

// Centred on the sphere's centre; limits of 0 and 4 are none.
ShapeBeliefOptions centredOptions(double min_signal_sd = 0.0, double max_length_scale = 4.0) {
  ShapeBeliefOptions options;
  options.centre = Eigen::Vector3d::Zero();
  options.min_signal_sd = min_signal_sd;
  options.max_length_scale = max_length_scale;
  return options;
}

ShapeBelief fitted(const Eigen::Matrix3Xd& points, const ShapeBeliefOptions& options,
                   std::uint64_t seed) {
  ShapeBelief belief(options);
  std::mt19937_64 rng(seed);
  belief.fit(points, rng);
  return belief;
}

void expectWithinLimits(const ShapeBelief& belief) {
  const GpHyperparameters& hyper = belief.hyperparameters();
  EXPECT_GE(std::sqrt(hyper.signal_variance), belief.options().min_signal_sd * (1.0 - 1e-9));
  EXPECT_LE(hyper.length_scale, belief.options().max_length_scale * (1.0 + 1e-9));
}

TEST(ShapeBeliefPriorLimits, OneBandKeepsTheUnexploredPoleUncertain) {
  std::mt19937_64 data_rng(5);
  const Eigen::Matrix3Xd band = equatorBand(data_rng);
  const ShapeBelief unlimited = fitted(band, centredOptions(), 11);
  // A sphere's band varies by its 0.05 mm noise only: the fit calls the whole surface calm.
  const double unlimited_sd = poleStandardDeviation(unlimited);
  EXPECT_LT(unlimited_sd, 1e-3);

  const ShapeBelief limited = fitted(band, centredOptions(0.005, 0.5), 11);
  expectWithinLimits(limited);
  // The pole lies at least 2 sin((pi/2 - 0.125) / 2) = 1.32 (chordal) from every band point, 2.6
  // length scales: the Matern 3/2 correlation there is 0.06, so the data can take little of
  // the prior's 5 mm (a bound of 0.8 leaves room for the many correlated points).
  EXPECT_GE(poleStandardDeviation(limited), 0.8 * 0.005);
  // Where the band was sensed, the limited belief still knows the radius.
  Eigen::VectorXd mean, variance;
  limited.predict(Eigen::Vector3d::UnitY(), mean, variance);
  EXPECT_NEAR(mean[0], kRadius, 3e-4);
  EXPECT_LT(std::sqrt(variance[0]), 5e-4);
}

TEST(ShapeBeliefPriorLimits, AWarmStartOutsideTheLimitsIsMovedInside) {
  std::mt19937_64 data_rng(6);
  const Eigen::Matrix3Xd band = equatorBand(data_rng);
  const ShapeBelief unlimited = fitted(band, centredOptions(), 12);
  ShapeBelief limited(centredOptions(0.004, 0.3));
  limited.fit(band, unlimited.hyperparameters());  // fixed hyperparameters outside the limits
  std::mt19937_64 rng(12);
  limited.fit(band, rng);  // the refit starts from them
  expectWithinLimits(limited);
}

TEST(ShapeBeliefPriorLimits, OutOfRangeLimitsAreRefused) {
  ShapeBeliefOptions options;
  options.max_length_scale = 0.01;
  EXPECT_THROW(options.validate(), robot::InvalidParameter);
  options = ShapeBeliefOptions{};
  options.min_signal_sd = -0.001;
  EXPECT_THROW(options.validate(), robot::InvalidParameter);
}

}  // namespace
}  // namespace tactex::estimation
