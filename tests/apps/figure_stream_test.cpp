// How the figures use PLplot: quiet on the terminal, repeatable in one process and from
// several threads, and leaving the caller's current PLplot stream current.
#include <gtest/gtest.h>
#include <plplot.h>

#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "apps/png_probe.hpp"
#include "tactex/figures/box_plot.hpp"
#include "tactex/figures/line_plot.hpp"

namespace tactex::figures {
namespace {

LinePlotFigure smallLinePlot(int index) {
  LinePlotFigure figure;
  figure.title = "figure " + std::to_string(index);
  figure.x_label = "x (1)";
  figure.y_label = "y (1)";
  figure.series = {{"rising", {0.0, 1.0, 2.0}, {0.0, 1.0, 4.0 + index}}};
  return figure;
}

TEST(FigureStreamTest, ManyFiguresInOneProcessPrintNothing) {
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  std::vector<std::string> paths;
  paths.reserve(25);
  for (int i = 0; i < 25; ++i) {
    paths.push_back(::testing::TempDir() + "/stream_" + std::to_string(i) + ".png");
    writeLinePlot(smallLinePlot(i), paths.back(), {400, 300});
  }
  const std::string out = ::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(out, "");
  EXPECT_EQ(err, "");
  for (const std::string& path : paths) {
    const testing::PngImage image = testing::readPng(path);
    EXPECT_EQ(image.width, 400);
    EXPECT_EQ(image.height, 300);
    EXPECT_GT(testing::distinctColours(image), 5) << path;
    std::remove(path.c_str());
  }
}

TEST(FigureStreamTest, TheCallersCurrentStreamStaysCurrent) {
  PLINT own = -1;
  plmkstrm(&own);
  ASSERT_GT(own, 0);
  const std::string path = ::testing::TempDir() + "/stream_own.png";
  writeLinePlot(smallLinePlot(0), path, {400, 300});
  PLINT current = -1;
  plgstrm(&current);
  EXPECT_EQ(current, own);
  plend1();  // the caller's stream, never initialized: freed without output
  std::remove(path.c_str());
}

TEST(FigureStreamTest, ThreadsTakeTurns) {
  std::vector<std::string> paths;
  paths.reserve(4);
  for (int i = 0; i < 4; ++i)
    paths.push_back(::testing::TempDir() + "/thread_" + std::to_string(i) + ".png");
  std::vector<std::thread> threads;
  threads.reserve(4);
  for (int i = 0; i < 4; ++i) {
    threads.emplace_back([&, i] {
      if (i % 2 == 0) {
        writeLinePlot(smallLinePlot(i), paths[static_cast<std::size_t>(i)], {400, 300});
      } else {
        BoxPlotFigure figure;
        figure.title = "boxes";
        figure.groups = {{"a", {1.0, 2.0, 3.0}}, {"b", {2.0, 5.0, 4.0}}};
        writeBoxPlot(figure, paths[static_cast<std::size_t>(i)], {400, 300});
      }
    });
  }
  for (std::thread& thread : threads)
    thread.join();
  for (const std::string& path : paths) {
    const testing::PngImage image = testing::readPng(path);
    EXPECT_EQ(image.width, 400);
    EXPECT_GT(testing::distinctColours(image), 5) << path;
    std::remove(path.c_str());
  }
}

}  // namespace
}  // namespace tactex::figures
