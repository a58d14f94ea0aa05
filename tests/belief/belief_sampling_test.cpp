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

class SamplingOfKernel : public ::testing::TestWithParam<GpKernel> {};

TEST_P(SamplingOfKernel, ExactAndPathwiseAgreeWithinMonteCarloError) {
  std::mt19937_64 rng(41);
  const Eigen::Matrix3Xd points =
      testing::sphereBands(Eigen::Vector3d::Zero(), 0.02, 40, 0.003, 0.001, rng);
  ShapeBeliefOptions options;
  options.kernel = toString(GetParam());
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

// The closed forms, written from the distance itself (not from 1 - u.v as the library does).
double kernelCorrelation(GpKernel kernel, double distance, double length_scale) {
  const double r = distance / length_scale;
  if (kernel == GpKernel::kMatern52) {
    return (1.0 + std::sqrt(5.0) * r + 5.0 * r * r / 3.0) * std::exp(-std::sqrt(5.0) * r);
  }
  if (kernel == GpKernel::kMatern32)
    return (1.0 + std::sqrt(3.0) * r) * std::exp(-std::sqrt(3.0) * r);
  return std::exp(-0.5 * r * r);
}

// Far more noise than signal leaves the posterior at the prior, so the pathwise draws show the
// covariance their random Fourier features imply. Pooling draws of many feature sets (each
// call draws its own frequencies) averages the features' own error away: the pooled
// covariance converges to the kernel itself, which tells a wrong spectral density (normal for
// a Matern kernel, or a Student t of the wrong degrees) from the right one.
TEST_P(SamplingOfKernel, PathwisePriorDrawsHaveTheKernelsCovariance) {
  std::mt19937_64 rng(43);
  ShapeBeliefOptions options;
  options.kernel = toString(GetParam());
  options.fourier_features = 256;
  ShapeBelief belief(options);
  const double length_scale = 0.4, variance = 1e-6;
  belief.fit(testing::sphereBands(Eigen::Vector3d::Zero(), 0.02, 4, 0.003, 0.0, rng),
             GpHyperparameters{length_scale, variance, 1e4, 0.02});
  // Rings 10 degrees apart: the pole's chordal distances to ring j are 2 sin(5 (j + 1) deg),
  // from 0.44 l to 2.5 l over the first six rings.
  const int azimuths = 4, rings = 17;
  const auto grid = std::make_shared<const DirectionGrid>(DirectionGrid::latLong(azimuths, rings));
  const Eigen::Index pole = static_cast<Eigen::Index>(rings) * azimuths;
  const Eigen::Index compared = 6 * azimuths;
  const int calls = 64, per_call = 1000;
  Eigen::VectorXd products = Eigen::VectorXd::Zero(compared);
  double pole_squares = 0.0, pole_sum = 0.0;
  for (int c = 0; c < calls; ++c) {
    const SurfaceSamples samples = belief.samplePathwise(grid, per_call, rng);
    const Eigen::MatrixXd centred = samples.radius.array() - 0.02;
    const auto at_pole = centred.row(pole).array();
    for (Eigen::Index i = 0; i < compared; ++i)
      products(i) += (at_pole * centred.row(i).array()).sum();
    pole_squares += at_pole.square().sum();
    pole_sum += at_pole.sum();
  }
  const double total = static_cast<double>(calls) * per_call;
  // Standard errors: Monte Carlo sqrt((1 + rho^2) / S) = 0.006 and the features'
  // sqrt(0.5 / D) per call over sqrt(calls), D = 128 pairs: 0.008.
  EXPECT_NEAR(pole_squares / total / variance, 1.0, 0.04);
  EXPECT_NEAR(pole_sum / total, 0.0, 4.0 * std::sqrt(variance / total));
  for (Eigen::Index i = 0; i < compared; ++i) {
    const double distance = (grid->directions().col(i) - grid->directions().col(pole)).norm();
    EXPECT_NEAR(products(i) / total / variance,
                kernelCorrelation(GetParam(), distance, length_scale), 0.04)
        << "chordal distance " << distance / length_scale << " l";
  }
}

INSTANTIATE_TEST_SUITE_P(AllKernels, SamplingOfKernel,
                         ::testing::Values(GpKernel::kSquaredExponential, GpKernel::kMatern52,
                                           GpKernel::kMatern32),
                         [](const auto& test) { return toString(test.param); });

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
