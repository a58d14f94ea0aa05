// The task picture: a readable PNG with the silhouette and the hole outline in their colours,
// drawn at equal scale, and bad input rejected with the field named.
#include "tactex/figures/task_picture.hpp"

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

constexpr testing::Rgb kSilhouetteColour = {150, 160, 185};
constexpr testing::Rgb kHoleColour = {210, 30, 30};

// A flat square plate 20 mm wide in the hole plane and a round hole of 15 mm radius.
TaskPictureFigure plateFigure() {
  TaskPictureFigure figure;
  figure.title = "test plate";
  figure.vertices_m.resize(3, 4);
  figure.vertices_m << -0.01, 0.01, 0.01, -0.01, -0.01, -0.01, 0.01, 0.01, 0, 0, 0, 0;
  figure.faces.resize(3, 2);
  figure.faces << 0, 0, 1, 2, 2, 3;
  constexpr int kPoints = 90;
  figure.hole_outline_m.resize(2, kPoints);
  for (int k = 0; k < kPoints; ++k) {
    const double theta = 2.0 * M_PI * k / kPoints;
    figure.hole_outline_m.col(k) = 0.015 * Eigen::Vector2d(std::cos(theta), std::sin(theta));
  }
  return figure;
}

TEST(TaskPictureTest, DrawsTheSilhouetteSquareAndTheHoleInRed) {
  const std::string path = ::testing::TempDir() + "/task_picture.png";
  writeTaskPicture(plateFigure(), path, {700, 640});
  const testing::PngImage image = testing::readPng(path);
  ASSERT_EQ(image.width, 700);
  ASSERT_EQ(image.height, 640);
  EXPECT_GT(testing::countNear(image, kHoleColour, 40), 500);
  // The plate's pixels: a square, since both axes share one scale (to within the edge
  // antialiasing, a pixel on each side).
  int x_min = image.width;
  int x_max = -1;
  int y_min = image.height;
  int y_max = -1;
  long plate = 0;
  const testing::Region above_legend{0.0, 1.0, 0.0, 0.85};
  testing::forEachPixel(image, above_legend, [&](int x, int y, const testing::Rgb& c) {
    if (c != kSilhouetteColour) return;
    ++plate;
    x_min = std::min(x_min, x);
    x_max = std::max(x_max, x);
    y_min = std::min(y_min, y);
    y_max = std::max(y_max, y);
  });
  ASSERT_GT(plate, 1000);
  EXPECT_NEAR(x_max - x_min, y_max - y_min, 2);
  std::remove(path.c_str());
}

TEST(TaskPictureTest, BadInputNamesTheProblem) {
  const std::string path = ::testing::TempDir() + "/task_picture_bad.png";
  const auto rejects = [&](const TaskPictureFigure& figure, const std::string& what) {
    EXPECT_THAT([&] { writeTaskPicture(figure, path); },
                ThrowsMessage<std::invalid_argument>(HasSubstr(what)))
        << what;
  };
  TaskPictureFigure no_vertices = plateFigure();
  no_vertices.vertices_m.resize(3, 0);
  rejects(no_vertices, "vertices_m is empty");
  TaskPictureFigure no_faces = plateFigure();
  no_faces.faces.resize(3, 0);
  rejects(no_faces, "faces is empty");
  TaskPictureFigure bad_index = plateFigure();
  bad_index.faces(2, 1) = 4;
  rejects(bad_index, "faces(2, 1) is 4");
  TaskPictureFigure short_hole = plateFigure();
  short_hole.hole_outline_m.conservativeResize(2, 2);
  rejects(short_hole, "hole_outline_m has 2 points");
  TaskPictureFigure nan = plateFigure();
  nan.vertices_m(1, 3) = NAN;
  rejects(nan, "vertices_m column 3");
  EXPECT_THAT([&] { writeTaskPicture(plateFigure(), ::testing::TempDir()); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("cannot write")));
}

}  // namespace
}  // namespace tactex::figures
