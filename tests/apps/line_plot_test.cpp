// Line plots: a readable PNG with each series in its colour, and bad input rejected with the
// series named.
#include "tactex/figures/line_plot.hpp"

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

LinePlotFigure successRates() {
  LinePlotFigure figure;
  figure.title = "test lines";
  figure.x_label = "depth noise σ (mm)";
  figure.y_label = "success rate";
  figure.series = {{"paper", {0.0, 0.1, 0.2, 0.4}, {1.0, 0.95, 0.9, 0.7}},
                   {"random", {0.0, 0.1, 0.2, 0.4}, {0.6, 0.55, 0.5, 0.3}}};
  figure.y_range = std::array<double, 2>{0.0, 1.0};
  return figure;
}

TEST(LinePlotTest, WritesAPngWithEverySeriesInItsColour) {
  const std::string path = ::testing::TempDir() + "/line_plot.png";
  writeLinePlot(successRates(), path, {900, 600});
  const testing::PngImage image = testing::readPng(path);
  ASSERT_EQ(image.width, 900);
  ASSERT_EQ(image.height, 600);
  EXPECT_GT(testing::countNear(image, {0, 114, 178}, 10), 200);
  EXPECT_GT(testing::countNear(image, {230, 159, 0}, 10), 200);
  EXPECT_GT(testing::nonWhiteFraction(image, {0.1, 0.7, 0.1, 0.85}), 0.01);
  std::remove(path.c_str());
}

TEST(LinePlotTest, BadInputNamesTheProblem) {
  const std::string path = ::testing::TempDir() + "/line_plot_bad.png";
  const auto rejects = [&](const LinePlotFigure& figure, const std::string& what) {
    EXPECT_THAT([&] { writeLinePlot(figure, path); },
                ThrowsMessage<std::invalid_argument>(HasSubstr(what)))
        << what;
  };
  LinePlotFigure none = successRates();
  none.series.clear();
  rejects(none, "no series");
  LinePlotFigure mismatched = successRates();
  mismatched.series[1].y.pop_back();
  rejects(mismatched, "series[1] ('random') has 4 x values but 3 y values");
  LinePlotFigure empty = successRates();
  empty.series[0].x.clear();
  empty.series[0].y.clear();
  rejects(empty, "series[0] ('paper') has no points");
  LinePlotFigure nan = successRates();
  nan.series[0].y[2] = INFINITY;
  rejects(nan, "series[0] ('paper').y[2] is inf");
  LinePlotFigure inverted = successRates();
  inverted.y_range = std::array<double, 2>{1.0, 0.0};
  rejects(inverted, "y_range is [1.000000, 0.000000]");
  EXPECT_THAT([&] { writeLinePlot(successRates(), "/nonexistent-dir/line.png"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("/nonexistent-dir/line.png")));
}

}  // namespace
}  // namespace tactex::figures
