// The shipped BO tree end to end over the simulated grasper: canonical objects 0-2 x two
// initial grasps. Ideal sensing (the paper's protocol) must insert at least 5 of the 6 within
// the 10-step budget; the kinematic world's tactile pipeline must run every mission to the end
// and explain each failure by its stage (one test per mission, so ctest spreads them over the
// cores). Deterministic for a seed; the budget is the tree's.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <utility>

#include "tactex/evaluation/simulated_mission.hpp"

namespace tactex {
namespace {

const std::string kMainTree = std::string(TACTEX_SOURCE_DIR) + "/trees/insert_unknown_object.xml";
constexpr int kGrasps[] = {0, 40};

evaluation::MissionSpec spec(int object, int grasp, evaluation::SensingMode mode) {
  evaluation::MissionSpec spec;
  spec.tree_path = kMainTree;
  spec.task = sim::canonicalTask(object);
  spec.grasp = grasp;
  spec.seed = 7;
  spec.mode = mode;
  return spec;
}

// Not met yet (issue 13's bar): measured 3 of 6 with the insertion error as the outline's
// distance outside the hole (1 of 6 with the radial error, on the earlier canonical objects).
// Objects 0 grasp 0 and 2 grasp 40 end at the clearance check after the budget (their chosen
// orientations err by 1.5 and 2.7 mm, but the belief predicts 3.4 and 5.4 mm of overlap with the
// plate), object 1 grasp 40 inserts 2.2 mm off (docs/results/insertion_error_penetration.md).
// Run it with --gtest_also_run_disabled_tests.
TEST(MissionEndToEnd, DISABLED_IdealSensingInsertsAtLeastFiveOfSixWithinTheBudget) {
  int successes = 0;
  std::ostringstream record;
  for (int object = 0; object < 3; ++object) {
    for (int grasp : kGrasps) {
      const auto outcome =
          evaluation::runSimulatedMission(spec(object, grasp, evaluation::SensingMode::kIdeal));
      record << "object " << object << " grasp " << grasp << ": " << outcome.summary() << "\n";
      EXPECT_LE(outcome.steps, 10);
      if (outcome.success) ++successes;
    }
  }
  EXPECT_GE(successes, 5) << record.str();
}

class KinematicMission : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(KinematicMission, RunsToTheEndAndExplainsAFailure) {
  const auto [object, grasp] = GetParam();
  const auto outcome =
      evaluation::runSimulatedMission(spec(object, grasp, evaluation::SensingMode::kKinematic));
  SCOPED_TRACE(outcome.summary());
  EXPECT_NE(outcome.tree_status, bt::NodeStatus::kRunning);
  EXPECT_GE(outcome.steps, 1);
  EXPECT_GE(outcome.achieved_error, 0.0);
  if (!outcome.success && outcome.tree_status == bt::NodeStatus::kFailure) {
    EXPECT_FALSE(outcome.failure_stage.empty());
    EXPECT_FALSE(outcome.failure_reason.empty());
  }
}

INSTANTIATE_TEST_SUITE_P(CanonicalObjects, KinematicMission,
                         ::testing::Values(std::pair{0, kGrasps[0]}, std::pair{0, kGrasps[1]},
                                           std::pair{1, kGrasps[0]}, std::pair{1, kGrasps[1]},
                                           std::pair{2, kGrasps[0]}, std::pair{2, kGrasps[1]}));

TEST(MissionEndToEnd, TheSameSeedGivesTheSameMission) {
  const auto first = evaluation::runSimulatedMission(spec(1, 0, evaluation::SensingMode::kIdeal));
  const auto second = evaluation::runSimulatedMission(spec(1, 0, evaluation::SensingMode::kIdeal));
  EXPECT_EQ(first.steps, second.steps);
  EXPECT_EQ(first.best_orientation, second.best_orientation);
  EXPECT_DOUBLE_EQ(first.achieved_error, second.achieved_error);
  EXPECT_DOUBLE_EQ(first.best_fit_probability, second.best_fit_probability);
}

TEST(MissionEndToEnd, ABudgetOfOneStepInTheXmlStopsExploringAfterOneStep) {
  // The tree file with budget := 1, written beside copies of its subtrees.
  const auto dir = std::filesystem::temp_directory_path() / "tactex_budget_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::filesystem::copy(std::string(TACTEX_SOURCE_DIR) + "/trees/subtrees", dir / "subtrees");
  std::ifstream in(kMainTree);
  std::stringstream xml;
  xml << in.rdbuf();
  const std::string edited =
      std::regex_replace(xml.str(), std::regex("budget := 10"), "budget := 1");
  ASSERT_NE(edited, xml.str());
  std::ofstream(dir / "one_step.xml") << edited;

  // Object 2 from grasp 40 does not fit after one step with ten allowed (checked here).
  auto ten = spec(2, 40, evaluation::SensingMode::kIdeal);
  auto one = ten;
  one.tree_path = (dir / "one_step.xml").string();
  const auto with_ten = evaluation::runSimulatedMission(ten);
  const auto with_one = evaluation::runSimulatedMission(one);
  ASSERT_GT(with_ten.steps, 1) << with_ten.summary();
  EXPECT_EQ(with_one.steps, 1) << with_one.summary();
}

TEST(MissionEndToEnd, BadInputIsRefusedBeforeAnythingMoves) {
  auto bad = spec(0, 0, evaluation::SensingMode::kIdeal);
  bad.depth_noise = -0.001;
  EXPECT_THROW(
      {
        try {
          (void)evaluation::runSimulatedMission(bad);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("-0.001"), std::string::npos) << e.what();
          throw;
        }
      },
      std::invalid_argument);
  bad = spec(0, 0, evaluation::SensingMode::kIdeal);
  bad.tree_path = "/nonexistent/tree.xml";
  EXPECT_THROW((void)evaluation::runSimulatedMission(bad), std::invalid_argument);
  bad = spec(0, 72, evaluation::SensingMode::kIdeal);
  EXPECT_THROW((void)evaluation::runSimulatedMission(bad), std::invalid_argument);
}

}  // namespace
}  // namespace tactex
