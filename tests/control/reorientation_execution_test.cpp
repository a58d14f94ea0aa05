// Executing a reorientation plan as one stepwise motion: the tracker's rates while rolling,
// surface presses for the plan's pitch changes, one grasper step per tick, halt() stopping
// the rollers and the hand at once, and the outcomes a tree branches on (completed, drifted,
// press failed).
#include "tactex/control/reorientation_execution.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <vector>

#include "control/fake_grasper.hpp"
#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/control/grasp_width.hpp"
#include "tactex/control/reorientation_planner.hpp"
#include "tactex/sim/kinematic_world.hpp"

namespace tactex::control {
namespace {

constexpr double kDeg = M_PI / 180.0;

bool allZero(const robot::JointRates& rates) {
  return rates.wrist == 0.0 && rates.pitch[0] == 0.0 && rates.pitch[1] == 0.0 &&
         rates.roll[0] == 0.0 && rates.roll[1] == 0.0;
}

void expectStillOnTheNextReading(robot::RollerGrasper& grasper, double period) {
  const robot::SensorFrame before = grasper.latest();
  const robot::SensorFrame after = grasper.step(period);
  for (int joint : {robot::kWrist, robot::kLeftPitch, robot::kRightPitch, robot::kLeftRoll,
                    robot::kRightRoll}) {
    EXPECT_EQ(after.joints[joint], before.joints[joint]) << "joint " << joint;
  }
  EXPECT_TRUE(after.flange_pose.matrix() == before.flange_pose.matrix());
}

// One pitch change, then rolling at that pitch: `angle` rad about the roller axis at `pitch`,
// at 80 % of the roll rate limit, over `intervals` intervals (wrist still). The knots follow
// the plan's own rolling map, so orientationAt interpolates them exactly. A plan made by hand
// rather than by the planner: the planner's pitch ramps are done without a press and drag the
// object, which is a property of the planner, not of the execution under test.
ReorientationPlan pressThenRoll(const robot::GripperModel& model, const Eigen::Quaterniond& start,
                                const robot::JointVector& joints, double half_separation,
                                double pitch, double angle, int intervals) {
  ReorientationPlan plan;
  plan.initial_pitch = 0.5 * (joints[robot::kLeftPitch] + joints[robot::kRightPitch]);
  plan.initial_wrist = joints[robot::kWrist];
  plan.half_separation = half_separation;
  plan.roller_radius = model.roller_radius;
  const double roll_sum = -0.8 * 2.0 * model.limits.roll_rate_max;  // turns by +angle
  const double object_rate = model.roller_radius / (2.0 * half_separation) * std::abs(roll_sum);
  plan.interval = angle / object_rate / intervals;
  plan.pitch.assign(intervals, pitch);
  plan.roll_sum_rate.assign(intervals, roll_sum);
  plan.wrist_rate.assign(intervals, 0.0);
  const Eigen::Matrix3d flange_from_hand = Eigen::Matrix3d(
      Eigen::AngleAxisd(plan.initial_wrist, Eigen::Vector3d::UnitZ()).toRotationMatrix());
  Eigen::Quaterniond knot = start;
  plan.object_in_flange.push_back(knot);
  for (int k = 0; k < intervals; ++k) {
    const Eigen::Vector3d velocity =
        rollingVelocity(pitch, roll_sum, model.roller_radius, half_separation);
    const Eigen::AngleAxisd step(plan.interval * velocity.norm(), velocity.normalized());
    knot = Eigen::Quaterniond(flange_from_hand * step.toRotationMatrix() *
                              flange_from_hand.transpose() * knot.toRotationMatrix());
    plan.object_in_flange.push_back(knot);
  }
  return plan;
}

// The plan's own orientation at the execution's point in it: a perfect estimate, for a grasper
// that does not model the object.
Eigen::Quaterniond plannedNow(const ReorientationExecution& execution) {
  return execution.plan().orientationAt(execution.report().motion_seconds);
}

struct FakeScene {
  testing::FakeGrasper grasper;
  ReorientationPlan plan;
  FakeScene() {
    grasper.surface_height = 0.05;  // the object's bottom starts 2 cm above it
    plan = pressThenRoll(grasper.model(), Eigen::Quaterniond::Identity(), grasper.latest().joints,
                         0.015, 0.8, 1.0, 20);
  }
};

TEST(ReorientationExecution, FollowsThePlanWithPressesOneStepPerTick) {
  FakeScene scene;
  ASSERT_EQ(scene.plan.pitchChanges(), std::vector<int>{0});
  const ReorientationExecutionOptions options;
  ReorientationExecution execution{GripperKinematics(scene.grasper.model()), options};
  EXPECT_EQ(execution.status(), MotionStatus::kIdle);
  execution.start(scene.grasper, scene.plan);
  EXPECT_EQ(scene.grasper.steps(), 0);
  bool pressed = false;
  while (true) {
    const int steps = scene.grasper.steps();
    const MotionStatus status = execution.tick(plannedNow(execution));
    EXPECT_LE(scene.grasper.steps() - steps, 1);
    pressed = pressed || execution.pressing();
    if (isFinished(status)) break;
    ASSERT_LT(scene.grasper.steps(), 100000) << "does not end";
  }
  EXPECT_TRUE(pressed);
  const ReorientationExecutionReport& report = execution.report();
  EXPECT_EQ(execution.status(), MotionStatus::kSucceeded) << report.reason;
  EXPECT_EQ(report.result, ReorientationExecutionResult::kCompleted);
  EXPECT_EQ(report.presses, 1);
  EXPECT_TRUE(report.last_press.success()) << report.last_press.reason;
  // Every step is one control period (presses step at the same period here).
  EXPECT_NEAR(report.seconds, scene.grasper.steps() * options.period, 1e-9);
  EXPECT_NEAR(report.motion_seconds, scene.plan.motionDuration(), options.period);
  // A perfect estimate ends where the plan ends.
  EXPECT_LT(report.final_error, 1e-9);
  // The pitch change was made pressed; while free the servo only closed what the press left,
  // less than its tolerance.
  const SurfacePressOptions press;
  EXPECT_NEAR(scene.grasper.pitch_moved_while_pressed, 0.8, press.pitch_tolerance);
  EXPECT_LT(scene.grasper.pitch_moved_while_free, press.pitch_tolerance);
  EXPECT_NEAR(scene.grasper.latest().joints[robot::kLeftPitch], 0.8, press.pitch_tolerance);
  // The rollers rolled the plan's roll-sum over its motion time.
  EXPECT_NEAR(scene.grasper.latest().joints[robot::kLeftRoll],
              0.5 * scene.plan.roll_sum_rate[0] * scene.plan.motionDuration(),
              0.5 * std::abs(scene.plan.roll_sum_rate[0]) * options.period);
  EXPECT_TRUE(allZero(scene.grasper.commandedRates()));
  EXPECT_EQ(scene.grasper.commandedLinear(), Eigen::Vector3d::Zero());
  std::cout << report.reason << "\n";
}

TEST(ReorientationExecution, HaltWhileRollingOrPressingStopsEverythingAtOnce) {
  for (bool during_press : {false, true}) {
    FakeScene scene;
    ReorientationExecution execution{GripperKinematics(scene.grasper.model())};
    execution.start(scene.grasper, scene.plan);
    // Into the first press, or a few ticks of rolling after the first press.
    while (!execution.pressing())
      ASSERT_EQ(execution.tick(plannedNow(execution)), MotionStatus::kRunning);
    for (int i = 0; i < 30 || (!during_press && execution.pressing()); ++i)
      ASSERT_EQ(execution.tick(plannedNow(execution)), MotionStatus::kRunning);
    for (int i = 0; i < 2 && !during_press; ++i)
      ASSERT_EQ(execution.tick(plannedNow(execution)), MotionStatus::kRunning);
    ASSERT_EQ(execution.pressing(), during_press);
    const bool moving = !allZero(scene.grasper.commandedRates()) ||
                        scene.grasper.commandedLinear() != Eigen::Vector3d::Zero();
    ASSERT_TRUE(moving);
    execution.halt();
    EXPECT_TRUE(allZero(scene.grasper.commandedRates()));
    EXPECT_EQ(scene.grasper.commandedLinear(), Eigen::Vector3d::Zero());
    EXPECT_EQ(scene.grasper.commandedAngular(), Eigen::Vector3d::Zero());
    EXPECT_EQ(execution.status(), MotionStatus::kHalted);
    EXPECT_EQ(execution.report().result, ReorientationExecutionResult::kHalted);
    EXPECT_NE(
        execution.report().reason.find(during_press ? "during a surface press" : "while rolling"),
        std::string::npos)
        << execution.report().reason;
    EXPECT_FALSE(execution.pressing());
    expectStillOnTheNextReading(scene.grasper, 0.01);
    const int steps = scene.grasper.steps();
    EXPECT_EQ(execution.tick(plannedNow(execution)), MotionStatus::kHalted);
    EXPECT_EQ(scene.grasper.steps(), steps);
  }
}

TEST(ReorientationExecution, APressThatFindsNoSurfaceFailsTheExecutionWithItsReason) {
  FakeScene scene;
  scene.grasper.surface_height = -1.0;
  ReorientationExecutionOptions options;
  options.press.max_lowering = 0.02;
  ReorientationExecution execution{GripperKinematics(scene.grasper.model()), options};
  execution.start(scene.grasper, scene.plan);
  while (!isFinished(execution.tick(plannedNow(execution)))) {
  }
  const ReorientationExecutionReport& report = execution.report();
  EXPECT_EQ(execution.status(), MotionStatus::kFailed);
  EXPECT_EQ(report.result, ReorientationExecutionResult::kPressFailed) << report.reason;
  EXPECT_EQ(report.last_press.result, SurfacePressResult::kNoContact);
  EXPECT_NE(report.reason.find("no contact"), std::string::npos) << report.reason;
  EXPECT_EQ(report.presses, 0);
  EXPECT_TRUE(allZero(scene.grasper.commandedRates()));
  EXPECT_EQ(scene.grasper.commandedLinear(), Eigen::Vector3d::Zero());
}

// Presses are bounded by their own limits; the time limit ends the execution at the first
// tick after it, not in the middle of a press.
TEST(ReorientationExecution, ATimeLimitEndsTheExecutionAsAnOutcome) {
  FakeScene scene;
  ReorientationExecutionOptions options;
  options.ending.max_seconds = 0.5;
  ReorientationExecution execution{GripperKinematics(scene.grasper.model()), options};
  execution.start(scene.grasper, scene.plan);
  while (!isFinished(execution.tick(plannedNow(execution)))) {
  }
  const ReorientationExecutionReport& report = execution.report();
  EXPECT_EQ(execution.status(), MotionStatus::kFailed);
  EXPECT_EQ(report.result, ReorientationExecutionResult::kTimedOut) << report.reason;
  EXPECT_NE(report.reason.find("timed out"), std::string::npos) << report.reason;
  EXPECT_EQ(report.presses, 1);  // the press under way when the limit passed was finished
  EXPECT_GE(report.seconds, options.ending.max_seconds);
  EXPECT_LT(report.seconds,
            options.ending.max_seconds + report.last_press.seconds + options.period);
  EXPECT_TRUE(allZero(scene.grasper.commandedRates()));
  EXPECT_EQ(scene.grasper.commandedLinear(), Eigen::Vector3d::Zero());
}

TEST(ReorientationExecution, WhileRollingTheFingerSetpointsStayASqueezeInsideTheReadings) {
  FakeScene scene;
  const ReorientationExecutionOptions options;
  ReorientationExecution execution{GripperKinematics(scene.grasper.model()), options};
  execution.start(scene.grasper, scene.plan);
  bool rolled = false;
  while (!isFinished(execution.tick(plannedNow(execution)))) {
    if (execution.pressing() || execution.report().motion_seconds == 0.0) continue;
    rolled = true;
    // Commanded before the step, from the reading before it (the fake's fingers do not move
    // while free).
    for (robot::Side side : robot::kBothSides) {
      EXPECT_NEAR(scene.grasper.finger_setpoints[robot::index(side)],
                  scene.grasper.latest().joints[robot::fingerJoint(side)] - options.grip.squeeze,
                  1e-12);
    }
  }
  EXPECT_TRUE(rolled);
  ReorientationExecutionOptions leave_alone;
  leave_alone.grip.squeeze = 0.0;
  FakeScene untouched;
  ReorientationExecution other{GripperKinematics(untouched.grasper.model()), leave_alone};
  other.start(untouched.grasper, untouched.plan);
  while (!isFinished(other.tick(plannedNow(other)))) {
  }
  EXPECT_TRUE(std::isnan(untouched.grasper.finger_setpoints[0]));
}

TEST(ReorientationExecution, MisuseAndBadInputThrow) {
  testing::FakeGrasper grasper;
  ReorientationExecution execution{GripperKinematics(grasper.model())};
  EXPECT_THROW(execution.tick(Eigen::Quaterniond::Identity()), std::logic_error);
  EXPECT_THROW(execution.start(grasper, ReorientationPlan{}), std::invalid_argument);
  EXPECT_EQ(execution.status(), MotionStatus::kIdle);
  ReorientationExecutionOptions options;
  options.period = -0.01;
  EXPECT_THROW(ReorientationExecution(GripperKinematics(grasper.model()), options),
               robot::InvalidParameter);
}

// The kinematic world: a sphere (its rounded underside widens the fingers on the table), the
// test's estimate the true orientation (standing in for the reconstruction's tracking).
struct KinematicScene {
  std::unique_ptr<sim::KinematicWorld> world;
  double half_separation = 0.0;
  explicit KinematicScene(double slip) {
    sim::WorldConfig config;
    config.encoder_noise_sigma = 0.0;
    config.slip.fraction = slip;
    const geometry::TriangleMesh sphere = geometry::sphereMesh(0.015, 3);
    world = std::make_unique<sim::KinematicWorld>(config, sphere, Eigen::Quaterniond::Identity());
    half_separation = predictedHalfSeparation(sphere, Eigen::Isometry3d::Identity());
  }
  robot::RollerGrasper& grasper() const { return world->grasper(); }
  Eigen::Quaterniond truth() const {
    return Eigen::Quaterniond(grasper().latest().flange_pose.linear().transpose() *
                              world->oracle().objectPose().linear());
  }
  ReorientationPlan plan(double pitch, double angle) const {
    return pressThenRoll(grasper().model(), truth(), grasper().latest().joints, half_separation,
                         pitch, angle, 20);
  }
};

TEST(ReorientationExecutionKinematic, ReachesThePlansEndWithAPress) {
  KinematicScene scene(0.0);
  const ReorientationPlan plan = scene.plan(0.8, 1.0);
  const Eigen::Quaterniond target = plan.object_in_flange.back();
  ReorientationExecution execution{GripperKinematics(scene.grasper().model())};
  execution.start(scene.grasper(), plan);
  int ticks = 0;
  Eigen::Quaterniond before_press = scene.truth();
  double turned_while_pressing = 0.0;
  while (true) {
    const bool was_pressing = execution.pressing();
    const MotionStatus status = execution.tick(scene.truth());
    if (was_pressing || execution.pressing()) {
      turned_while_pressing += scene.truth().angularDistance(before_press);
    }
    before_press = scene.truth();
    if (isFinished(status)) break;
    ASSERT_LT(++ticks, 100000) << "does not end";
  }
  const ReorientationExecutionReport& report = execution.report();
  std::cout << report.reason << "\n";
  ASSERT_EQ(report.result, ReorientationExecutionResult::kCompleted) << report.reason;
  EXPECT_EQ(report.presses, 1);
  // Pressed on the table, the sphere does not follow the pitch.
  EXPECT_LT(turned_while_pressing, 1e-9);
  // The estimate is the truth, so the truth ended within the replan threshold of the target.
  EXPECT_NEAR(report.final_error, scene.truth().angularDistance(target), 1e-12);
  EXPECT_LT(report.final_error, PlanTrackerOptions{}.replan_threshold);
  expectStillOnTheNextReading(scene.grasper(), 0.01);
}

TEST(ReorientationExecutionKinematic, HaltWhilePressingStopsTheHand) {
  KinematicScene scene(0.0);
  ReorientationExecution execution{GripperKinematics(scene.grasper().model())};
  execution.start(scene.grasper(), scene.plan(0.8, 1.0));
  while (!execution.pressing())
    ASSERT_EQ(execution.tick(scene.truth()), MotionStatus::kRunning);
  for (int i = 0; i < 300; ++i)  // lowering
    ASSERT_EQ(execution.tick(scene.truth()), MotionStatus::kRunning);
  execution.halt();
  EXPECT_EQ(execution.status(), MotionStatus::kHalted);
  expectStillOnTheNextReading(scene.grasper(), 0.01);
}

TEST(ReorientationExecutionKinematic, SlipBeyondTheRateMarginEndsInAReplanRequest) {
  // The plan rolls at 80 % of the rate limit; with 40 % of the roll slipping the feedback
  // cannot make up the lag.
  KinematicScene scene(0.4);
  ReorientationExecution execution{GripperKinematics(scene.grasper().model())};
  const ReorientationPlan plan = scene.plan(0.0, 1.5);
  ASSERT_TRUE(plan.pitchChanges().empty());
  execution.start(scene.grasper(), plan);
  while (!isFinished(execution.tick(scene.truth()))) {
  }
  const ReorientationExecutionReport& report = execution.report();
  std::cout << report.reason << "\n";
  EXPECT_EQ(execution.status(), MotionStatus::kFailed);
  ASSERT_EQ(report.result, ReorientationExecutionResult::kDrifted) << report.reason;
  EXPECT_NE(report.reason.find("replan"), std::string::npos);
  EXPECT_GT(report.tracking_error, PlanTrackerOptions{}.replan_threshold);
  EXPECT_LT(report.motion_seconds, plan.motionDuration());
  expectStillOnTheNextReading(scene.grasper(), 0.01);
  // The plan handed back seeds the replan from where the object is now.
  ReorientationRequest replan;
  replan.start = scene.truth();
  replan.target = plan.object_in_flange.back();
  replan.joints = scene.grasper().latest().joints;
  replan.half_separation = scene.half_separation;
  TrajectoryOptions trajectory;
  trajectory.intervals = execution.plan().intervalCount();
  const ReorientationPlanOutcome replanned =
      ReorientationPlanner(scene.grasper().model(), trajectory).plan(replan, &execution.plan());
  EXPECT_TRUE(replanned.success()) << replanned.reason;
}

}  // namespace
}  // namespace tactex::control
