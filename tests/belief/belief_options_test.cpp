// The belief's options describe themselves, and refuse a bad value in the words of their
// parameter lists.
#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <random>
#include <string>

#include "tactex/estimation/belief/gp_hyperparameter_fit.hpp"
#include "tactex/estimation/belief/shape_belief.hpp"

namespace tactex::estimation {
namespace {

std::string messageOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const robot::InvalidParameter& e) {
    return e.what();
  }
  return "no robot::InvalidParameter";
}

TEST(ShapeBeliefOptions, DefaultsValidateAndEveryScalarFieldIsListed) {
  EXPECT_NO_THROW(ShapeBeliefOptions{}.validate());
  EXPECT_NO_THROW(ShapeBelief(ShapeBeliefOptions{}));
  const auto& list = ShapeBeliefOptions::parameters();
  EXPECT_EQ(list.names(),
            (std::vector<std::string>{"profile_mean_and_scale_on_update", "exact_sample_limit",
                                      "fourier_features", "sample_jitter", "kernel", "noise",
                                      "known_noise_sd", "noise_floor_sd", "min_signal_sd",
                                      "max_length_scale"}));
  EXPECT_EQ(list.info("kernel").range_text, "one of: squared_exponential, matern52, matern32");
  EXPECT_EQ(list.info("kernel").default_text, "matern32");
  EXPECT_EQ(list.info("noise").default_text, "fitted");
  EXPECT_EQ(list.info("known_noise_sd").unit, "m");
  EXPECT_EQ(list.info("fourier_features").default_text, "1024");
  EXPECT_EQ(list.info("sample_jitter").range_text, ">= 0");
  EXPECT_EQ(list.info("max_length_scale").range_text, "in [0.05, 4]");
}

TEST(ShapeBeliefOptions, ABadValueIsRefusedByTheOptionsAndTheBelief) {
  ShapeBeliefOptions options;
  options.fourier_features = 0;
  EXPECT_EQ(messageOf([&] { options.validate(); }),
            "ShapeBeliefOptions.fourier_features = 0, expected >= 2");
  EXPECT_EQ(messageOf([&] { ShapeBelief belief(options); }),
            "ShapeBelief: random Fourier features of pathwise samples, even: "
            "ShapeBeliefOptions.fourier_features = 0, expected >= 2");
  options.fourier_features = 1023;
  EXPECT_EQ(messageOf([&] { options.validate(); }),
            "ShapeBeliefOptions.fourier_features = 1023, expected an even count (sine-cosine "
            "pairs)");
  options = ShapeBeliefOptions{};
  options.centre = Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
  EXPECT_NE(messageOf([&] { options.validate(); }).find("expected finite coordinates"),
            std::string::npos);
  options = ShapeBeliefOptions{};
  options.kernel = "rbf";
  EXPECT_EQ(messageOf([&] { options.validate(); }),
            "ShapeBeliefOptions.kernel = 'rbf', expected one of: squared_exponential, matern52, "
            "matern32");
  options = ShapeBeliefOptions{};
  options.noise = "known";
  options.noise_floor_sd = 0.0;
  EXPECT_NE(messageOf([&] { options.validate(); }).find("expected a positive noise or floor"),
            std::string::npos);
  options.known_noise_sd = 0.0005;
  EXPECT_NO_THROW(options.validate());
  EXPECT_DOUBLE_EQ(*options.model().known_noise_variance, 0.0005 * 0.0005);
  options = ShapeBeliefOptions{};
  options.fit.restarts = -1;
  EXPECT_EQ(messageOf([&] { ShapeBelief belief(options); }),
            "ShapeBelief: random starts besides the warm or default start: "
            "GpFitOptions.restarts = -1, expected >= 0");
}

TEST(GpFitOptions, DefaultsValidateAndABadValueIsRefusedByTheFit) {
  EXPECT_NO_THROW(GpFitOptions{}.validate());
  EXPECT_EQ(GpFitOptions::parameters().names().size(), 9U);
  GpFitOptions options;
  options.tolerance = 0.0;
  EXPECT_EQ(messageOf([&] { options.validate(); }), "GpFitOptions.tolerance = 0, expected > 0");
  // Four points on the unit sphere: enough for a fit, so only the options are refused.
  Eigen::Matrix3Xd directions(3, 4);
  directions << 1, 0, 0, -1, 0, 1, 0, 0, 0, 0, 1, 0;
  const Eigen::VectorXd radii = Eigen::VectorXd::Constant(4, 0.02);
  std::mt19937_64 rng(1);
  EXPECT_EQ(messageOf([&] {
              (void)fitGpHyperparameters(directions, radii, GpHyperparameterBounds::forRadii(radii),
                                         std::nullopt, options, rng);
            }),
            "fitGpHyperparameters: Ipopt's relative convergence tolerance for runs on all "
            "points: GpFitOptions.tolerance = 0, expected > 0");
}

}  // namespace
}  // namespace tactex::estimation
