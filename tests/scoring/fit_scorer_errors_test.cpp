// Bad input reaching the scorer: clear errors, and a failed pass leaves the last result alone.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "scoring/test_shapes.hpp"
#include "tactex/estimation/scoring/fit_scorer.hpp"

namespace tactex::estimation {
namespace {

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

bool mentions(const std::string& message, const std::string& part) {
  return message.find(part) != std::string::npos;
}

std::string circleHoleText(int samples, double radius) {
  std::string text = "tactex-hole 1\nclearance 0.001\n";
  for (int k = 0; k < samples; ++k) {
    text += std::to_string(2.0 * M_PI * k / samples) + " " + std::to_string(radius) + "\n";
  }
  return text;
}

TEST(FitScorerErrors, InvalidHoleFilesNameTheFileLineAndProblem) {
  // A good file first, so the failures below are about what was broken.
  const robot::HoleContour good = robot::parseHoleText(circleHoleText(32, 0.02), "good.hole");
  EXPECT_EQ(good.size(), 32);

  const std::string too_few =
      errorOf([] { robot::parseHoleText(circleHoleText(8, 0.02), "few.hole"); });
  EXPECT_TRUE(mentions(too_few, "few.hole")) << too_few;
  EXPECT_TRUE(mentions(too_few, "16")) << too_few;

  std::string negative = circleHoleText(32, 0.02);
  negative.replace(negative.rfind("0.020000"), 8, "-0.02000");
  const std::string bad_radius = errorOf([&] { robot::parseHoleText(negative, "neg.hole"); });
  EXPECT_TRUE(mentions(bad_radius, "neg.hole")) << bad_radius;
  EXPECT_TRUE(mentions(bad_radius, "> 0")) << bad_radius;

  const std::string garbage =
      errorOf([] { robot::parseHoleText("tactex-hole 1\n0.0 0.02\nhello world\n", "junk.hole"); });
  EXPECT_TRUE(mentions(garbage, "junk.hole:3")) << garbage;

  const std::string header = errorOf([] { robot::parseHoleText("not-a-hole\n", "head.hole"); });
  EXPECT_TRUE(mentions(header, "head.hole:1")) << header;

  const std::string missing = errorOf([] { robot::readHoleFile("/nonexistent/dir/none.hole"); });
  EXPECT_TRUE(mentions(missing, "/nonexistent/dir/none.hole")) << missing;
}

TEST(FitScorerErrors, EmptyOrBrokenBeliefsAreRejectedAndLeaveTheLastResult) {
  auto grid = std::make_shared<const DirectionGrid>(DirectionGrid::latLong(16, 8));
  FitScorer scorer(robot::HoleContour::circle(0.02), grid, OrientationGrid::tiltGrid(30.0, 30.0));
  SurfaceSamples good = testing::exactSamples(
      grid, [](const Eigen::Vector3d&) { return 0.015; }, 2);
  OrientationScores scores;
  scorer.scoreOrientations(good, scores);
  const Eigen::VectorXd before = scores.mean;
  // A sphere of 15 mm in a 20 mm hole grown by the 2 mm tolerance.
  EXPECT_NEAR(before.maxCoeff(), 0.007, 5e-4);

  SurfaceSamples empty;
  empty.grid = grid;
  empty.radius.resize(grid->size(), 0);
  const std::string e = errorOf([&] { scorer.scoreOrientations(empty, scores); });
  EXPECT_TRUE(mentions(e, "empty")) << e;

  SurfaceSamples no_grid = good;
  no_grid.grid.reset();
  EXPECT_TRUE(
      mentions(errorOf([&] { scorer.scoreOrientations(no_grid, scores); }), "no direction grid"));

  SurfaceSamples other_grid = good;
  other_grid.grid = std::make_shared<const DirectionGrid>(DirectionGrid::latLong(8, 4));
  other_grid.radius.resize(other_grid.grid->size(), 2);
  other_grid.radius.setConstant(0.01);
  EXPECT_TRUE(mentions(errorOf([&] { scorer.scoreOrientations(other_grid, scores); }),
                       "not the scorer's grid"));

  SurfaceSamples nan = good;
  nan.radius(5, 1) = std::numeric_limits<double>::quiet_NaN();
  const std::string n = errorOf([&] { scorer.scoreOrientations(nan, scores); });
  EXPECT_TRUE(mentions(n, "direction 5 of sample 1")) << n;

  SurfaceSamples negative = good;
  negative.radius(0, 0) = -0.01;
  EXPECT_TRUE(mentions(errorOf([&] { (void)scorer.scoreSections(negative, 0); }), "> 0"));

  EXPECT_EQ(scores.mean, before);  // every failed pass left the last result as it was
  EXPECT_THROW((void)scorer.scoreSections(good, scorer.orientations().size()), std::out_of_range);
}

TEST(FitScorerErrors, InconsistentOptionsAreRejected) {
  auto grid = std::make_shared<const DirectionGrid>(DirectionGrid::latLong(16, 8));
  const auto hole = robot::HoleContour::circle(0.02);
  ScoringOptions bins;
  bins.theta_bins = 100;  // 72 axial rotations need a multiple of 72
  EXPECT_TRUE(mentions(errorOf([&] { FitScorer(hole, grid, OrientationGrid::tiltGrid(), bins); }),
                       "whole number per axial rotation"));
  ScoringOptions width;
  width.slab_width = 0.0;
  EXPECT_TRUE(mentions(errorOf([&] { FitScorer(hole, grid, OrientationGrid::tiltGrid(), width); }),
                       "slab width"));
  EXPECT_THROW(FitScorer(hole, nullptr, OrientationGrid::tiltGrid()), std::invalid_argument);
  EXPECT_THROW(OrientationGrid::tiltGrid(7.0, 5.0), std::invalid_argument);
  EXPECT_THROW(OrientationGrid::fromTilts({Eigen::Matrix3d::Identity() * 2.0}, 4),
               std::invalid_argument);
}

}  // namespace
}  // namespace tactex::estimation
