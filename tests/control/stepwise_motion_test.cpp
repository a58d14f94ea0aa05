// The surface press and the insertion as state machines: one grasper step per tick, the same
// result as the blocking calls, and halt() stops the rollers and the hand at once.
#include <gtest/gtest.h>

#include <functional>

#include "control/fake_grasper.hpp"
#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/control/insertion_motion.hpp"
#include "tactex/control/surface_press.hpp"
#include "tactex/sim/kinematic_world.hpp"

namespace tactex::control {
namespace {

bool allZero(const robot::JointRates& rates) {
  return rates.wrist == 0.0 && rates.pitch[0] == 0.0 && rates.pitch[1] == 0.0 &&
         rates.roll[0] == 0.0 && rates.roll[1] == 0.0;
}

void expectSameReading(const robot::SensorFrame& a, const robot::SensorFrame& b) {
  EXPECT_EQ(a.time, b.time);
  for (int i = 0; i < robot::kJointCount; ++i)
    EXPECT_EQ(a.joints[i], b.joints[i]) << "joint " << i;
  EXPECT_TRUE(a.flange_pose.matrix() == b.flange_pose.matrix());
}

// After a halt the next reading shows no driven joint and no flange motion. Finger joints are
// left out: they follow the grasp, not a rate command.
void expectStillOnTheNextReading(robot::RollerGrasper& grasper, double period) {
  const robot::SensorFrame before = grasper.latest();
  const robot::SensorFrame after = grasper.step(period);
  for (int joint : {robot::kWrist, robot::kLeftPitch, robot::kRightPitch, robot::kLeftRoll,
                    robot::kRightRoll}) {
    EXPECT_EQ(after.joints[joint], before.joints[joint]) << "joint " << joint;
  }
  EXPECT_TRUE(after.flange_pose.matrix() == before.flange_pose.matrix());
}

void expectCommandsZero(const testing::FakeGrasper& grasper) {
  EXPECT_TRUE(allZero(grasper.commandedRates()));
  EXPECT_EQ(grasper.commandedLinear(), Eigen::Vector3d::Zero());
  EXPECT_EQ(grasper.commandedAngular(), Eigen::Vector3d::Zero());
}

// Ticks until finished, checking that no tick steps the fake more than once.
template <typename Motion>
int tickToTheEnd(Motion& motion, const testing::FakeGrasper& grasper) {
  int ticks = 0;
  while (true) {
    const int steps_before = grasper.steps();
    const MotionStatus status = motion.tick();
    EXPECT_LE(grasper.steps() - steps_before, 1);
    ++ticks;
    if (isFinished(status)) return ticks;
    EXPECT_EQ(status, MotionStatus::kRunning);
  }
}

void expectSameReport(const SurfacePressReport& a, const SurfacePressReport& b) {
  EXPECT_EQ(a.result, b.result);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(a.lowered, b.lowered);
  EXPECT_EQ(a.widening_at_contact, b.widening_at_contact);
  EXPECT_EQ(a.max_widening, b.max_widening);
  EXPECT_EQ(a.pitch_before, b.pitch_before);
  EXPECT_EQ(a.pitch_after, b.pitch_after);
  EXPECT_EQ(a.seconds, b.seconds);
}

void expectSameOutcome(const InsertionOutcome& a, const InsertionOutcome& b) {
  EXPECT_EQ(a.result, b.result);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(a.descended, b.descended);
  EXPECT_EQ(a.max_widening, b.max_widening);
  EXPECT_EQ(a.seconds, b.seconds);
}

TEST(SurfacePressMotion, TicksGiveTheBlockingResultOneStepAtATime) {
  // A press that succeeds and one that finds no surface.
  for (double surface : {0.05, -1.0}) {
    SurfacePressOptions options;
    options.max_lowering = 0.03;
    testing::FakeGrasper blocking_hand;
    testing::FakeGrasper stepwise_hand;
    blocking_hand.surface_height = stepwise_hand.surface_height = surface;
    const SurfacePressReport blocking = changePitchWithSurfacePress(blocking_hand, 0.8, options);
    SurfacePressMotion motion;
    EXPECT_EQ(motion.status(), MotionStatus::kIdle);
    motion.start(stepwise_hand, 0.8, options);
    EXPECT_EQ(stepwise_hand.steps(), 0);
    const int ticks = tickToTheEnd(motion, stepwise_hand);
    EXPECT_EQ(motion.status(), surface > 0.0 ? MotionStatus::kSucceeded : MotionStatus::kFailed);
    EXPECT_EQ(motion.report().result,
              surface > 0.0 ? SurfacePressResult::kPitchChanged : SurfacePressResult::kNoContact);
    expectSameReport(blocking, motion.report());
    expectSameReading(blocking_hand.latest(), stepwise_hand.latest());
    // Every tick but possibly the last stepped once.
    EXPECT_GE(stepwise_hand.steps(), ticks - 1);
    EXPECT_NEAR(motion.report().seconds, stepwise_hand.steps() * options.period, 1e-9);
    expectCommandsZero(stepwise_hand);
  }
}

TEST(SurfacePressMotion, HaltWhilePitchingStopsRollersAndHandAtOnce) {
  testing::FakeGrasper grasper;
  grasper.surface_height = 0.05;
  SurfacePressOptions options;
  options.press_speed = 0.005;  // the hand moves while pitching, so stopping it shows
  SurfacePressMotion motion;
  motion.start(grasper, 0.8, options);
  while (!motion.pitching())
    ASSERT_EQ(motion.tick(), MotionStatus::kRunning);
  for (int i = 0; i < 20; ++i)
    ASSERT_EQ(motion.tick(), MotionStatus::kRunning);
  ASSERT_FALSE(allZero(grasper.commandedRates()));
  ASSERT_NE(grasper.commandedLinear(), Eigen::Vector3d::Zero());
  motion.halt();
  expectCommandsZero(grasper);
  EXPECT_EQ(motion.status(), MotionStatus::kHalted);
  EXPECT_EQ(motion.report().result, SurfacePressResult::kHalted);
  EXPECT_NE(motion.report().reason.find("halted while pitching"), std::string::npos)
      << motion.report().reason;
  EXPECT_FALSE(motion.pitching());
  expectStillOnTheNextReading(grasper, options.period);
  // A halted motion stays halted and does not step.
  const int steps = grasper.steps();
  EXPECT_EQ(motion.tick(), MotionStatus::kHalted);
  EXPECT_EQ(grasper.steps(), steps);
}

TEST(SurfacePressMotion, HaltWhileLoweringStopsTheHand) {
  testing::FakeGrasper grasper;
  grasper.surface_height = 0.05;
  SurfacePressMotion motion;
  const SurfacePressOptions options;
  motion.start(grasper, 0.8, options);
  for (int i = 0; i < options.rest_frames + 5; ++i)
    ASSERT_EQ(motion.tick(), MotionStatus::kRunning);
  ASSERT_LT(grasper.commandedLinear().z(), 0.0);
  motion.halt();
  expectCommandsZero(grasper);
  EXPECT_NE(motion.report().reason.find("halted while lowering"), std::string::npos)
      << motion.report().reason;
  expectStillOnTheNextReading(grasper, options.period);
}

TEST(SurfacePressMotion, MisuseAndBadInputThrowAndLeaveTheMotionAsItWas) {
  testing::FakeGrasper grasper;
  SurfacePressMotion motion;
  EXPECT_THROW(motion.tick(), std::logic_error);
  EXPECT_THROW(motion.start(grasper, 2.0), std::invalid_argument);
  SurfacePressOptions options;
  options.period = 0.0;
  EXPECT_THROW(motion.start(grasper, 0.5, options), robot::InvalidParameter);
  EXPECT_EQ(motion.status(), MotionStatus::kIdle);
  EXPECT_EQ(grasper.steps(), 0);
  motion.halt();  // nothing running: nothing to do
  EXPECT_EQ(motion.status(), MotionStatus::kIdle);
}

TEST(InsertionMotion, TicksGiveTheBlockingResultOneStepAtATime) {
  // A fitting object, a jam, and a stiff jam that stalls.
  for (int scenario = 0; scenario < 3; ++scenario) {
    testing::FakeGrasper blocking_hand;
    testing::FakeGrasper stepwise_hand;
    for (testing::FakeGrasper* hand : {&blocking_hand, &stepwise_hand}) {
      hand->surface_height = scenario == 0 ? -1.0 : 0.06;
      if (scenario == 2) hand->stall_push = 0.001;
    }
    const InsertionOutcome blocking = insertAlongAxis(blocking_hand, 0.05);
    InsertionMotion motion;
    motion.start(stepwise_hand, 0.05);
    EXPECT_EQ(stepwise_hand.steps(), 0);
    const int ticks = tickToTheEnd(motion, stepwise_hand);
    EXPECT_EQ(ticks, stepwise_hand.steps());
    EXPECT_EQ(motion.status(),
              blocking.success() ? MotionStatus::kSucceeded : MotionStatus::kFailed);
    expectSameOutcome(blocking, motion.outcome());
    expectSameReading(blocking_hand.latest(), stepwise_hand.latest());
    expectCommandsZero(stepwise_hand);
  }
}

TEST(InsertionMotion, HaltMidDescentStopsTheHandAtOnce) {
  testing::FakeGrasper grasper;
  grasper.surface_height = -1.0;
  const InsertionOptions options;
  InsertionMotion motion;
  motion.start(grasper, 0.05, options);
  for (int i = 0; i < options.rest_frames + 50; ++i)
    ASSERT_EQ(motion.tick(), MotionStatus::kRunning);
  ASSERT_NE(grasper.commandedLinear(), Eigen::Vector3d::Zero());
  motion.halt();
  expectCommandsZero(grasper);
  EXPECT_EQ(motion.status(), MotionStatus::kHalted);
  EXPECT_EQ(motion.outcome().result, InsertionResult::kHalted);
  EXPECT_NEAR(motion.outcome().descended, 50 * options.speed * options.period, 1e-9);
  EXPECT_NE(motion.outcome().reason.find("halted"), std::string::npos);
  expectStillOnTheNextReading(grasper, options.period);
  EXPECT_EQ(motion.tick(), MotionStatus::kHalted);
}

TEST(InsertionMotion, MisuseAndBadInputThrow) {
  testing::FakeGrasper grasper;
  InsertionMotion motion;
  EXPECT_THROW(motion.tick(), std::logic_error);
  EXPECT_THROW(motion.start(grasper, -0.01), std::invalid_argument);
  EXPECT_EQ(motion.status(), MotionStatus::kIdle);
}

// The kinematic world: the sphere presses onto the table (its rounded underside widens the
// fingers) and goes down with no hole plate in the way.
struct KinematicScene {
  sim::WorldConfig config;
  std::unique_ptr<sim::KinematicWorld> world;
  KinematicScene() {
    config.encoder_noise_sigma = 0.0;
    world = std::make_unique<sim::KinematicWorld>(config, geometry::sphereMesh(0.015, 3),
                                                  Eigen::Quaterniond::Identity());
  }
  robot::RollerGrasper& grasper() const { return world->grasper(); }
};

TEST(SurfacePressMotionKinematic, StepwiseMatchesBlockingAndHaltStopsEverything) {
  const SurfacePressOptions options;
  KinematicScene blocking_scene;
  KinematicScene stepwise_scene;
  const SurfacePressReport blocking =
      changePitchWithSurfacePress(blocking_scene.grasper(), 0.6, options);
  ASSERT_TRUE(blocking.success()) << blocking.reason;
  SurfacePressMotion motion;
  motion.start(stepwise_scene.grasper(), 0.6, options);
  while (!isFinished(motion.tick())) {
  }
  expectSameReport(blocking, motion.report());
  expectSameReading(blocking_scene.grasper().latest(), stepwise_scene.grasper().latest());
  EXPECT_TRUE(blocking_scene.world->oracle().objectPose().matrix() ==
              stepwise_scene.world->oracle().objectPose().matrix());

  KinematicScene halted_scene;
  SurfacePressMotion halted;
  halted.start(halted_scene.grasper(), 0.6, options);
  while (!halted.pitching())
    ASSERT_EQ(halted.tick(), MotionStatus::kRunning);
  for (int i = 0; i < 10; ++i)
    ASSERT_EQ(halted.tick(), MotionStatus::kRunning);
  halted.halt();
  expectStillOnTheNextReading(halted_scene.grasper(), options.period);
}

TEST(InsertionMotionKinematic, HaltMidDescentStopsTheHand) {
  KinematicScene scene;
  const InsertionOptions options;
  InsertionMotion motion;
  motion.start(scene.grasper(), 0.03, options);
  for (int i = 0; i < options.rest_frames + 100; ++i)
    ASSERT_EQ(motion.tick(), MotionStatus::kRunning) << motion.outcome().reason;
  motion.halt();
  EXPECT_EQ(motion.status(), MotionStatus::kHalted);
  expectStillOnTheNextReading(scene.grasper(), options.period);
}

}  // namespace
}  // namespace tactex::control
