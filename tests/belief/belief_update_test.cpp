// Incremental updates and the strong exception guarantee.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "belief/belief_test_support.hpp"
#include "tactex/estimation/belief/shape_belief.hpp"

namespace tactex::estimation {
namespace {

const Eigen::Vector3d kCentre(0.001, 0.0, -0.002);

Eigen::Matrix3Xd cloud(int per_band, std::mt19937_64& rng) {
  return testing::sphereBands(kCentre, 0.02, per_band, 0.003, 0.001, rng);
}

struct Snapshot {
  int count;
  GpHyperparameters h;
  double lml;
  Eigen::Vector3d centre;
  Eigen::VectorXd mean, variance;
};

Snapshot snapshot(const ShapeBelief& belief, const Eigen::Matrix3Xd& queries) {
  Snapshot s{belief.pointCount(),
             belief.hyperparameters(),
             belief.logMarginalLikelihood(),
             belief.centre(),
             {},
             {}};
  belief.predict(queries, s.mean, s.variance);
  return s;
}

void expectSame(const Snapshot& a, const Snapshot& b) {
  EXPECT_EQ(a.count, b.count);
  EXPECT_EQ(a.h.length_scale, b.h.length_scale);
  EXPECT_EQ(a.h.signal_variance, b.h.signal_variance);
  EXPECT_EQ(a.h.noise_variance, b.h.noise_variance);
  EXPECT_EQ(a.h.mean, b.h.mean);
  EXPECT_EQ(a.lml, b.lml);
  EXPECT_EQ(a.centre, b.centre);
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_EQ(a.variance, b.variance);
}

double relative(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

class IncrementalUpdate : public ::testing::TestWithParam<bool> {};

TEST_P(IncrementalUpdate, EqualsFullRefactorization) {
  std::mt19937_64 rng(31);
  const Eigen::Matrix3Xd all = cloud(200, rng);  // 600 points, bands in order
  ShapeBeliefOptions options;
  options.centre = kCentre + Eigen::Vector3d(0.0005, -0.0003, 0.0002);
  options.profile_mean_and_scale_on_update = GetParam();
  ShapeBelief incremental(options);
  incremental.fit(all.leftCols(300), GpHyperparameters{0.5, 4e-6, 1e-6, 0.02});
  // Two revolutions' worth, the second larger than the spare capacity so the factor grows.
  incremental.addPoints(all.middleCols(300, 100));
  const auto report = incremental.addPoints(all.rightCols(200));
  EXPECT_EQ(report.added_points, 200);
  EXPECT_EQ(report.total_points, 600);
  if (!GetParam()) {
    EXPECT_EQ(incremental.hyperparameters().length_scale, 0.5);
  }

  ShapeBelief full(options);
  full.fit(all, incremental.hyperparameters());
  const Eigen::Matrix3Xd queries = testing::randomDirections(300, rng);
  const Snapshot a = snapshot(incremental, queries), b = snapshot(full, queries);
  EXPECT_LT(relative(a.mean, b.mean), 1e-9);
  EXPECT_LT(relative(a.variance, b.variance), 1e-9);
  EXPECT_NEAR(a.lml, b.lml, 1e-9 * std::abs(b.lml));
}

INSTANTIATE_TEST_SUITE_P(WithAndWithoutProfiling, IncrementalUpdate, ::testing::Bool());

TEST(BeliefUpdate, ProfilingMeanAndScaleNeverLowersTheLikelihood) {
  std::mt19937_64 rng(32);
  const Eigen::Matrix3Xd all = cloud(150, rng);
  ShapeBeliefOptions fixed_options;
  fixed_options.profile_mean_and_scale_on_update = false;
  fixed_options.centre = kCentre;
  ShapeBeliefOptions profiled_options = fixed_options;
  profiled_options.profile_mean_and_scale_on_update = true;
  // Deliberately poor start: mean 1 mm off and variances 4x too large.
  const GpHyperparameters start{0.6, 1.6e-5, 4e-6, 0.021};
  ShapeBelief fixed(fixed_options), profiled(profiled_options);
  fixed.fit(all.leftCols(300), start);
  profiled.fit(all.leftCols(300), start);
  fixed.addPoints(all.rightCols(150));
  profiled.addPoints(all.rightCols(150));
  EXPECT_GT(profiled.logMarginalLikelihood(), fixed.logMarginalLikelihood());
  EXPECT_NEAR(profiled.hyperparameters().mean, 0.02, 0.0005);
}

TEST(BeliefUpdate, BadInputThrowsAndLeavesTheBeliefIntact) {
  std::mt19937_64 rng(33);
  ShapeBelief belief;
  const Eigen::Matrix3Xd points = cloud(60, rng);
  belief.fit(points, rng);
  const Eigen::Matrix3Xd queries = testing::randomDirections(50, rng);
  const Snapshot before = snapshot(belief, queries);

  Eigen::Matrix3Xd with_nan = cloud(20, rng);
  with_nan(1, 7) = std::numeric_limits<double>::quiet_NaN();
  Eigen::Matrix3Xd collinear(3, 30);
  for (int i = 0; i < 30; ++i)
    collinear.col(i) = Eigen::Vector3d(0.001 * i, 0.002 * i, -0.001 * i);
  const Eigen::Matrix3Xd empty(3, 0);
  const Eigen::Matrix3Xd three = points.leftCols(3);
  Eigen::Matrix3Xd at_centre = cloud(5, rng);
  at_centre.col(2) = belief.centre();

  for (const Eigen::Matrix3Xd* bad :
       std::initializer_list<const Eigen::Matrix3Xd*>{&with_nan, &collinear, &empty, &three}) {
    EXPECT_THROW(belief.fit(*bad, rng), std::invalid_argument);
    EXPECT_THROW(belief.fit(*bad, GpHyperparameters{}), std::invalid_argument);
    expectSame(before, snapshot(belief, queries));
  }
  for (const Eigen::Matrix3Xd* bad :
       std::initializer_list<const Eigen::Matrix3Xd*>{&with_nan, &empty, &at_centre}) {
    EXPECT_THROW(belief.addPoints(*bad), std::invalid_argument);
    expectSame(before, snapshot(belief, queries));
  }
  EXPECT_THROW(belief.fit(points, GpHyperparameters{-1.0, 1e-6, 1e-6, 0.02}),
               std::invalid_argument);
  expectSame(before, snapshot(belief, queries));
  try {
    belief.addPoints(with_nan);
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("point 7"), std::string::npos) << error.what();
  }
}

TEST(BeliefUpdate, FirstAddPointsFitsAnEmptyBelief) {
  std::mt19937_64 rng(34);
  ShapeBelief belief;
  EXPECT_TRUE(belief.empty());
  const auto report = belief.addPoints(cloud(50, rng));
  EXPECT_EQ(report.total_points, 150);
  EXPECT_FALSE(belief.empty());
  EXPECT_NEAR(belief.hyperparameters().mean, 0.02, 0.001);
}

}  // namespace
}  // namespace tactex::estimation
