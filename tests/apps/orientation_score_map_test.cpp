// The score map of a scoring pass (apps/tools/orientation_score_map.cpp, shared by `tactex
// score` and `tactex run`): per tilt the best mean over the axial rotations and that same
// orientation's spread, in mm; the marked orientation's tilt and its numbers in the legend.
#include "orientation_score_map.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "apps/png_probe.hpp"

namespace tactex::cli {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Scores whose best axial rotation differs from tilt to tilt, with a spread and a fit
// probability that tell the orientations apart.
estimation::OrientationScores scoresFor(const estimation::OrientationGrid& grid) {
  estimation::OrientationScores scores;
  scores.mean.resize(grid.size());
  scores.stddev.resize(grid.size());
  scores.fit_probability.resize(grid.size());
  for (int t = 0; t < grid.tiltCount(); ++t) {
    for (int a = 0; a < grid.axialCount(); ++a) {
      const int o = grid.index(t, a);
      // Peaks at axial (t mod axialCount): the top panel must follow it per tilt.
      const int distance = std::abs(a - t % grid.axialCount());
      scores.mean[o] = -0.001 * (1 + t % 5) - 0.0001 * distance;
      scores.stddev[o] = 0.0002 + 0.00001 * o;
      scores.fit_probability[o] = (o % 8) / 8.0;
    }
  }
  return scores;
}

TEST(OrientationScoreMap, EachTiltShowsItsBestAxialRotationAndThatOrientationsSpread) {
  const auto grid = estimation::OrientationGrid::tiltGrid(30.0, 90.0);
  const estimation::OrientationScores scores = scoresFor(grid);
  const figures::ScoreMapFigure figure = orientationScoreMap(grid, scores, 0, "title");
  ASSERT_EQ(figure.panels.size(), 2u);
  ASSERT_EQ(figure.tilt_polar_deg.size(), grid.tiltCount());
  for (int t = 0; t < grid.tiltCount(); ++t) {
    const int best = grid.index(t, t % grid.axialCount());
    EXPECT_DOUBLE_EQ(figure.panels[0].values[t], 1000.0 * scores.mean[best]) << "tilt " << t;
    EXPECT_DOUBLE_EQ(figure.panels[1].values[t], 1000.0 * scores.stddev[best]) << "tilt " << t;
    const estimation::OrientationAngles angles = grid.angles(grid.index(t, 0));
    EXPECT_NEAR(figure.tilt_polar_deg[t], angles.tilt_polar * 180.0 / M_PI, 1e-9);
    EXPECT_NEAR(figure.tilt_azimuth_deg[t], angles.tilt_azimuth * 180.0 / M_PI, 1e-9);
  }
  EXPECT_THAT(figure.panels[0].quantity, HasSubstr("(mm)"));
  EXPECT_THAT(figure.panels[1].quantity, HasSubstr("(mm)"));
}

TEST(OrientationScoreMap, TheMarkIsTheGivenOrientationWithItsNumbers) {
  const auto grid = estimation::OrientationGrid::tiltGrid(30.0, 90.0);
  estimation::OrientationScores scores = scoresFor(grid);
  const int marked = grid.index(5, 2);
  scores.mean[marked] = -0.00125;
  scores.fit_probability[marked] = 0.75;
  const figures::ScoreMapFigure figure =
      orientationScoreMap(grid, scores, marked, "Orientation scores at step 3");
  EXPECT_EQ(figure.title, "Orientation scores at step 3");
  EXPECT_EQ(figure.marked_tilt, 5);
  const estimation::OrientationAngles angles = grid.angles(marked);
  const auto whole = [](double radians) {
    return std::to_string(static_cast<int>(std::lround(radians * 180.0 / M_PI)) % 360) + "°";
  };
  EXPECT_THAT(figure.marked_label, HasSubstr("tilt polar " + whole(angles.tilt_polar)));
  EXPECT_THAT(figure.marked_label, HasSubstr("axial " + whole(angles.axial)));
  EXPECT_THAT(figure.marked_label, HasSubstr("mean score -1.25 mm"));
  EXPECT_THAT(figure.marked_label, HasSubstr("P(fit) 0.75"));
}

TEST(OrientationScoreMap, ScoresOfAnotherGridOrAMarkOutsideItAreRefused) {
  const auto grid = estimation::OrientationGrid::tiltGrid(30.0, 90.0);
  const auto other = estimation::OrientationGrid::tiltGrid(30.0, 45.0);
  EXPECT_THAT([&] { (void)orientationScoreMap(grid, scoresFor(other), 0, "t"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("orientations")));
  EXPECT_THAT([&] { (void)orientationScoreMap(grid, scoresFor(grid), grid.size(), "t"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("marked orientation")));
  EXPECT_THAT([&] { (void)orientationScoreMap(grid, scoresFor(grid), -1, "t"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("marked orientation")));
}

TEST(OrientationScoreMap, IsWrittenAsAPng) {
  const auto grid = estimation::OrientationGrid::tiltGrid(30.0, 90.0);
  const std::string path = ::testing::TempDir() + "orientation_score_map_test.png";
  writeOrientationScoreMap(grid, scoresFor(grid), 3, "Orientation scores", path);
  const figures::testing::PngImage image = figures::testing::readPng(path);
  EXPECT_EQ(image.width, 1000);
  EXPECT_EQ(image.height, 1000);
  EXPECT_GT(figures::testing::distinctColours(image), 20);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace tactex::cli
