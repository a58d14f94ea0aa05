// Paper-mode missions: the stopping rule, determinism, and the settings they refuse.
#include "tactex/evaluation/paper_mode_mission.hpp"

#include <gtest/gtest.h>

namespace tactex::evaluation {
namespace {

PaperModeTask& canonicalTaskZero() {
  static PaperModeTask task(sim::canonicalTask(0));
  return task;
}

PaperModeSettings shortMission() {
  PaperModeSettings settings;
  settings.budget = 4;
  settings.points_per_section = 100;
  settings.samples = 32;
  return settings;
}

// A mission stops at the first step whose best orientation truly fits, and only there.
TEST(PaperModeMission, StopsExactlyWhenTheBestOrientationTrulyFits) {
  std::mt19937_64 rng(11);
  const PaperModeSettings settings = shortMission();
  const PaperModeResult result = canonicalTaskZero().run(initialGrasps().at(20), settings, rng);
  ASSERT_EQ(static_cast<int>(result.history.size()), result.steps);
  for (int k = 0; k + 1 < result.steps; ++k) {
    EXPECT_GE(result.history[k].best_true_error, settings.success_error) << "step " << k + 1;
    EXPECT_GE(result.history[k].next.orientation_index, 0) << "step " << k + 1;
  }
  const PaperModeStep& last = result.history.back();
  EXPECT_EQ(result.success, last.best_true_error < settings.success_error);
  if (!result.success) {
    EXPECT_EQ(result.steps, settings.budget);
  }
  // Every step adds its section's points to the belief.
  EXPECT_EQ(last.points, result.steps * settings.points_per_section);
}

// With the object frame known, as in the paper, UCB finds a truly fitting orientation of the
// first evaluation task within the paper's budget from grasps spread over the sphere, each
// step sensing one 5 mm section.
TEST(PaperModeMission, UcbInsertsTheFirstEvaluationTaskWithinTheBudget) {
  PaperModeSettings settings;
  settings.points_per_section = 100;
  const std::vector<ExploredSection> grasps = initialGrasps();
  for (const int grasp : {0, 30, 60}) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(grasp));
    const PaperModeResult result = canonicalTaskZero().run(grasps.at(grasp), settings, rng);
    EXPECT_TRUE(result.success) << "grasp " << grasp;
    EXPECT_LT(result.history.back().best_true_error, settings.success_error) << "grasp " << grasp;
  }
}

TEST(PaperModeMission, IsDeterministicGivenTheSeed) {
  const PaperModeSettings settings = shortMission();
  std::mt19937_64 first_rng(5);
  std::mt19937_64 second_rng(5);
  const PaperModeResult first = canonicalTaskZero().run(initialGrasps().at(3), settings, first_rng);
  const PaperModeResult second =
      canonicalTaskZero().run(initialGrasps().at(3), settings, second_rng);
  ASSERT_EQ(first.steps, second.steps);
  for (int k = 0; k < first.steps; ++k) {
    EXPECT_EQ(first.history[k].best_orientation, second.history[k].best_orientation);
    EXPECT_EQ(first.history[k].best_true_error, second.history[k].best_true_error);
  }
}

// Two tasks on one shared model run the same mission as a task with a model of its own.
TEST(PaperModeMission, TasksOnASharedModelRunTheSameMissions) {
  const sim::InsertionTask insertion = sim::canonicalTask(0);
  const auto model = paperModeScorerModel(insertion);
  PaperModeTask first(insertion, model);
  PaperModeTask second(insertion, model);
  EXPECT_EQ(first.model(), second.model());
  const PaperModeSettings settings = shortMission();
  std::mt19937_64 own_rng(5);
  std::mt19937_64 first_rng(5);
  std::mt19937_64 second_rng(5);
  const PaperModeResult own = canonicalTaskZero().run(initialGrasps().at(3), settings, own_rng);
  const PaperModeResult a = first.run(initialGrasps().at(3), settings, first_rng);
  const PaperModeResult b = second.run(initialGrasps().at(3), settings, second_rng);
  ASSERT_EQ(a.steps, own.steps);
  ASSERT_EQ(b.steps, own.steps);
  for (int k = 0; k < own.steps; ++k) {
    EXPECT_EQ(a.history[k].best_orientation, own.history[k].best_orientation);
    EXPECT_EQ(a.history[k].best_true_error, own.history[k].best_true_error);
    EXPECT_EQ(b.history[k].best_true_error, own.history[k].best_true_error);
  }
}

TEST(PaperModeMission, RefusesAModelOfAnotherHole) {
  const auto other =
      paperModeScorerModel(sim::canonicalTask(1), estimation::OrientationGrid::tiltGrid(30, 30));
  EXPECT_THROW(PaperModeTask(sim::canonicalTask(0), other), std::invalid_argument);
  EXPECT_THROW(PaperModeTask(sim::canonicalTask(0), nullptr), std::invalid_argument);
}

TEST(PaperModeMission, RefusesUnusableSettings) {
  std::mt19937_64 rng(1);
  PaperModeSettings settings;
  settings.budget = 0;
  EXPECT_THROW((void)canonicalTaskZero().run(initialGrasps().front(), settings, rng),
               std::invalid_argument);
  settings = PaperModeSettings{};
  settings.points_per_section = 3;
  EXPECT_THROW((void)canonicalTaskZero().run(initialGrasps().front(), settings, rng),
               std::invalid_argument);
  settings = PaperModeSettings{};
  settings.band_half_width = 0.0;
  EXPECT_THROW((void)canonicalTaskZero().run(initialGrasps().front(), settings, rng),
               std::invalid_argument);
  settings = PaperModeSettings{};
  settings.acquisition.lambda = std::nan("");
  EXPECT_THROW((void)canonicalTaskZero().run(initialGrasps().front(), settings, rng),
               std::invalid_argument);
}

TEST(PaperModeMission, OffersThePapersSeventyTwoInitialGraspsThroughTheCentre) {
  const std::vector<ExploredSection> grasps = initialGrasps();
  ASSERT_EQ(grasps.size(), 72U);
  for (const ExploredSection& grasp : grasps) {
    EXPECT_EQ(grasp.height, 0.0);
    EXPECT_NEAR(grasp.orientation.norm(), 1.0, 1e-12);
  }
}

}  // namespace
}  // namespace tactex::evaluation
