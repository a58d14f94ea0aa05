// The Simbody mission's first exploration step keeps the object: the default `tactex run`
// (canonical object 0, grasp 0, seed 1) grasps and rolls one section as the shipped tree's
// first step does, through runSimulatedMission's own wiring, and the reconstruction must then
// agree with the truth. An object pressed out of the grasp mid-roll (what a centroid held
// 15 mm below the grasp line did) leaves the odometry integrating a collapsing lever: the
// estimate turned 710 degrees against less than half a true turn. About 10 s.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "tactex/evaluation/simulated_mission.hpp"
#include "tactex/nodes/mission_context.hpp"

namespace tactex {
namespace {

// Collects what the first step's sensing reported.
class FirstSection final : public nodes::MissionListener {
 public:
  void explored(int /*step*/, const robot::SensedSection& section) override {
    sensed = section.sensed();
    reason = section.reason;
  }
  bool sensed = false;
  std::string reason;
};

TEST(SimbodyFirstRoll, TheDefaultMissionKeepsObjectZeroThroughItsFirstRoll) {
  const std::filesystem::path tree =
      std::filesystem::temp_directory_path() / "tactex_simbody_first_roll.xml";
  {
    std::ofstream out(tree);
    out << R"(<root BTCPP_format="4" main_tree_to_execute="FirstRoll">
  <BehaviorTree ID="FirstRoll">
    <Sequence>
      <Grasp/>
      <ExploreSection points="{points}"/>
    </Sequence>
  </BehaviorTree>
</root>)";
  }
  evaluation::MissionSpec spec;
  spec.tree_path = tree.string();
  spec.task = sim::canonicalTask(0);
  spec.grasp = 0;
  spec.seed = 1;
  spec.mode = evaluation::SensingMode::kDynamic;
  const auto section = std::make_shared<FirstSection>();
  spec.listeners = {section};
  // The sensing's object frame is its own; what must hold is that it stays fixed to the true
  // object while the object rolls.
  Eigen::Isometry3d estimated_from_true_at_start = Eigen::Isometry3d::Identity();
  spec.prepare = [&](bt::Factory& /*factory*/, const evaluation::MissionTruth& truth,
                     nodes::MissionLog& /*log*/) {
    estimated_from_true_at_start = truth.estimatedFromTrue();
  };
  const evaluation::MissionOutcome outcome = evaluation::runSimulatedMission(spec);
  std::filesystem::remove(tree);
  SCOPED_TRACE(outcome.summary() + "; " + section->reason);

  ASSERT_EQ(outcome.tree_status, bt::NodeStatus::kSuccess);
  ASSERT_TRUE(section->sensed);
  // How far the estimate turned away from the truth over the roll: with the object held a few
  // degrees (loop closures correct the drift); a dropped object leaves the estimate turned
  // hundreds of degrees past it.
  const Eigen::Matrix3d drift =
      estimated_from_true_at_start.rotation().transpose() * outcome.estimated_from_true.rotation();
  const double rotation_error = Eigen::AngleAxisd(drift).angle() * 180.0 / M_PI;
  std::printf("first roll: %s; estimate %.1f deg from the truth\n", section->reason.c_str(),
              rotation_error);
  EXPECT_LT(rotation_error, 15.0);
}

}  // namespace
}  // namespace tactex
