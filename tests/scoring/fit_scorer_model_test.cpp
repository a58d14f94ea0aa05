// One immutable model shared by scorers on several threads: the same scores, bit for bit, as
// one scorer on one thread.
#include "tactex/estimation/scoring/fit_scorer_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include "scoring/test_shapes.hpp"
#include "tactex/estimation/scoring/fit_scorer.hpp"
#include "tactex/robot/polar_region.hpp"

namespace tactex::estimation {
namespace {

constexpr int kThreads = 4;

std::shared_ptr<const FitScorerModel> sharedModel(
    const std::shared_ptr<const DirectionGrid>& grid) {
  return std::make_shared<const FitScorerModel>(robot::HoleContour::circle(0.017), grid,
                                                OrientationGrid::tiltGrid(18.0, 10.0));
}

// Beliefs of different shapes and sample counts, so a scorer's buffers are resized between
// passes (70 samples: one full group of 64 and a partial one).
std::vector<SurfaceSamples> beliefs(const std::shared_ptr<const DirectionGrid>& grid) {
  std::mt19937_64 rng(23);
  std::vector<SurfaceSamples> out;
  for (const int count : {70, 16, 33, 64}) {
    const testing::SmoothStarShape shape(0.015, 0.2, 5, rng);
    out.push_back(testing::perturbedSamples(grid, shape, 0.05, count, rng));
  }
  return out;
}

void expectIdentical(const OrientationScores& a, const OrientationScores& b, int belief) {
  EXPECT_EQ(a.per_sample, b.per_sample) << "belief " << belief;
  EXPECT_EQ(a.mean, b.mean) << "belief " << belief;
  EXPECT_EQ(a.stddev, b.stddev) << "belief " << belief;
  EXPECT_EQ(a.fit_probability, b.fit_probability) << "belief " << belief;
}

TEST(FitScorerModel, FourThreadsOnOneModelScoreBitIdenticallyToOneThread) {
  const auto grid = std::make_shared<const DirectionGrid>(DirectionGrid::latLong(32, 16));
  const std::shared_ptr<const FitScorerModel> model = sharedModel(grid);
  const std::vector<SurfaceSamples> samples = beliefs(grid);
  const int section_orientation = model->orientations().size() / 3;

  // The reference: a scorer with a model of its own, one belief after another.
  FitScorer alone(robot::HoleContour::circle(0.017), grid, OrientationGrid::tiltGrid(18.0, 10.0));
  std::vector<OrientationScores> reference;
  std::vector<SectionScores> reference_sections;
  for (const SurfaceSamples& belief : samples) {
    reference.push_back(alone.scoreOrientations(belief));
    reference_sections.push_back(alone.scoreSections(belief, section_orientation));
  }

  // Each thread scores every belief twice, starting at a different one, through its own
  // scorer on the shared model; results go to slots no other thread writes.
  const int passes = 2 * static_cast<int>(samples.size());
  std::vector<std::vector<OrientationScores>> scored(kThreads,
                                                     std::vector<OrientationScores>(passes));
  std::vector<std::vector<SectionScores>> sectioned(kThreads, std::vector<SectionScores>(passes));
  std::vector<std::thread> workers;
  workers.reserve(kThreads);
  for (int t = 0; t < kThreads; ++t) {
    workers.emplace_back([&, t] {
      FitScorer scorer(model);
      for (int k = 0; k < passes; ++k) {
        const auto& belief = samples[(t + k) % samples.size()];
        scorer.scoreOrientations(belief, scored[t][k]);
        sectioned[t][k] = model->scoreSections(belief, section_orientation);
      }
    });
  }
  for (std::thread& worker : workers)
    worker.join();

  for (int t = 0; t < kThreads; ++t) {
    for (int k = 0; k < passes; ++k) {
      const int b = (t + k) % static_cast<int>(samples.size());
      expectIdentical(scored[t][k], reference[b], b);
      EXPECT_EQ(sectioned[t][k].per_sample, reference_sections[b].per_sample) << "belief " << b;
      EXPECT_EQ(sectioned[t][k].mean, reference_sections[b].mean) << "belief " << b;
      EXPECT_EQ(sectioned[t][k].stddev, reference_sections[b].stddev) << "belief " << b;
    }
  }
  // The beliefs differ, so identical results are not a constant.
  EXPECT_NE(reference[0].mean, reference[1].mean);
}

TEST(FitScorerModel, ScorersShareTheModelTheyWereGiven) {
  const auto grid = std::make_shared<const DirectionGrid>(DirectionGrid::latLong(16, 8));
  const std::shared_ptr<const FitScorerModel> model = sharedModel(grid);
  const FitScorer first(model);
  const FitScorer second(model);
  EXPECT_EQ(&first.model(), model.get());
  EXPECT_EQ(&second.model(), model.get());
  EXPECT_EQ(model->sharedGrid(), grid);
  EXPECT_EQ(first.holeRadii().size(), model->options().theta_bins);
  EXPECT_THROW(FitScorer(std::shared_ptr<const FitScorerModel>()), std::invalid_argument);
}

// The scores are taken against the hole grown by the success error, so a fit is an outline
// that sticks out of the hole by less than that error (sim/insertion_error.hpp). Every grown
// radius lies at the success error from the hole, and a circle simply grows by it.
TEST(FitScorerModel, ScoresAgainstTheHoleGrownByTheSuccessError) {
  const auto grid = std::make_shared<const DirectionGrid>(DirectionGrid::latLong(16, 8));
  ScoringOptions options;
  options.success_error = 0.002;
  const FitScorerModel circle(robot::HoleContour::circle(0.017), grid,
                              OrientationGrid::tiltGrid(18.0, 10.0), options);
  const double sagitta = 0.017 * (1.0 - std::cos(M_PI / 360.0));
  for (Eigen::Index k = 0; k < circle.acceptanceRadii().size(); ++k) {
    EXPECT_NEAR(circle.acceptanceRadii()[k], 0.019, sagitta + 1e-12) << k;
  }
  EXPECT_NEAR(circle.holeRadii()[0], 0.017, 1e-12);

  // A hole with a slot: 10 mm round, a 30 mm slot 3 degrees wide along +x.
  Eigen::VectorXd slot(360);
  for (int k = 0; k < 360; ++k)
    slot[k] = (k <= 1 || k >= 359) ? 0.03 : 0.01;
  const robot::HoleContour hole = robot::HoleContour::fromUniformRadii(slot);
  const FitScorerModel slotted(hole, grid, OrientationGrid::tiltGrid(18.0, 10.0), options);
  const Eigen::VectorXd hole_polygon = hole.resampleUniform(720);
  const Eigen::VectorXd& grown = slotted.acceptanceRadii();
  for (int k = 0; k < grown.size(); ++k) {
    const double angle = 2.0 * M_PI * k / static_cast<double>(grown.size());
    const Eigen::Vector2d edge = grown[k] * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    EXPECT_NEAR(robot::PolarRegion(hole_polygon).distanceTo(edge), 0.002, 1e-9) << k;
  }
  // Beside the slot the grown hole reaches out along it, not 2 mm beyond the round part.
  EXPECT_GT(grown[3], 0.025);
}

}  // namespace
}  // namespace tactex::estimation
