// The likelihood's algebra: the blocked inverse and the analytic gradient.
#include "tactex/estimation/belief/gp_likelihood.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <random>

#include "belief/belief_test_support.hpp"

namespace tactex::estimation {
namespace {

TEST(GpLikelihood, InverseFromCholeskyMatchesDenseInverse) {
  std::mt19937_64 rng(3);
  // 150 is not a multiple of the block size, so the ragged last block is exercised.
  for (int n : {1, 7, 64, 150}) {
    const Eigen::Matrix3Xd d = testing::randomDirections(n, rng);
    Eigen::MatrixXd k(n, n);
    squaredExponentialCovariance(d, d, 0.4, 2.0, k);
    k.diagonal().array() += 0.05;
    const Eigen::MatrixXd expected = k.inverse();
    Eigen::MatrixXd work = k;
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(work);
    invertFromCholeskyInPlace(work);
    const Eigen::MatrixXd lower = work.triangularView<Eigen::Lower>();
    const Eigen::MatrixXd expected_lower = expected.triangularView<Eigen::Lower>();
    EXPECT_LT((lower - expected_lower).norm(), 1e-10 * expected.norm()) << "n = " << n;
  }
}

class GpLikelihoodOfKernel : public ::testing::TestWithParam<GpKernel> {};

TEST_P(GpLikelihoodOfKernel, GradientMatchesCentralDifferences) {
  std::mt19937_64 rng(4);
  const Eigen::Matrix3Xd points =
      testing::sphereBands(Eigen::Vector3d::Zero(), 0.02, 40, 0.003, 0.001, rng);
  const Eigen::Matrix3Xd d = points.colwise().normalized();
  const Eigen::VectorXd r = points.colwise().norm().transpose();
  GpLikelihoodWorkspace workspace(d, r, GetParam());
  const GpHyperparameters h{0.35, 4e-6, 1.5e-6, 0.0195};
  GpLikelihood at;
  ASSERT_TRUE(workspace.evaluate(h, true, at));
  // Coordinates: log l, log s^2, log noise, mean (step in metres for the mean).
  const double steps[4] = {1e-5, 1e-5, 1e-5, 1e-8};
  for (int i = 0; i < 4; ++i) {
    auto shifted = [&](double sign) {
      GpHyperparameters p = h;
      if (i == 0) p.length_scale *= std::exp(sign * steps[i]);
      if (i == 1) p.signal_variance *= std::exp(sign * steps[i]);
      if (i == 2) p.noise_variance *= std::exp(sign * steps[i]);
      if (i == 3) p.mean += sign * steps[i];
      GpLikelihood value;
      EXPECT_TRUE(workspace.evaluate(p, false, value));
      return value.value;
    };
    const double numeric = (shifted(1.0) - shifted(-1.0)) / (2.0 * steps[i]);
    // Central differences are accurate to O(step^2) times the third derivative; the rounding
    // of an O(N) likelihood divided by the step dominates: about 1e-14 * |LML| / step with the
    // Cholesky's rounding, bounded here by 1e-12.
    const double tolerance = 1e-7 * std::abs(numeric) + 1e-12 * std::abs(at.value) / steps[i];
    EXPECT_NEAR(at.gradient(i), numeric, tolerance) << "coordinate " << i;
  }
}

// With the noise known, the mean is profiled in closed form: the value is the full likelihood
// at the best mean, and the two derivatives are those of the profiled value.
TEST_P(GpLikelihoodOfKernel, KnownNoiseProfilesTheMeanAndItsGradientMatchesDifferences) {
  std::mt19937_64 rng(6);
  const Eigen::Matrix3Xd points =
      testing::sphereBands(Eigen::Vector3d::Zero(), 0.02, 40, 0.003, 0.001, rng);
  const Eigen::Matrix3Xd d = points.colwise().normalized();
  const Eigen::VectorXd r = points.colwise().norm().transpose();
  GpLikelihoodWorkspace workspace(d, r, GetParam());
  const auto bounds = GpHyperparameterBounds::forRadii(r);
  const double l = 0.35, s2 = 4e-6, noise = 1e-6;
  GpLikelihood at;
  GpHyperparameters best;
  ASSERT_TRUE(workspace.evaluateKnownNoise(l, s2, noise, bounds, true, at, best));
  EXPECT_EQ(best.length_scale, l);
  EXPECT_EQ(best.signal_variance, s2);
  EXPECT_EQ(best.noise_variance, noise);
  GpLikelihoodWorkspace full(d, r, GetParam());
  GpLikelihood value;
  ASSERT_TRUE(full.evaluate(best, false, value));
  EXPECT_NEAR(value.value, at.value, 1e-10 * std::abs(at.value));
  // The mean is the maximizer: moving it either way lowers the likelihood.
  for (double step : {-1e-5, 1e-5}) {
    GpHyperparameters moved = best;
    moved.mean += step;
    ASSERT_TRUE(full.evaluate(moved, false, value));
    EXPECT_LT(value.value, at.value);
  }
  const double h = 1e-5;
  auto profiled = [&](double dl, double ds) {
    GpLikelihood out;
    GpHyperparameters ignored;
    EXPECT_TRUE(workspace.evaluateKnownNoise(l * std::exp(dl), s2 * std::exp(ds), noise, bounds,
                                             false, out, ignored));
    return out.value;
  };
  const double by_length = (profiled(h, 0.0) - profiled(-h, 0.0)) / (2.0 * h);
  const double by_signal = (profiled(0.0, h) - profiled(0.0, -h)) / (2.0 * h);
  const double tolerance = 1e-12 * std::abs(at.value) / h;
  EXPECT_NEAR(at.gradient(0), by_length, 1e-7 * std::abs(by_length) + tolerance);
  EXPECT_NEAR(at.gradient(1), by_signal, 1e-7 * std::abs(by_signal) + tolerance);
}

INSTANTIATE_TEST_SUITE_P(AllKernels, GpLikelihoodOfKernel,
                         ::testing::Values(GpKernel::kSquaredExponential, GpKernel::kMatern52,
                                           GpKernel::kMatern32),
                         [](const auto& test) { return toString(test.param); });

// An optimizer asks for the value and the gradient at the same point in either order; the
// workspace serves the second from what the first computed, and must give what a fresh
// evaluation gives, and nothing cached at a point it has since left.
TEST(GpLikelihood, CachedValueAndGradientEqualAFreshEvaluation) {
  std::mt19937_64 rng(5);
  const Eigen::Matrix3Xd d = testing::randomDirections(90, rng);
  const Eigen::VectorXd r = (Eigen::VectorXd::Random(90).array() * 0.002 + 0.02).matrix();
  GpLikelihoodWorkspace cached(d, r);
  const GpHyperparameters h{0.6, 1e-6, 1e-6, 0.02};
  const GpHyperparameters other{0.7, 2e-6, 1e-6, 0.021};
  auto fresh = [&](const GpHyperparameters& at) {
    GpLikelihoodWorkspace workspace(d, r);
    GpLikelihood out;
    EXPECT_TRUE(workspace.evaluate(at, true, out));
    return out;
  };
  const GpLikelihood reference = fresh(h);
  GpLikelihood value_first, gradient_second, value_third;
  ASSERT_TRUE(cached.evaluate(h, false, value_first));
  ASSERT_TRUE(cached.evaluate(h, true, gradient_second));  // reuses the factor
  ASSERT_TRUE(cached.evaluate(h, false, value_third));     // after the inverse replaced it
  EXPECT_EQ(value_first.value, reference.value);
  EXPECT_EQ(value_third.value, reference.value);
  EXPECT_EQ(gradient_second.gradient, reference.gradient);
  GpLikelihood elsewhere;
  ASSERT_TRUE(cached.evaluate(other, true, elsewhere));
  const GpLikelihood other_reference = fresh(other);
  EXPECT_EQ(elsewhere.value, other_reference.value);
  EXPECT_EQ(elsewhere.gradient, other_reference.gradient);
  EXPECT_NE(elsewhere.gradient, reference.gradient);
}

}  // namespace
}  // namespace tactex::estimation
