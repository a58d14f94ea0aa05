// Halting a running ExploreSection or Insert stops the rollers and the hand within one
// control period: the reading after the next period shows no further motion beyond the
// encoder noise.
#include <gtest/gtest.h>

#include "mission_fixture.hpp"
#include "tactex/executive/factory.hpp"
#include "tactex/nodes/mission_values.hpp"
#include "tactex/nodes/register_insertion_nodes.hpp"

namespace tactex {
namespace {

// Encoder noise is 1e-4 per reading; a difference of two readings stays within 6 sigma
// sqrt(2) with overwhelming probability. Rolling at 2 rad/s for one 10 ms period moves 0.02.
constexpr double kJointStill = 6.0 * 1.5e-4;

bt::Tree runningTree(bt::Factory& factory, const std::string& body, int ticks) {
  bt::Tree tree = factory.createTreeFromText("<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">" +
                                             body + "</BehaviorTree></root>");
  for (int i = 0; i < ticks; ++i) {
    EXPECT_EQ(tree.tickExactlyOnce(), bt::NodeStatus::kRunning) << "tick " << i;
  }
  return tree;
}

TEST(MissionHalting, AHaltedExplorationStopsTheRollersWithinOnePeriod) {
  test::KinematicMission mission;
  bt::Factory factory;
  nodes::registerInsertionNodes(factory, mission.context);
  bt::Tree tree = runningTree(factory, "<ExploreSection points=\"{points}\"/>", 20);
  const robot::JointVector before = mission.grasper.latest().joints;
  const robot::JointVector moving = mission.grasper.step(0.01).joints;
  ASSERT_GT(std::abs(moving[robot::kLeftRoll] - before[robot::kLeftRoll]), 0.01)
      << "the rollers were not turning before the halt";
  tree.haltTree();
  const robot::JointVector halted = mission.grasper.latest().joints;
  const robot::JointVector after = mission.grasper.step(0.01).joints;
  EXPECT_LT(std::abs(after[robot::kLeftRoll] - halted[robot::kLeftRoll]), kJointStill);
  EXPECT_LT(std::abs(after[robot::kRightRoll] - halted[robot::kRightRoll]), kJointStill);
}

TEST(MissionHalting, AHaltedInsertStopsTheHandWithinOnePeriod) {
  test::KinematicMission mission;
  bt::Factory factory;
  nodes::registerInsertionNodes(factory, mission.context);
  // An approach path 5 cm straight up from where the hand is.
  auto approach = std::make_shared<nodes::PlannedApproach>();
  Eigen::Isometry3d start = robot::GripperModel::handFrame(mission.grasper.latest().flange_pose,
                                                           mission.grasper.latest().joints);
  Eigen::Isometry3d goal = start;
  goal.translation().z() += 0.05;
  approach->path.waypoints = {start, goal};
  approach->required_descent = 0.01;
  bt::Tree tree = factory.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\"><Insert approach=\"{approach}\"/>"
      "</BehaviorTree></root>");
  tree.rootBlackboard()->set("approach", bt::toValue(nodes::ApproachHandle(approach)));
  for (int i = 0; i < 30; ++i)
    ASSERT_EQ(tree.tickExactlyOnce(), bt::NodeStatus::kRunning);
  const double z_before = mission.grasper.latest().flange_pose.translation().z();
  ASSERT_GT(z_before - start.translation().z(), 1e-3) << "the hand was not moving before the halt";
  tree.haltTree();
  const double z_halted = mission.grasper.latest().flange_pose.translation().z();
  const double z_after = mission.grasper.step(0.01).flange_pose.translation().z();
  EXPECT_NEAR(z_after, z_halted, 1e-6);
}

}  // namespace
}  // namespace tactex
