// The scoring and acquisition options describe themselves, and refuse a bad value in the
// words of their parameter lists.
#include "tactex/estimation/scoring/scoring_options.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <string>

#include "tactex/estimation/scoring/acquisition_settings.hpp"
#include "tactex/estimation/scoring/fit_scorer_model.hpp"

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

TEST(ScoringOptions, DefaultsValidateAndEveryFieldIsListed) {
  EXPECT_NO_THROW(ScoringOptions{}.validate());
  const auto infos = ScoringOptions::parameters().describe();
  ASSERT_EQ(infos.size(), 3U);
  EXPECT_EQ(infos[0].name, "theta_bins");
  EXPECT_EQ(infos[0].default_text, "360");
  EXPECT_EQ(infos[1].summary(),
            "slab width along the insertion axis (the height of one section) [m], > 0");
  EXPECT_EQ(infos[2].default_text, "0.002");
}

TEST(ScoringOptions, ABadValueGetsTheListsMessageWhereverItIsChecked) {
  ScoringOptions options;
  options.slab_width = -0.002;
  const std::string expected = "ScoringOptions.slab_width = -0.002 m, expected > 0 m";
  EXPECT_EQ(messageOf([&] { options.validate(); }), expected);
  // The model names itself and what the field means in front of the same words.
  const auto grid = std::make_shared<const DirectionGrid>(DirectionGrid::latLong(16, 8));
  const std::string refused = messageOf([&] {
    FitScorerModel(robot::HoleContour::circle(0.02), grid, OrientationGrid::tiltGrid(), options);
  });
  EXPECT_EQ(refused,
            "FitScorerModel: slab width along the insertion axis (the height of one section): " +
                expected);
  options = ScoringOptions{};
  options.theta_bins = 8;
  EXPECT_EQ(messageOf([&] { options.validate(); }),
            "ScoringOptions.theta_bins = 8, expected >= 16");
}

TEST(AcquisitionSettings, DefaultsValidateAndABadLambdaIsRefused) {
  EXPECT_NO_THROW(AcquisitionSettings{}.validate());
  const auto& list = AcquisitionSettings::parameters();
  EXPECT_EQ(list.names(), (std::vector<std::string>{"policy", "lambda"}));
  EXPECT_EQ(list.info("policy").default_text, "ucb");
  EXPECT_EQ(list.info("lambda").default_text, "1");
  AcquisitionSettings settings;
  settings.lambda = -1.0;
  EXPECT_EQ(messageOf([&] { settings.validate(); }),
            "AcquisitionSettings.lambda = -1, expected >= 0");
  EXPECT_EQ(messageOf([&] { list.set(settings, "lambda", "inf"); }),
            "AcquisitionSettings.lambda = inf, expected >= 0");
}

}  // namespace
}  // namespace tactex::estimation
