// The fast scorer against the dense brute-force reference on random small problems: scores
// within 0.2 mm (and never above the reference: the exact contour bounds the dense one) and
// the same choices from the acquisition.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "scoring/reference_scorer.hpp"
#include "scoring/test_shapes.hpp"
#include "tactex/estimation/scoring/acquisition.hpp"
#include "tactex/estimation/scoring/fit_scorer.hpp"

namespace tactex::estimation {
namespace {

constexpr double kAgreement = 0.2e-3;  // m, the bound
constexpr double kSpacing = 0.05e-3;   // m, dense lattice spacing of the reference
constexpr int kBins = 72;
constexpr int kAxial = 3;
constexpr int kSamples = 3;

struct Stats {
  Eigen::VectorXd mean, stddev;
};

Stats statistics(const Eigen::MatrixXd& per_sample) {  // rows: items, columns: samples
  Stats s;
  s.mean = per_sample.rowwise().mean();
  s.stddev =
      ((per_sample.colwise() - s.mean).array().square().rowwise().sum() / (per_sample.cols() - 1))
          .sqrt();
  return s;
}

// Second-best gap of the acquisition value the policy ranks by, to tell a real choice from a
// near tie that a 0.2 mm disagreement may flip.
double winnerMargin(const Eigen::VectorXd& value) {
  if (value.size() < 2) return 1.0;
  std::vector<double> v(value.data(), value.data() + value.size());
  std::sort(v.rbegin(), v.rend());
  return v[0] - v[1];
}

class ReferenceAgreement : public ::testing::TestWithParam<int> {};

TEST_P(ReferenceAgreement, FastScorerMatchesDenseReference) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(GetParam()));
  auto grid = std::make_shared<const DirectionGrid>(DirectionGrid::latLong(10, 5));
  const testing::SmoothStarShape shape(0.015, 0.3, 6, rng);
  const SurfaceSamples samples = testing::perturbedSamples(grid, shape, 0.08, kSamples, rng);
  const testing::SmoothStarShape hole_shape(0.018, 0.15, 4, rng);
  Eigen::VectorXd hole_radius(64);
  for (int k = 0; k < 64; ++k) {
    const double a = 2.0 * M_PI * k / 64;
    hole_radius[k] = hole_shape(Eigen::Vector3d(std::cos(a), std::sin(a), 0.0));
  }
  const robot::HoleContour hole = robot::HoleContour::fromUniformRadii(hole_radius);
  std::vector<Eigen::Matrix3d> tilts;
  for (int t = 0; t < 1; ++t) {
    std::normal_distribution<double> normal(0.0, 1.0);
    const Eigen::Matrix3d r = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng))
                                  .normalized()
                                  .toRotationMatrix();
    tilts.push_back(r);
    tilts.push_back(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix() * r);
  }
  ScoringOptions options;
  options.theta_bins = kBins;
  FitScorer scorer(hole, grid, OrientationGrid::fromTilts(tilts, kAxial), options);
  const OrientationGrid& orientations = scorer.orientations();
  ASSERT_EQ(orientations.mirrorTilt(0), 1);  // the twins share one outline in the fast pass
  const OrientationScores fast = scorer.scoreOrientations(samples);

  Eigen::MatrixXd reference_ori(orientations.size(), kSamples);
  std::vector<Eigen::MatrixXd> reference_sections;
  double disagreement = 0.0;  // largest |fast - reference| seen
  for (int o = 0; o < orientations.size(); ++o) {
    const Eigen::Matrix3d rotation = orientations.rotation(o);
    double z_low = 1.0, z_high = -1.0;
    for (int s = 0; s < kSamples; ++s) {
      const Eigen::Matrix3Xd p = rotation * grid->directions() * samples.radius.col(s).asDiagonal();
      z_low = std::min(z_low, p.row(2).minCoeff());
      z_high = std::max(z_high, p.row(2).maxCoeff());
    }
    const int slabs = std::max(1, static_cast<int>(std::ceil((z_high - z_low) / 0.005 - 1e-12)));
    const SectionScores fast_sections = scorer.scoreSections(samples, o);
    ASSERT_EQ(fast_sections.size(), slabs);
    ASSERT_NEAR(fast_sections.first_slab_bottom, z_low, 1e-15);
    Eigen::MatrixXd ref_sections(slabs, kSamples);
    for (int s = 0; s < kSamples; ++s) {
      const testing::ReferenceSampleScores ref =
          testing::referenceScores(*grid, samples.radius.col(s), rotation,
                                   scorer.model().acceptanceRadii(), z_low, 0.005, slabs, kSpacing);
      reference_ori(o, s) = ref.orientation;
      disagreement = std::max(disagreement, std::abs(fast.per_sample(o, s) - ref.orientation));
      EXPECT_LE(fast.per_sample(o, s), ref.orientation + 1e-6) << "optimistic, o " << o;
      EXPECT_GT(fast.per_sample(o, s), ref.orientation - kAgreement) << "o " << o;
      for (int k = 0; k < slabs; ++k) {
        ref_sections(k, s) = ref.sections[k];
        disagreement =
            std::max(disagreement, std::abs(fast_sections.per_sample(k, s) - ref.sections[k]));
        EXPECT_LE(fast_sections.per_sample(k, s), ref.sections[k] + 1e-9) << "o " << o;
        EXPECT_GT(fast_sections.per_sample(k, s), ref.sections[k] - kAgreement) << "o " << o;
      }
    }
    reference_sections.push_back(ref_sections);
  }

  // Same choices, wherever the reference's own winner is clear of what the disagreement seen
  // (on every score, so also on means and, by the triangle inequality, deviations) can move.
  const Stats ref = statistics(reference_ori);
  int decisive = 0;
  for (const AcquisitionSettings& settings :
       {AcquisitionSettings{"ucb", 0.5}, AcquisitionSettings{"ucb", 2.0},
        AcquisitionSettings{"exploit", 0.0}, AcquisitionSettings{"explore", 0.0}}) {
    const double lambda = settings.policy == "ucb" ? settings.lambda : 0.0;
    const bool explore = settings.policy == "explore";
    const Eigen::VectorXd value =
        explore ? ref.stddev : Eigen::VectorXd(ref.mean + lambda * ref.stddev);
    const double bound = 2.0 * disagreement * (explore ? 2.0 : 1.0 + 2.0 * lambda);
    std::mt19937_64 unused(0);
    const int fast_o = chooseOrientation(fast.mean, fast.stddev, settings, unused);
    const int ref_o = chooseOrientation(ref.mean, ref.stddev, settings, unused);
    if (winnerMargin(value) > bound) {
      ++decisive;
      EXPECT_EQ(fast_o, ref_o) << settings.policy << " lambda " << settings.lambda;
    }
    const SectionScores fast_sections = scorer.scoreSections(samples, ref_o);
    const Stats ref_sections = statistics(reference_sections[ref_o]);
    const Eigen::VectorXd section_value =
        explore ? ref_sections.stddev
                : Eigen::VectorXd(-ref_sections.mean + lambda * ref_sections.stddev);
    if (winnerMargin(section_value) > bound) {
      EXPECT_EQ(chooseSection(fast_sections.mean, fast_sections.stddev, settings, unused),
                chooseSection(ref_sections.mean, ref_sections.stddev, settings, unused))
          << settings.policy;
    }
  }
  EXPECT_GE(decisive, 1) << "only near ties: no choice was compared";
}

INSTANTIATE_TEST_SUITE_P(RandomSmallProblems, ReferenceAgreement, ::testing::Values(1, 2, 3));

}  // namespace
}  // namespace tactex::estimation
