// The score map: a readable PNG of the requested size whose maps carry the colour ramp, and
// bad input rejected with the field named.
#include "tactex/figures/score_map.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "apps/png_probe.hpp"

namespace tactex::figures {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Latitude rings every 30 degrees, as OrientationGrid::tiltGrid lays them out.
ScoreMapFigure ringFigure() {
  std::vector<double> polar;
  std::vector<double> azimuth;
  for (int ring = 0; ring <= 6; ++ring) {
    const double p = 30.0 * ring;
    const int count = std::max(1, static_cast<int>(std::lround(12 * std::sin(p * M_PI / 180))));
    for (int k = 0; k < count; ++k) {
      polar.push_back(p);
      azimuth.push_back(360.0 * k / count);
    }
  }
  ScoreMapFigure figure;
  figure.title = "test score map";
  const auto n = static_cast<Eigen::Index>(polar.size());
  figure.tilt_polar_deg = Eigen::Map<Eigen::VectorXd>(polar.data(), n);
  figure.tilt_azimuth_deg = Eigen::Map<Eigen::VectorXd>(azimuth.data(), n);
  TiltMapPanel mean{"mean", "mean score (mm)", Eigen::VectorXd::LinSpaced(n, -3.0, 1.0)};
  TiltMapPanel spread{"spread", "standard deviation (mm)", Eigen::VectorXd::LinSpaced(n, 0.1, 0.4)};
  figure.panels = {mean, spread};
  figure.marked_tilt = static_cast<int>(n) - 1;
  figure.marked_label = "best orientation";
  return figure;
}

std::string tempPng(const std::string& name) {
  return ::testing::TempDir() + "/" + name + ".png";
}

TEST(ScoreMapTest, WritesAPngOfTheRequestedSizeWithColouredMaps) {
  const std::string path = tempPng("score_map");
  writeScoreMap(ringFigure(), path, {900, 800});
  const testing::PngImage image = testing::readPng(path);
  EXPECT_EQ(image.width, 900);
  EXPECT_EQ(image.height, 800);
  // Each map (left two thirds of its half of the page) shows the ramp: many colours, little
  // white.
  const testing::Region top_map{0.15, 0.7, 0.15, 0.4};
  const testing::Region bottom_map{0.15, 0.7, 0.6, 0.85};
  EXPECT_GT(testing::distinctColours(image, top_map), 20);
  EXPECT_GT(testing::distinctColours(image, bottom_map), 20);
  EXPECT_GT(testing::nonWhiteFraction(image, top_map), 0.9);
  EXPECT_GT(testing::nonWhiteFraction(image, bottom_map), 0.9);
  std::remove(path.c_str());
}

TEST(ScoreMapTest, OneTiltFillsTheWholeMap) {
  ScoreMapFigure figure;
  figure.title = "one tilt";
  figure.tilt_polar_deg = Eigen::VectorXd::Constant(1, 90.0);
  figure.tilt_azimuth_deg = Eigen::VectorXd::Constant(1, -45.0);
  figure.panels = {{"", "score (mm)", Eigen::VectorXd::Constant(1, 2.0)}};
  const std::string path = tempPng("score_map_one");
  writeScoreMap(figure, path, {600, 400});
  const testing::PngImage image = testing::readPng(path);
  EXPECT_EQ(image.width, 600);
  EXPECT_EQ(image.height, 400);
  EXPECT_GT(testing::nonWhiteFraction(image, {0.2, 0.6, 0.3, 0.6}), 0.95);
  std::remove(path.c_str());
}

TEST(ScoreMapTest, BadInputNamesTheProblem) {
  const std::string path = tempPng("score_map_bad");
  const auto rejects = [&](ScoreMapFigure figure, const std::string& what) {
    EXPECT_THAT([&] { writeScoreMap(figure, path); },
                ThrowsMessage<std::invalid_argument>(HasSubstr(what)))
        << what;
  };
  ScoreMapFigure empty = ringFigure();
  empty.tilt_polar_deg.resize(0);
  rejects(empty, "tilt_polar_deg is empty");
  ScoreMapFigure azimuths = ringFigure();
  azimuths.tilt_azimuth_deg.conservativeResize(3);
  rejects(azimuths, "tilt_azimuth_deg has 3 entries");
  ScoreMapFigure values = ringFigure();
  values.panels[1].values.conservativeResize(5);
  rejects(values, "panels[1].values has 5 entries");
  ScoreMapFigure polar = ringFigure();
  polar.tilt_polar_deg[2] = 190.0;
  rejects(polar, "tilt_polar_deg[2]");
  ScoreMapFigure nan = ringFigure();
  nan.panels[0].values[4] = NAN;
  rejects(nan, "panels[0].values[4]");
  ScoreMapFigure mark = ringFigure();
  mark.marked_tilt = 1000;
  rejects(mark, "marked_tilt is 1000");
  ScoreMapFigure no_panels = ringFigure();
  no_panels.panels.clear();
  rejects(no_panels, "no panels");
  EXPECT_THAT([&] { writeScoreMap(ringFigure(), "/nonexistent-dir/score_map.png"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("/nonexistent-dir/score_map.png")));
  EXPECT_THAT(
      [&] {
        writeScoreMap(ringFigure(), path, {100, 800});
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("size.width_px is 100")));
}

}  // namespace
}  // namespace tactex::figures
