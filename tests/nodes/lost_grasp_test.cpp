// A hand whose fingers have closed to nothing (the object has left it) is the robot's state,
// not the tree author's mistake: PlanReorientation fails with a reason instead of throwing
// out of the tree, while a bad half_separation written in the XML still throws.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "forwarding_grasper.hpp"
#include "mission_fixture.hpp"
#include "tactex/executive/errors.hpp"
#include "tactex/executive/factory.hpp"
#include "tactex/nodes/mission_values.hpp"
#include "tactex/nodes/register_insertion_nodes.hpp"

namespace tactex {
namespace {

// Passes commands through and reports both fingers fully closed, whatever the world does.
class ClosedFingerReadings final : public test::ForwardingGrasper {
 public:
  explicit ClosedFingerReadings(robot::RollerGrasper& inner) : ForwardingGrasper(inner) {
    rewriteLatest();
  }

 private:
  void rewrite(robot::SensorFrame& reading) override {
    reading.joints[robot::kLeftFinger] = inner().model().limits.finger_min;
    reading.joints[robot::kRightFinger] = inner().model().limits.finger_min;
  }
};

// The fixture's mission with the nodes driving the closed-finger readings instead.
struct EmptyHandMission {
  EmptyHandMission() : closed(mission.world.grasper()), grasper(closed, mission.sensing) {
    mission.context.grasper = &grasper;
  }
  test::KinematicMission mission;
  ClosedFingerReadings closed;
  robot::ObservedGrasper grasper;
};

bt::Tree planTree(bt::Factory& factory, const std::string& extra_attributes) {
  bt::Tree tree = factory.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\"><PlanReorientation target=\"{target}\" "
      "plan=\"{plan}\" reason=\"{reason}\" " +
      extra_attributes + "/></BehaviorTree></root>");
  auto target = std::make_shared<nodes::OrientationTarget>();
  target->purpose = nodes::OrientationTarget::Purpose::kExplore;
  tree.rootBlackboard()->set("target", bt::toValue(nodes::TargetHandle(target)));
  return tree;
}

TEST(LostGrasp, ClosedFingersFailPlanReorientationWithTheReason) {
  EmptyHandMission empty;
  const robot::GripperModel& model = empty.grasper.model();
  // The lever the fingers imply: finger_offset - roller_radius + finger_min, below zero.
  ASSERT_LT(model.finger_offset - model.roller_radius + model.limits.finger_min, 0.0);
  bt::Factory factory;
  nodes::registerInsertionNodes(factory, empty.mission.context);
  bt::Tree tree = planTree(factory, "");
  EXPECT_EQ(tree.tickWhileRunning(), bt::NodeStatus::kFailure);
  const std::string reason =
      tree.rootBlackboard()->get<std::string>("reason").value_or("(no reason written)");
  EXPECT_NE(reason.find("lost grasp"), std::string::npos) << reason;
}

TEST(LostGrasp, ANegativeLeverWrittenInTheTreeIsTheAuthorsMistake) {
  EmptyHandMission empty;
  bt::Factory factory;
  nodes::registerInsertionNodes(factory, empty.mission.context);
  bt::Tree tree = planTree(factory, "half_separation=\"-0.01\"");
  try {
    tree.tickWhileRunning();
    ADD_FAILURE() << "a negative half_separation in the XML was accepted";
  } catch (const bt::RuntimeError& error) {
    EXPECT_NE(std::string(error.what()).find("'half_separation' = -0.01"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace tactex
