// Joint posterior samples: exact (Cholesky) and pathwise (random Fourier features) agree.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "belief/belief_test_support.hpp"
#include "tactex/estimation/belief/shape_belief.hpp"

namespace tactex::estimation {
namespace {

struct Moments {
  Eigen::VectorXd mean;
  Eigen::MatrixXd covariance;
};

Moments moments(const Eigen::MatrixXd& samples) {
  Moments m;
  m.mean = samples.rowwise().mean();
  const Eigen::MatrixXd centred = samples.colwise() - m.mean;
  m.covariance = centred * centred.transpose() / static_cast<double>(samples.cols() - 1);
  return m;
}

TEST(BeliefSampling, ExactAndPathwiseAgreeWithinMonteCarloError) {
  std::mt19937_64 rng(41);
  const Eigen::Matrix3Xd points =
      testing::sphereBands(Eigen::Vector3d::Zero(), 0.02, 40, 0.003, 0.001, rng);
  ShapeBeliefOptions options;
  options.fourier_features = 4096;
  ShapeBelief belief(options);
  // Short length scale and visible signal, so the grid has both touched and untouched
  // directions with clearly different posteriors.
  const GpHyperparameters h{0.3, 4e-6, 1e-6, 0.02};
  belief.fit(points, h);
  const auto grid = std::make_shared<const DirectionGrid>(DirectionGrid::latLong(8, 4));
  const int count = 3000;
  const SurfaceSamples exact = belief.sampleExact(grid, count, rng);
  const SurfaceSamples pathwise = belief.samplePathwise(grid, count, rng);
  ASSERT_EQ(exact.radius.rows(), grid->size());
  ASSERT_EQ(pathwise.radius.cols(), count);
  EXPECT_EQ(exact.grid, grid);

  Eigen::VectorXd mean, variance;
  belief.predict(grid->directions(), mean, variance);
  const Moments a = moments(exact.radius), b = moments(pathwise.radius);
  // Monte-Carlo standard errors: var/S for a mean, (C_ii C_jj + C_ij^2)/S for a covariance;
  // the difference of two independent estimates has twice the variance. The shared random
  // features add a fixed error of the prior covariance of about s^2 / sqrt(F).
  const double features_error = h.signal_variance / std::sqrt(options.fourier_features);
  for (int i = 0; i < grid->size(); ++i) {
    const double mean_error = std::sqrt(2.0 * variance(i) / count);
    EXPECT_NEAR(a.mean(i), b.mean(i), 5.0 * mean_error) << "direction " << i;
    EXPECT_NEAR(a.mean(i), mean(i), 5.0 * std::sqrt(variance(i) / count)) << "direction " << i;
    for (int j = 0; j <= i; ++j) {
      const double cij = a.covariance(i, j);
      const double cov_error = std::sqrt(2.0 * (variance(i) * variance(j) + cij * cij) / count);
      EXPECT_NEAR(a.covariance(i, j), b.covariance(i, j), 5.0 * cov_error + 3.0 * features_error)
          << "directions " << i << ", " << j;
    }
    EXPECT_NEAR(a.covariance(i, i), variance(i), 5.0 * std::sqrt(2.0 / count) * variance(i));
  }
}

TEST(BeliefSampling, SampleChoosesPathwiseForLargeGrids) {
  std::mt19937_64 rng(42);
  ShapeBeliefOptions options;
  options.exact_sample_limit = 100;
  ShapeBelief belief(options);
  belief.fit(testing::sphereBands(Eigen::Vector3d::Zero(), 0.02, 50, 0.003, 0.001, rng),
             GpHyperparameters{0.4, 4e-6, 1e-6, 0.02});
  const auto large = std::make_shared<const DirectionGrid>(DirectionGrid::latLong(16, 8));
  std::mt19937_64 a(7), b(7);
  const SurfaceSamples chosen = belief.sample(large, 3, a);
  const SurfaceSamples pathwise = belief.samplePathwise(large, 3, b);
  EXPECT_EQ(chosen.radius, pathwise.radius);  // same generator state, same method
  EXPECT_EQ(chosen.sampleCount(), 3);
  EXPECT_THROW(belief.sample(large, 0, a), std::invalid_argument);
  EXPECT_THROW(belief.sample(nullptr, 3, a), std::invalid_argument);
}

}  // namespace
}  // namespace tactex::estimation
