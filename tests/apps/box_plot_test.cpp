// Box plots: the five numbers and outliers by their definitions, a readable PNG, and bad input
// rejected with the group named.
#include "tactex/figures/box_plot.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "apps/png_probe.hpp"

namespace tactex::figures {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// 1..9 and 100, shuffled: quartiles at sorted positions 2.25, 4.5 and 6.75; the upper fence
// 7.75 + 1.5 * 4.5 = 14.5 leaves 100 out.
TEST(BoxStatisticsTest, QuartilesWhiskersAndOutliers) {
  const BoxStatistics box = boxStatistics({7, 100, 3, 1, 9, 5, 2, 8, 4, 6});
  EXPECT_EQ(box.count, 10);
  EXPECT_DOUBLE_EQ(box.lower_quartile, 3.25);
  EXPECT_DOUBLE_EQ(box.median, 5.5);
  EXPECT_DOUBLE_EQ(box.upper_quartile, 7.75);
  EXPECT_DOUBLE_EQ(box.lower_whisker, 1.0);
  EXPECT_DOUBLE_EQ(box.upper_whisker, 9.0);
  EXPECT_THAT(box.outliers, ElementsAre(100.0));
}

TEST(BoxStatisticsTest, OneValueIsItsOwnBox) {
  const BoxStatistics box = boxStatistics({4.0});
  EXPECT_EQ(box.lower_whisker, 4.0);
  EXPECT_EQ(box.median, 4.0);
  EXPECT_EQ(box.upper_whisker, 4.0);
  EXPECT_TRUE(box.outliers.empty());
}

BoxPlotFigure policies() {
  BoxPlotFigure figure;
  figure.title = "test boxes";
  figure.group_label = "policy";
  figure.value_label = "exploration steps";
  figure.groups = {{"greedy", {12, 15, 14, 13, 30, 16, 11}},
                   {"random", {20, 25, 22, 28, 24, 21, 26, 23}},
                   {"paper", {8, 9, 10, 9, 8, 11, 9, 2}}};
  return figure;
}

TEST(BoxPlotTest, WritesAPngWithOneColouredBoxPerGroup) {
  const std::string path = ::testing::TempDir() + "/box_plot.png";
  writeBoxPlot(policies(), path, {800, 560});
  const testing::PngImage image = testing::readPng(path);
  ASSERT_EQ(image.width, 800);
  ASSERT_EQ(image.height, 560);
  EXPECT_GT(testing::distinctColours(image), 10);
  // Each group's outline colour (the first three series colours) is on the page.
  EXPECT_GT(testing::countNear(image, {0, 114, 178}, 10), 50);
  EXPECT_GT(testing::countNear(image, {230, 159, 0}, 10), 50);
  EXPECT_GT(testing::countNear(image, {0, 158, 115}, 10), 50);
  std::remove(path.c_str());
}

TEST(BoxPlotTest, BadInputNamesTheProblem) {
  const std::string path = ::testing::TempDir() + "/box_plot_bad.png";
  BoxPlotFigure none = policies();
  none.groups.clear();
  EXPECT_THAT([&] { writeBoxPlot(none, path); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("no groups")));
  BoxPlotFigure empty = policies();
  empty.groups[1].values.clear();
  EXPECT_THAT(
      [&] { writeBoxPlot(empty, path); },
      ThrowsMessage<std::invalid_argument>(HasSubstr("groups[1] ('random').values: no values")));
  BoxPlotFigure nan = policies();
  nan.groups[2].values[3] = NAN;
  EXPECT_THAT([&] { writeBoxPlot(nan, path); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("('paper').values[3] is nan")));
  EXPECT_THAT([&] { writeBoxPlot(policies(), "/nonexistent-dir/box.png"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("/nonexistent-dir/box.png")));
}

}  // namespace
}  // namespace tactex::figures
