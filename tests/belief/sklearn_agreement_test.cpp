// Agreement with scikit-learn's GaussianProcessRegressor, an independent implementation.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <random>
#include <string>

#include "belief/belief_test_support.hpp"
#include "tactex/estimation/belief/shape_belief.hpp"

namespace tactex::estimation {
namespace {

Eigen::Matrix3Xd sphereCloud(int per_band, std::mt19937_64& rng) {
  return testing::sphereBands(Eigen::Vector3d(0.001, 0.002, -0.001), 0.02, per_band, 0.003, 0.001,
                              rng);
}

double relativeError(const Eigen::VectorXd& ours, const Eigen::VectorXd& theirs) {
  return (ours - theirs).cwiseAbs().cwiseQuotient(theirs.cwiseAbs()).maxCoeff();
}

class SklearnAgreementOfKernel : public ::testing::TestWithParam<GpKernel> {};

TEST_P(SklearnAgreementOfKernel, PosteriorAndLikelihoodAtFixedHyperparameters) {
  std::mt19937_64 rng(21);
  ShapeBeliefOptions options;
  options.kernel = toString(GetParam());
  ShapeBelief belief(options);
  const GpHyperparameters fixed{0.4, 9e-6, 1e-6, 0.0201};
  belief.fit(sphereCloud(100, rng), fixed);
  const Eigen::Matrix3Xd queries = testing::randomDirections(200, rng);
  Eigen::VectorXd mean, variance;
  belief.predict(queries, mean, variance);

  testing::SklearnReference sklearn;
  std::map<std::string, double> smoothness;
  if (GetParam() == GpKernel::kMatern52) smoothness["nu"] = 2.5;
  if (GetParam() == GpKernel::kMatern32) smoothness["nu"] = 1.5;
  sklearn.writeData(belief.directions(), belief.radii(), fixed,
                    GpHyperparameterBounds::forRadii(belief.radii()), smoothness);
  sklearn.writeMatrix("queries.txt", queries.transpose());
  sklearn.run("fixed");
  const double their_lml = sklearn.result().at("log_marginal_likelihood");
  // scikit-learn's predictive variance includes the WhiteKernel's noise.
  const Eigen::VectorXd noisy_variance = variance.array() + fixed.noise_variance;
  const double mean_error = relativeError(mean, sklearn.readVector("predicted_mean.txt"));
  const double variance_error =
      relativeError(noisy_variance, sklearn.readVector("predicted_variance.txt"));
  std::printf("relative to scikit-learn: mean %.2e, variance %.2e, LML %.2e\n", mean_error,
              variance_error, std::abs(belief.logMarginalLikelihood() - their_lml) / their_lml);
  EXPECT_LT(mean_error, 1e-8);
  EXPECT_LT(variance_error, 1e-8);
  EXPECT_NEAR(belief.logMarginalLikelihood(), their_lml, 1e-8 * std::abs(their_lml));
}

// Our fitted log marginal likelihood is at least scikit-learn's optimum minus 1e-4.
void expectAtLeastSklearnOptimum(const ShapeBelief& belief,
                                 const std::map<std::string, double>& theirs) {
  const GpHyperparameters& ours = belief.hyperparameters();
  std::printf("fitted LML minus scikit-learn's optimum: %+.2e\n",
              belief.logMarginalLikelihood() - theirs.at("log_marginal_likelihood"));
  EXPECT_GE(belief.logMarginalLikelihood(), theirs.at("log_marginal_likelihood") - 1e-4)
      << "sklearn optimum: length scale " << theirs.at("length_scale") << ", signal variance "
      << theirs.at("signal_variance") << ", noise variance " << theirs.at("noise_variance")
      << "; ours: " << ours.length_scale << ", " << ours.signal_variance << ", "
      << ours.noise_variance << "; difference "
      << belief.logMarginalLikelihood() - theirs.at("log_marginal_likelihood");
}

TEST(SklearnAgreement, FittedLikelihoodAtLeastSklearnOptimum) {
  std::mt19937_64 rng(22);
  ShapeBeliefOptions options;
  options.kernel = "squared_exponential";  // the script's RBF
  ShapeBelief belief(options);
  belief.fit(sphereCloud(100, rng), rng);
  const GpHyperparameters& ours = belief.hyperparameters();

  // scikit-learn fits the three kernel hyperparameters with our mean subtracted, within the
  // same bounds, from a start different from our optimum, with restarts of its own.
  testing::SklearnReference sklearn;
  GpHyperparameters start{0.5, 1e-6, 1e-6, ours.mean};
  sklearn.writeData(belief.directions(), belief.radii(), start,
                    GpHyperparameterBounds::forRadii(belief.radii()), {{"restarts", 1}});
  sklearn.run("fit");
  expectAtLeastSklearnOptimum(belief, sklearn.result());
}

// 600 points: more than GpFitOptions::subset_size, so the fit searches a subset and polishes on
// all points in whitened coordinates.
TEST_P(SklearnAgreementOfKernel, SubsetSearchAndPolishReachAtLeastSklearnOptimum) {
  std::mt19937_64 rng(23);
  ShapeBeliefOptions options;
  options.kernel = toString(GetParam());
  ShapeBelief belief(options);
  belief.fit(sphereCloud(200, rng), rng);
  ASSERT_GT(belief.pointCount(), belief.options().fit.subset_size);
  const GpHyperparameters& ours = belief.hyperparameters();
  testing::SklearnReference sklearn;
  GpHyperparameters start{0.5, 1e-6, 1e-6, ours.mean};
  std::map<std::string, double> smoothness;
  if (GetParam() == GpKernel::kMatern52) smoothness["nu"] = 2.5;
  if (GetParam() == GpKernel::kMatern32) smoothness["nu"] = 1.5;
  sklearn.writeData(belief.directions(), belief.radii(), start,
                    GpHyperparameterBounds::forRadii(belief.radii()), smoothness);
  sklearn.run("fit");
  expectAtLeastSklearnOptimum(belief, sklearn.result());
}

INSTANTIATE_TEST_SUITE_P(AllKernels, SklearnAgreementOfKernel,
                         ::testing::Values(GpKernel::kSquaredExponential, GpKernel::kMatern52,
                                           GpKernel::kMatern32),
                         [](const auto& test) { return toString(test.param); });

}  // namespace
}  // namespace tactex::estimation
