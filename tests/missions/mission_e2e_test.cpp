// The shipped BO tree end to end over the simulated grasper: canonical objects 0-2 x two
// initial grasps. Ideal sensing (the paper's protocol) must insert at least 5 of the 6 within
// the 10-step budget; the kinematic world's tactile pipeline must run every mission to the end
// and explain each failure by its stage (one test per mission, so ctest spreads them over the
// cores). Deterministic for a seed; the budget is the tree's.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <utility>

#include "tactex/evaluation/mission_diagnosis.hpp"
#include "tactex/evaluation/simulated_mission.hpp"
#include "tactex/robot/insertion_tolerance.hpp"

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

// Issue 13's bar: at least 5 of the 6 inserted within the budget with an insertion error below
// 3 mm. The project judges success at robot::kInsertionTolerance (2 mm, the uniqueness margin
// of its holes; docs/results/ideal_band_and_success.md), a stricter bar that 4 of the 6 meet
// (object 1 grasp 40 and object 2 grasp 40 insert 2.2 and 2.6 mm off); both counts are printed.
TEST(MissionEndToEnd, IdealSensingInsertsAtLeastFiveOfSixWithinTheBudget) {
  constexpr double kIssueBar = 0.003;  // m
  int within_bar = 0;
  int successes = 0;
  std::ostringstream record;
  for (int object = 0; object < 3; ++object) {
    for (int grasp : kGrasps) {
      const auto outcome =
          evaluation::runSimulatedMission(spec(object, grasp, evaluation::SensingMode::kIdeal));
      record << "object " << object << " grasp " << grasp << ": " << outcome.summary() << "\n";
      EXPECT_LE(outcome.steps, 10);
      const bool inserted = outcome.tree_status == bt::NodeStatus::kSuccess;
      if (inserted && outcome.achieved_error >= 0.0 && outcome.achieved_error < kIssueBar) {
        ++within_bar;
      }
      if (outcome.success) ++successes;
    }
  }
  std::cout << record.str() << within_bar << " of 6 below 3 mm, " << successes
            << " of 6 below the project's " << robot::kInsertionTolerance * 1e3 << " mm\n";
  EXPECT_GE(within_bar, 5) << record.str();
}

class KinematicMission : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(KinematicMission, RunsToTheEndAndExplainsAFailure) {
  const auto [object, grasp] = GetParam();
  const evaluation::MissionSpec mission = spec(object, grasp, evaluation::SensingMode::kKinematic);
  const auto outcome = evaluation::runSimulatedMission(mission);
  const evaluation::MissionDiagnosis diagnosis =
      evaluation::diagnoseMission(outcome, mission.task.mesh, mission.success_error);
  std::cout << outcome.summary() << "\nlost in "
            << (diagnosis.stage.empty() ? "-" : diagnosis.stage) << ": " << diagnosis.explanation
            << "\n";
  SCOPED_TRACE(outcome.summary());
  EXPECT_NE(outcome.tree_status, bt::NodeStatus::kRunning);
  EXPECT_GE(outcome.steps, 1);
  EXPECT_GE(outcome.achieved_error, 0.0);
  if (!outcome.success && outcome.tree_status == bt::NodeStatus::kFailure) {
    EXPECT_FALSE(outcome.failure_stage.empty());
    EXPECT_FALSE(outcome.failure_reason.empty());
  }
  // Every failure is explained by the stage where it was lost, with its numbers.
  if (!outcome.success) {
    EXPECT_FALSE(diagnosis.stage.empty());
    EXPECT_NE(diagnosis.explanation.find(" mm"), std::string::npos) << diagnosis.explanation;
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
