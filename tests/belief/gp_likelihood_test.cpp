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

TEST(GpLikelihood, GradientMatchesCentralDifferences) {
  std::mt19937_64 rng(4);
  const Eigen::Matrix3Xd points =
      testing::sphereBands(Eigen::Vector3d::Zero(), 0.02, 40, 0.003, 0.001, rng);
  const Eigen::Matrix3Xd d = points.colwise().normalized();
  const Eigen::VectorXd r = points.colwise().norm().transpose();
  GpLikelihoodWorkspace workspace(d, r);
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
