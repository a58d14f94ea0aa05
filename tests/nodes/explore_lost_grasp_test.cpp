// An object pressed out of the hand mid-roll (what Simbody did to object 0 held 15 mm below
// the grasp line: both maps empty, the grip servo closed to its innermost setpoint) fails
// ExploreSection with "lost grasp" at once, instead of rolling empty rollers to the end and
// reporting a section whose odometry integrated the collapsed lever.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "forwarding_grasper.hpp"
#include "mission_fixture.hpp"
#include "tactex/executive/factory.hpp"
#include "tactex/nodes/register_insertion_nodes.hpp"

namespace tactex {
namespace {

// Passes commands through; from `drop_after` steps on, reports what a hand that has lost its
// object reads: the fingers where the grip servo's innermost setpoint takes them and no
// contact on either roller.
class ObjectLeavesAfter final : public test::ForwardingGrasper {
 public:
  ObjectLeavesAfter(robot::RollerGrasper& inner, int drop_after)
      : ForwardingGrasper(inner), drop_after_(drop_after) {}
  [[nodiscard]] int steps() const { return steps_; }

 private:
  void rewrite(robot::SensorFrame& reading) override {
    if (++steps_ <= drop_after_) return;
    const robot::GripperModel& m = inner().model();
    const double innermost = m.roller_radius + 1e-3 - m.finger_offset;  // a 1 mm lever
    reading.joints[robot::kLeftFinger] = innermost;
    reading.joints[robot::kRightFinger] = innermost;
    for (robot::TactileMap& map : reading.tactile)
      map.resize(map.depth.rows(), map.depth.cols());
  }
  int drop_after_;
  int steps_ = 0;
};

TEST(ExploreLostGrasp, AnObjectLeavingMidRollFailsExploreSectionAtOnce) {
  test::KinematicMission mission;
  constexpr int kDropAfter = 50;  // 0.5 s into a roll of about 3 s
  ObjectLeavesAfter leaving(mission.world.grasper(), kDropAfter);
  robot::ObservedGrasper grasper(leaving, mission.sensing);
  mission.context.grasper = &grasper;
  bt::Factory factory;
  nodes::registerInsertionNodes(factory, mission.context);
  bt::Tree tree = factory.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\"><ExploreSection points=\"{points}\" "
      "reason=\"{reason}\"/></BehaviorTree></root>");
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(0)), bt::NodeStatus::kFailure);
  const std::string reason =
      tree.rootBlackboard()->get<std::string>("reason").value_or("(no reason written)");
  EXPECT_NE(reason.find("lost grasp"), std::string::npos) << reason;
  // Within a few readings of the drop, not at the end of the roll.
  EXPECT_LE(leaving.steps(), kDropAfter + 10) << reason;
}

// Counts the failures the nodes report to the mission log, per node.
struct FailureCount final : nodes::MissionListener {
  void failed(const std::string& node, const std::string& /*reason*/) override {
    if (node == "GraspHeld") ++grasp_held;
  }
  int grasp_held = 0;
};

// GraspHeld holds while the object is in the hand; once it has left, the shipped trees' retry
// loop (each attempt starting with GraspHeld) fails every attempt at once, without moving, and
// the log says so once.
TEST(ExploreLostGrasp, GraspHeldFailsEveryFurtherStepWithoutMotionOnceTheObjectIsGone) {
  test::KinematicMission mission;
  auto failures = std::make_shared<FailureCount>();
  mission.context.log.add(failures);
  ObjectLeavesAfter leaving(mission.world.grasper(), 1);
  robot::ObservedGrasper grasper(leaving, mission.sensing);
  mission.context.grasper = &grasper;
  bt::Factory factory;
  nodes::registerInsertionNodes(factory, mission.context);
  const std::string loop =
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\"><RetryUntilSuccessful num_attempts=\"10\">"
      "<Sequence><GraspHeld reason=\"{reason}\"/><ExploreSection points=\"{points}\" "
      "reason=\"{reason}\"/></Sequence></RetryUntilSuccessful></BehaviorTree></root>";

  bt::Tree held = factory.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\"><GraspHeld reason=\"{reason}\"/>"
      "</BehaviorTree></root>");
  EXPECT_EQ(held.tickWhileRunning(std::chrono::milliseconds(0)), bt::NodeStatus::kSuccess);

  (void)grasper.step(mission.context.control_period);  // the first reading is the object's
  (void)grasper.step(mission.context.control_period);  // from the second, the hand is empty
  const int steps_before = leaving.steps();
  bt::Tree tree = factory.createTreeFromText(loop);
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(0)), bt::NodeStatus::kFailure);
  EXPECT_EQ(leaving.steps(), steps_before) << "the empty hand was moved";
  const std::string reason =
      tree.rootBlackboard()->get<std::string>("reason").value_or("(no reason written)");
  EXPECT_NE(reason.find("lost grasp"), std::string::npos) << reason;
  EXPECT_EQ(failures->grasp_held, 1) << "ten failed attempts, one log line";
}

}  // namespace
}  // namespace tactex
