// The hyperparameter fit's shortcuts against the exact quantities they stand for: the profiled
// likelihood against the full one, and the subset search with its whitened polish against
// full-data Ipopt runs from every start.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "belief/belief_test_support.hpp"
#include "tactex/estimation/belief/gp_hyperparameter_fit.hpp"
#include "tactex/estimation/belief/gp_likelihood.hpp"

namespace tactex::estimation {
namespace {

struct Rays {
  Eigen::Matrix3Xd directions;
  Eigen::VectorXd radii;
};

// Three scanned sections of a sphere with 1 mm noise, optionally bulged into a smooth
// non-spherical shape (a sphere alone leaves the signal variance at its bound and the
// likelihood flat in the length scale).
Rays scannedSphere(int per_band, std::mt19937_64& rng, bool bulged = false) {
  Eigen::Matrix3Xd points =
      testing::sphereBands(Eigen::Vector3d::Zero(), 0.02, per_band, 0.003, 0.001, rng);
  if (bulged) {
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      const Eigen::Vector3d u = points.col(i).normalized();
      points.col(i) *= 1.0 + 0.15 * u.x() * u.y() + 0.1 * u.z() * u.z();
    }
  }
  return {points.colwise().normalized(), points.colwise().norm().transpose()};
}

TEST(GpProfiledLikelihood, EqualsTheFullLikelihoodAtTheProfiledOptimum) {
  std::mt19937_64 rng(31);
  const Rays data = scannedSphere(60, rng, true);
  const auto bounds = GpHyperparameterBounds::forRadii(data.radii);
  GpLikelihoodWorkspace profiled(data.directions, data.radii);
  GpLikelihoodWorkspace full(data.directions, data.radii);
  for (const auto& [length, ratio] : {std::pair{0.3, 0.5}, {0.8, 10.0}, {1.5, 0.05}}) {
    GpLikelihood at;
    GpHyperparameters best;
    ASSERT_TRUE(profiled.evaluateProfiled(length, ratio, bounds, true, at, best));
    EXPECT_DOUBLE_EQ(best.length_scale, length);
    EXPECT_NEAR(best.noise_variance / best.signal_variance, ratio, 1e-12 * ratio);
    GpLikelihood reference;
    ASSERT_TRUE(full.evaluate(best, true, reference));
    EXPECT_NEAR(at.value, reference.value, 1e-10 * std::abs(reference.value));
    // The mean and the scale are maximized: their full-likelihood derivatives vanish (the
    // scale's is that of log s^2 and log noise together).
    const double scale_derivative = reference.gradient(1) + reference.gradient(2);
    EXPECT_NEAR(scale_derivative, 0.0, 1e-8 * static_cast<double>(data.radii.size()));
    EXPECT_NEAR(reference.gradient(3) * best.noise_variance, 0.0, 1e-9 * best.mean);
    // The envelope theorem: the profiled derivatives are the full ones at the optimum.
    EXPECT_NEAR(at.gradient(0), reference.gradient(0), 1e-8 * (1.0 + std::abs(at.gradient(0))));
    EXPECT_NEAR(at.gradient(2), reference.gradient(2), 1e-8 * (1.0 + std::abs(at.gradient(2))));
  }
}

TEST(GpProfiledLikelihood, GradientMatchesCentralDifferencesOfTheProfiledValue) {
  std::mt19937_64 rng(32);
  const Rays data = scannedSphere(50, rng);
  const auto bounds = GpHyperparameterBounds::forRadii(data.radii);
  GpLikelihoodWorkspace workspace(data.directions, data.radii);
  const double length = 0.6, ratio = 2.0, step = 1e-5;
  GpLikelihood at;
  GpHyperparameters best;
  ASSERT_TRUE(workspace.evaluateProfiled(length, ratio, bounds, true, at, best));
  auto value = [&](double dl, double dr) {
    GpLikelihood out;
    GpHyperparameters ignored;
    EXPECT_TRUE(workspace.evaluateProfiled(length * std::exp(dl), ratio * std::exp(dr), bounds,
                                           false, out, ignored));
    return out.value;
  };
  const double by_length = (value(step, 0.0) - value(-step, 0.0)) / (2.0 * step);
  const double by_ratio = (value(0.0, step) - value(0.0, -step)) / (2.0 * step);
  // Rounding of an O(N) likelihood divided by the step dominates the difference's error.
  const double tolerance = 1e-12 * std::abs(at.value) / step + 1e-6;
  EXPECT_NEAR(at.gradient(0), by_length, tolerance);
  EXPECT_NEAR(at.gradient(2), by_ratio, tolerance);
}

TEST(GpHyperparameterFit, SubsetSearchWithWhitenedPolishReachesTheFullDataOptimum) {
  std::mt19937_64 rng(33);
  const Rays data = scannedSphere(200, rng, true);  // 600 points
  const auto bounds = GpHyperparameterBounds::forRadii(data.radii);
  GpFitOptions subset_options;
  subset_options.subset_size = 200;
  GpFitOptions full_options;
  full_options.subset_size = 1000;  // every start runs on all points, to tolerance 1e-7
  std::mt19937_64 subset_rng(5), full_rng(5);
  const GpFitResult fast = fitGpHyperparameters(data.directions, data.radii, bounds, std::nullopt,
                                                subset_options, subset_rng);
  const GpFitResult exact = fitGpHyperparameters(data.directions, data.radii, bounds, std::nullopt,
                                                 full_options, full_rng);
  EXPECT_GT(fast.subset_evaluations, 0);
  EXPECT_EQ(exact.subset_evaluations, 0);
  EXPECT_LT(fast.evaluations, exact.evaluations);
  EXPECT_GE(fast.log_marginal_likelihood, exact.log_marginal_likelihood - 1e-4)
      << "difference " << fast.log_marginal_likelihood - exact.log_marginal_likelihood
      << "; fast length " << fast.hyperparameters.length_scale << " noise "
      << fast.hyperparameters.noise_variance << " signal " << fast.hyperparameters.signal_variance
      << ", exact " << exact.hyperparameters.length_scale << " "
      << exact.hyperparameters.noise_variance << " " << exact.hyperparameters.signal_variance;
  // The reported likelihood is the exact one on all points at the returned hyperparameters.
  GpLikelihoodWorkspace check(data.directions, data.radii);
  GpLikelihood value;
  ASSERT_TRUE(check.evaluate(fast.hyperparameters, false, value));
  EXPECT_NEAR(value.value, fast.log_marginal_likelihood,
              1e-10 * std::abs(fast.log_marginal_likelihood));
}

TEST(GpHyperparameterFit, WarmStartedPolishFromAPerturbedOptimumRecoversIt) {
  std::mt19937_64 rng(34);
  const Rays data = scannedSphere(200, rng, true);
  const auto bounds = GpHyperparameterBounds::forRadii(data.radii);
  GpFitOptions options;
  options.subset_size = 200;
  std::mt19937_64 fit_rng(6);
  const GpFitResult optimum =
      fitGpHyperparameters(data.directions, data.radii, bounds, std::nullopt, options, fit_rng);
  GpHyperparameters perturbed = optimum.hyperparameters;
  perturbed.length_scale *= 1.3;
  perturbed.noise_variance *= 0.6;
  options.restarts = 0;
  const GpFitResult polished =
      fitGpHyperparameters(data.directions, data.radii, bounds, perturbed, options, fit_rng);
  EXPECT_GE(polished.log_marginal_likelihood, optimum.log_marginal_likelihood - 1e-4);
  EXPECT_NEAR(polished.hyperparameters.length_scale, optimum.hyperparameters.length_scale,
              0.02 * optimum.hyperparameters.length_scale);
}

}  // namespace
}  // namespace tactex::estimation
