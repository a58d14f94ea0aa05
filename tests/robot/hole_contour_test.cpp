// The hole contour: validation of what the robot is given, interpolation, and the text file.
#include "tactex/robot/hole_contour.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>

namespace tactex::robot {
namespace {

constexpr double kPi = 3.141592653589793;

std::string errorOf(const std::string& text) {
  try {
    (void)parseHoleText(text, "hole.txt");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

std::string uniformSamples(int count, double radius) {
  std::string text;
  for (int k = 0; k < count; ++k) {
    text += std::to_string(2 * kPi * k / count) + " " + std::to_string(radius) + "\n";
  }
  return text;
}

TEST(HoleContourTest, InterpolatesLinearlyAndWrapsAroundTheTurn) {
  // An ellipse-like contour sampled at 16 angles: between samples the radius is linear.
  Eigen::VectorXd radius(16);
  for (int k = 0; k < 16; ++k)
    radius[k] = 0.02 + 0.001 * k;
  const HoleContour hole = HoleContour::fromUniformRadii(radius);
  const double step = 2 * kPi / 16;
  EXPECT_NEAR(hole.radiusAt(2.5 * step), 0.0225, 1e-12);
  // Past the last sample the contour closes back to the first one.
  EXPECT_NEAR(hole.radiusAt(15.5 * step), 0.5 * (0.035 + 0.020), 1e-12);
  EXPECT_NEAR(hole.radiusAt(-0.5 * step), 0.5 * (0.035 + 0.020), 1e-12);
  EXPECT_NEAR(hole.radiusAt(2.5 * step + 4 * kPi), 0.0225, 1e-12);
  const Eigen::VectorXd resampled = hole.resampleUniform(32);
  EXPECT_NEAR(resampled[5], hole.radiusAt(2.5 * step), 1e-12);
}

TEST(HoleContourTest, ParsesTheDocumentedFormat) {
  const std::string text =
      "tactex-hole 1  # a circle\nclearance 0.001\n" + uniformSamples(20, 0.0125);
  const HoleContour hole = parseHoleText(text, "hole.txt");
  EXPECT_EQ(hole.size(), 20);
  EXPECT_DOUBLE_EQ(hole.clearance(), 0.001);
  EXPECT_NEAR(hole.radiusAt(1.0), 0.0125, 1e-12);
}

TEST(HoleContourTest, RoundTripsThroughAFile) {
  Eigen::VectorXd radius(360);
  for (int k = 0; k < 360; ++k)
    radius[k] = 0.02 + 0.005 * std::cos(2 * kPi * k / 180.0);
  const HoleContour hole = HoleContour::fromUniformRadii(radius, 0.001);
  const std::string path = ::testing::TempDir() + "/tactex_hole_round_trip.txt";
  writeHoleFile(path, hole);
  const HoleContour read = readHoleFile(path);
  ASSERT_EQ(read.size(), hole.size());
  for (int k = 0; k < hole.size(); ++k) {
    EXPECT_DOUBLE_EQ(read.theta()[k], hole.theta()[k]);
    EXPECT_DOUBLE_EQ(read.radius()[k], hole.radius()[k]);
  }
  EXPECT_DOUBLE_EQ(read.clearance(), 0.001);
  std::remove(path.c_str());
}

TEST(HoleContourTest, ErrorsNameTheLineAndWhatWasExpected) {
  EXPECT_NE(errorOf("hole 2\n").find("hole.txt:1: expected the header 'tactex-hole 1'"),
            std::string::npos);
  EXPECT_NE(errorOf("tactex-hole 1\n0.0 abc\n").find("hole.txt:2: expected a sample"),
            std::string::npos);
  EXPECT_NE(errorOf("").find("empty"), std::string::npos);
}

TEST(HoleContourTest, RefusesTooFewSamples) {
  EXPECT_NE(errorOf("tactex-hole 1\n" + uniformSamples(15, 0.01)).find("at least 16"),
            std::string::npos);
}

TEST(HoleContourTest, RefusesNonPositiveAndNonFiniteRadii) {
  std::string text = "tactex-hole 1\n" + uniformSamples(16, 0.01);
  EXPECT_NE(errorOf(text + "6.2 -0.01\n").find("sample 17 has radius"), std::string::npos);
  EXPECT_NE(errorOf(text + "6.2 nan\n").find("not finite"), std::string::npos);
}

TEST(HoleContourTest, RefusesAContourThatIsNotStarShaped) {
  // Angles that go back: two radii for one direction.
  std::string text = "tactex-hole 1\n" + uniformSamples(16, 0.01) + "1.0 0.01\n";
  EXPECT_NE(errorOf(text).find("star-shaped"), std::string::npos);
}

TEST(HoleContourTest, RefusesAContourThatDoesNotClose) {
  // Sixteen samples crowded into half a turn leave the other half open.
  std::string text = "tactex-hole 1\n";
  for (int k = 0; k < 16; ++k)
    text += std::to_string(0.2 * k) + " 0.01\n";
  EXPECT_NE(errorOf(text).find("does not close"), std::string::npos);
}

TEST(HoleContourTest, MissingFileIsNamed) {
  try {
    (void)readHoleFile("/nonexistent/dir/hole.txt");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/hole.txt"), std::string::npos);
  }
}

}  // namespace
}  // namespace tactex::robot
