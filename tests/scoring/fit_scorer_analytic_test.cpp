// Fit scores on shapes whose answer is known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "scoring/test_shapes.hpp"
#include "tactex/estimation/scoring/fit_scorer.hpp"

namespace tactex::estimation {
namespace {

using testing::boxRadius;
using testing::cylinderRadius;
using testing::exactSamples;

std::shared_ptr<const DirectionGrid> beliefGrid() {
  static const auto grid = std::make_shared<const DirectionGrid>(DirectionGrid::latLong(64, 32));
  return grid;
}

// tiltGrid puts the upright tilt first and the upside-down one last.
bool isUpright(const OrientationGrid& grid, int orientation) {
  const int t = grid.tiltOf(orientation);
  return t == 0 || t == grid.tiltCount() - 1;
}

// A success error of 0 scores against the hole itself (the paper's eq. 3), so these closed forms
// are the clearance's; the default grows the hole by the tolerance first (fit_scorer.hpp).
ScoringOptions againstTheHoleItself() {
  ScoringOptions options;
  options.success_error = 0.0;
  return options;
}

TEST(FitScorerAnalytic, UprightCylinderInCircularHoleScoresTheClearance) {
  const double radius = 0.015;
  const double half_height = 0.02;
  const double clearance = 0.001;
  const auto samples = exactSamples(
      beliefGrid(),
      [&](const Eigen::Vector3d& d) { return cylinderRadius(radius, half_height, d); }, 8);
  FitScorer scorer(robot::HoleContour::circle(radius + clearance), beliefGrid(),
                   OrientationGrid::tiltGrid(), againstTheHoleItself());
  const OrientationScores scores = scorer.scoreOrientations(samples);
  const OrientationGrid& grid = scorer.orientations();
  ASSERT_EQ(scores.size(), grid.size());
  double best_tilted = -1.0;
  for (int o = 0; o < grid.size(); ++o) {
    EXPECT_EQ(scores.stddev[o], 0.0) << "zero-variance belief, orientation " << o;
    if (isUpright(grid, o)) {
      // Vertices on the mantle sit exactly at R; float arithmetic on metres: ~1e-8 m.
      EXPECT_NEAR(scores.mean[o], clearance, 1e-7) << "orientation " << o;
      EXPECT_EQ(scores.fit_probability[o], 1.0);
    } else {
      best_tilted = std::max(best_tilted, scores.mean[o]);
    }
  }
  // Tilting a cylinder taller than wide by 9 degrees widens its outline by about
  // H sin 9 - R (1 - cos 9) = 2.9 mm, so it no longer clears the hole.
  EXPECT_LT(best_tilted, clearance - 0.0025);

  // Every slab of the upright cylinder has mantle vertices at R: each section scores c too.
  const SectionScores sections = scorer.scoreSections(samples, grid.index(0, 7));
  ASSERT_EQ(sections.size(), 8);  // 40 mm tall in 5 mm slabs
  EXPECT_NEAR(sections.first_slab_bottom, -half_height, 1e-12);
  for (int k = 0; k < sections.size(); ++k) {
    EXPECT_NEAR(sections.mean[k], clearance, 1e-9) << "slab " << k;
    EXPECT_EQ(sections.stddev[k], 0.0);
    EXPECT_NEAR(sections.height[k], -half_height + (k + 0.5) * 0.005, 1e-12);
  }
}

TEST(FitScorerAnalytic, BoxFitsItsRectangularHoleOnlyInItsOrientationFamily) {
  const Eigen::Vector3d half(0.010, 0.005, 0.024);
  const double clearance = 0.0002;
  const int n = 720;
  Eigen::VectorXd hole_radius(n);
  for (int k = 0; k < n; ++k) {
    const double theta = 2.0 * M_PI * k / n;
    hole_radius[k] = boxRadius(Eigen::Vector3d(half.x() + clearance, half.y() + clearance, 1.0),
                               Eigen::Vector3d(std::cos(theta), std::sin(theta), 0.0));
  }
  const auto samples = exactSamples(
      beliefGrid(), [&](const Eigen::Vector3d& d) { return boxRadius(half, d); }, 4);
  FitScorer scorer(robot::HoleContour::fromUniformRadii(hole_radius), beliefGrid(),
                   OrientationGrid::tiltGrid(), againstTheHoleItself());
  const OrientationScores scores = scorer.scoreOrientations(samples);
  const OrientationGrid& grid = scorer.orientations();
  const int half_turn = grid.axialCount() / 2;
  int fitting = 0;
  for (int o = 0; o < grid.size(); ++o) {
    const bool family = isUpright(grid, o) && grid.axialOf(o) % half_turn == 0;
    if (family) {
      // Long sides 0.2 mm from the hole; 1 degree bins cost at most 0.2 mm * tan(1/2 deg).
      EXPECT_GT(scores.mean[o], 0.1e-3) << "orientation " << o;
    } else {
      // The nearest neighbours (5 degrees about z) push a corner 0.38 mm past the short side.
      EXPECT_LT(scores.mean[o], -0.2e-3) << "orientation " << o;
    }
    fitting += scores.mean[o] > 0.0 ? 1 : 0;
  }
  EXPECT_EQ(fitting, 4);  // upright or upside down, turned by 0 or 180 degrees
}

TEST(FitScorerAnalytic, ScoresFallMonotonicallyWhenTheObjectGrows) {
  std::mt19937_64 rng(7);
  const testing::SmoothStarShape shape(0.018, 0.25, 8, rng);
  FitScorer scorer(robot::HoleContour::circle(0.02), beliefGrid(),
                   OrientationGrid::tiltGrid(18.0, 10.0));
  std::vector<OrientationScores> by_scale;
  const std::vector<double> scales = {0.8, 0.9, 1.0, 1.1, 1.25};
  double smallest_radius = 1.0;
  for (double scale : scales) {
    const auto samples = exactSamples(
        beliefGrid(), [&](const Eigen::Vector3d& d) { return scale * shape(d); }, 3);
    smallest_radius = std::min(smallest_radius, samples.radius.minCoeff());
    by_scale.push_back(scorer.scoreOrientations(samples));
  }
  for (std::size_t k = 1; k < scales.size(); ++k) {
    // The outline scales with the object; where the minimum sits it is at least about the
    // smallest radius, so the score drops by at least that times the scale step.
    const double drop = 0.5 * (scales[k] - scales[k - 1]) * smallest_radius / scales[0];
    for (int o = 0; o < by_scale[k].size(); ++o) {
      EXPECT_LT(by_scale[k].mean[o], by_scale[k - 1].mean[o] - drop) << "orientation " << o;
    }
  }
}

TEST(FitScorerAnalytic, SectionMinimumEqualsTheOrientationScore) {
  std::mt19937_64 rng(11);
  const testing::SmoothStarShape shape(0.017, 0.3, 8, rng);
  const auto samples = testing::perturbedSamples(beliefGrid(), shape, 0.05, 8, rng);
  FitScorer scorer(robot::HoleContour::circle(0.019), beliefGrid(),
                   OrientationGrid::tiltGrid(30.0, 15.0));
  const OrientationScores scores = scorer.scoreOrientations(samples);
  const OrientationGrid& grid = scorer.orientations();
  for (int o = 0; o < grid.size(); o += 13) {
    const SectionScores sections = scorer.scoreSections(samples, o);
    for (int s = 0; s < samples.sampleCount(); ++s) {
      // Float outlines against double clipped sections: agreement to micrometres.
      EXPECT_NEAR(sections.per_sample.col(s).minCoeff(), scores.per_sample(o, s), 2e-6)
          << "orientation " << o << " sample " << s;
    }
  }
}

}  // namespace
}  // namespace tactex::estimation
