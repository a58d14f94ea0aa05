// The fast pass (outlines built once per tilt, axial rotations as cyclic shifts, mirrored
// twins, samples in groups of vectors, pruned terms) against outlines built from scratch for
// every rotation with the exact double-precision contourer, on a non-circular hole so that
// the shift pruning has work to do.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "scoring/test_shapes.hpp"
#include "tactex/estimation/scoring/fit_scorer.hpp"
#include "tactex/estimation/scoring/section_contour.hpp"

namespace tactex::estimation {
namespace {

constexpr int kBins = 360;
// Float outlines against double ones on ~2 cm radii: rounding is well below a micrometre.
constexpr double kFloatAgreement = 2e-6;  // m

std::shared_ptr<const DirectionGrid> grid() {
  static const auto g = std::make_shared<const DirectionGrid>(DirectionGrid::latLong(32, 16));
  return g;
}

robot::HoleContour starHole(std::mt19937_64& rng) {
  const testing::SmoothStarShape shape(0.019, 0.2, 5, rng);
  Eigen::VectorXd radius(kBins);
  for (int k = 0; k < kBins; ++k) {
    const double a = 2.0 * M_PI * k / kBins;
    radius[k] = shape(Eigen::Vector3d(std::cos(a), std::sin(a), 0.0));
  }
  return robot::HoleContour::fromUniformRadii(radius);
}

SurfaceSamples beliefSamples(int count, std::mt19937_64& rng) {
  const testing::SmoothStarShape shape(0.016, 0.3, 8, rng);
  return testing::perturbedSamples(grid(), shape, 0.08, count, rng);
}

ScoringOptions options() {
  ScoringOptions o;
  o.theta_bins = kBins;
  return o;
}

TEST(FitScorerShift, ShiftedOutlinesMatchRotationByRotationOutlines) {
  std::mt19937_64 rng(5);
  // 70 samples: a full group of 64 lanes and a partial one of 6.
  const SurfaceSamples samples = beliefSamples(70, rng);
  FitScorer scorer(starHole(rng), grid(), OrientationGrid::tiltGrid(30.0, 5.0), options());
  const OrientationScores fast = scorer.scoreOrientations(samples);
  const OrientationGrid& orientations = scorer.orientations();
  ASSERT_EQ(orientations.axialCount(), 72);

  const SectionContourer contourer(grid(), kBins);
  Eigen::Matrix3Xd points;
  Eigen::VectorXd outline;
  const std::vector<int> checked_samples = {0, 5, 17, 31, 48, 63, 64, 69};
  int compared = 0;
  double lowest = 1.0, highest = -1.0;
  for (int o = 0; o < orientations.size(); o += 7) {
    const Eigen::Matrix3d rotation = orientations.rotation(o);
    for (const int s : checked_samples) {
      contourer.surfacePoints(rotation, samples.radius.col(s), points);
      contourer.outline(points, outline);
      const double exact = (scorer.model().acceptanceRadii() - outline).minCoeff();
      EXPECT_NEAR(fast.per_sample(o, s), exact, kFloatAgreement)
          << "orientation " << o << " (tilt " << orientations.tiltOf(o) << ", axial "
          << orientations.axialOf(o) << ") sample " << s;
      lowest = std::min(lowest, exact);
      highest = std::max(highest, exact);
      ++compared;
    }
  }
  EXPECT_GT(compared, 1000);
  // The problem is not degenerate: some orientations fit, many interfere.
  EXPECT_GT(highest, 0.0);
  EXPECT_LT(lowest, -0.003);
}

TEST(FitScorerShift, StatisticsFollowThePerSampleScores) {
  std::mt19937_64 rng(9);
  const SurfaceSamples samples = beliefSamples(70, rng);
  ScoringOptions o = options();
  o.success_error = 0.002;
  FitScorer scorer(starHole(rng), grid(), OrientationGrid::tiltGrid(45.0, 10.0), o);
  const OrientationScores scores = scorer.scoreOrientations(samples);
  int partly_fitting = 0;
  for (int k = 0; k < scores.size(); ++k) {
    // Plain two-pass formulas in double, sample by sample.
    const Eigen::Index n = scores.per_sample.cols();
    double mean = 0.0, fits = 0.0;
    for (Eigen::Index s = 0; s < n; ++s) {
      mean += scores.per_sample(k, s);
      fits += scores.per_sample(k, s) > 0.0 ? 1.0 : 0.0;  // against the grown hole
    }
    mean /= static_cast<double>(n);
    fits /= static_cast<double>(n);
    double squares = 0.0;
    for (Eigen::Index s = 0; s < n; ++s)
      squares += (scores.per_sample(k, s) - mean) * (scores.per_sample(k, s) - mean);
    const double stddev = std::sqrt(squares / static_cast<double>(n - 1));
    EXPECT_NEAR(scores.mean[k], mean, 1e-12) << "orientation " << k;
    EXPECT_NEAR(scores.stddev[k], stddev, 1e-12) << "orientation " << k;
    EXPECT_DOUBLE_EQ(scores.fit_probability[k], fits) << "orientation " << k;
    partly_fitting += fits > 0.0 && fits < 1.0;
  }
  EXPECT_GT(partly_fitting, 0) << "no orientation where only some samples fit";
}

// The pruning bounds depend on all samples of a pass, the lane layout on their count; the
// scores must not: any subset scores as it does inside the larger pass.
TEST(FitScorerShift, ScoresDoNotDependOnTheOtherSamplesInThePass) {
  std::mt19937_64 rng(13);
  const SurfaceSamples all = beliefSamples(70, rng);
  FitScorer scorer(starHole(rng), grid(), OrientationGrid::tiltGrid(30.0, 10.0), options());
  const OrientationScores full = scorer.scoreOrientations(all);
  for (const int count : {1, 17, 40, 64}) {
    SurfaceSamples part;
    part.grid = all.grid;
    part.radius = all.radius.rightCols(count);
    const OrientationScores scores = scorer.scoreOrientations(part);
    ASSERT_EQ(scores.per_sample.cols(), count);
    const Eigen::MatrixXf expected = full.per_sample.rightCols(count);
    Eigen::Index worst_o = 0, worst_s = 0;
    const float worst = (scores.per_sample - expected).cwiseAbs().maxCoeff(&worst_o, &worst_s);
    if (worst > 1e-7F) {
      const SectionContourer contourer(grid(), kBins);
      Eigen::Matrix3Xd points;
      Eigen::VectorXd outline;
      contourer.surfacePoints(scorer.orientations().rotation(static_cast<int>(worst_o)),
                              part.radius.col(worst_s), points);
      contourer.outline(points, outline);
      ADD_FAILURE() << count << " samples: orientation " << worst_o << " sample " << worst_s
                    << ": alone " << scores.per_sample(worst_o, worst_s) << ", in the full pass "
                    << expected(worst_o, worst_s) << ", exact "
                    << (scorer.model().acceptanceRadii() - outline).minCoeff();
    }
  }
}

// sectionScores skips pieces by bounds; the scores must equal those of the full contours.
TEST(FitScorerShift, PrunedSectionScoresEqualThoseOfTheFullContours) {
  std::mt19937_64 rng(21);
  const SurfaceSamples samples = beliefSamples(6, rng);
  const robot::HoleContour hole = starHole(rng);
  FitScorer scorer(hole, grid(), OrientationGrid::tiltGrid(30.0, 10.0), options());
  const SectionContourer contourer(grid(), kBins);
  Eigen::Matrix3Xd points;
  Eigen::MatrixXd contours, pruned;
  int slabs_compared = 0;
  for (int o = 0; o < scorer.orientations().size(); o += 11) {
    const Eigen::Matrix3Xd turned = scorer.orientations().rotation(o) * grid()->directions();
    double z0 = 1.0, z1 = -1.0;
    for (int s = 0; s < samples.sampleCount(); ++s) {
      z0 = std::min(z0, (turned.row(2).transpose().cwiseProduct(samples.radius.col(s))).minCoeff());
      z1 = std::max(z1, (turned.row(2).transpose().cwiseProduct(samples.radius.col(s))).maxCoeff());
    }
    const int slabs = static_cast<int>(std::ceil((z1 - z0) / 0.004));
    contourer.sectionScores(turned, samples.radius, z0, 0.004, slabs,
                            scorer.model().acceptanceRadii(), pruned);
    ASSERT_EQ(pruned.rows(), slabs);
    ASSERT_EQ(pruned.cols(), samples.sampleCount());
    for (int s = 0; s < samples.sampleCount(); ++s) {
      points = turned * samples.radius.col(s).asDiagonal();
      contourer.sections(points, z0, 0.004, slabs, contours);
      for (int k = 0; k < slabs; ++k) {
        // Bins from the directions instead of the scaled points may differ within rounding.
        EXPECT_NEAR(pruned(k, s), (scorer.model().acceptanceRadii() - contours.col(k)).minCoeff(),
                    1e-12)
            << "orientation " << o << " sample " << s << " slab " << k;
        ++slabs_compared;
      }
    }
  }
  EXPECT_GT(slabs_compared, 100);
}

}  // namespace
}  // namespace tactex::estimation
