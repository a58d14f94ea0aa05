// Reorienting canonical objects to random targets in the kinematic world with
// ReorientationMotion (plan, execute, replan), the estimate the true orientation standing in
// for the reconstruction's tracking; and the motion's outcomes and misuse.
//
// Held out: the canonical objects 8, 9 and 11-14 and the target seed 2027 were not used while
// the planner and the execution were tuned (that used objects 0-7 and 10 with the targets of
// seed 3); objects 0 and 5 are here with the held-out targets.
#include "tactex/control/reorientation_motion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <random>
#include <vector>

#include "control/fake_grasper.hpp"
#include "tactex/control/grasp_width.hpp"
#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/sim/canonical_objects.hpp"
#include "tactex/sim/kinematic_world.hpp"

namespace tactex::control {
namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::Quaterniond trueObjectInFlange(const sim::KinematicWorld& world,
                                      const robot::RollerGrasper& grasper) {
  return Eigen::Quaterniond(grasper.latest().flange_pose.linear().transpose() *
                            world.oracle().objectPose().linear());
}

// What the physics allows a motion of `plans` plans with `presses` presses to take. A press
// rests, lowers from the starting clearance (plus the in-hand travel), pitches by at most pi at
// the pressed pitch rate, and lifts back. Each plan's segments turn the object by at most pi
// each, at the slowest rolling rate of an object at most 25 mm from centre to contact
// (ObjectGeneratorOptions::max_extent / 2), the wrist turns at most pi alongside, and each
// hold (before a press and at the end) lasts at most max_settle_time.
double timeBound(const ReorientationMotionOptions& options, const robot::GripperModel& model,
                 int plans, int presses) {
  const SurfacePressOptions& press = options.execution.press;
  const sim::KinematicOptions world;
  const double press_seconds =
      press.rest_frames * press.period +
      2.0 * (world.initial_clearance + world.max_press_travel) / press.lowering_speed +
      M_PI / press.max_pitch_rate;
  const double slowest_rate = model.roller_radius / (2.0 * 0.025) * 2.0 *
                              model.limits.roll_rate_max * options.trajectory.rate_margin;
  const int segments = options.trajectory.presses.max_presses + 1;
  const double per_plan =
      segments * M_PI / slowest_rate + segments * options.execution.ending.max_settle_time;
  return plans * per_plan + presses * press_seconds;
}

TEST(ReorientationMotionKinematic, CanonicalObjectsReachRandomTargetsWithOnePressEach) {
  std::mt19937_64 rng(2027);
  std::normal_distribution<double> normal;
  const ReorientationMotionOptions options;
  int trials = 0;
  int total_plans = 0;
  int total_presses = 0;
  double total_seconds = 0.0;
  for (int object : {0, 5, 8, 9, 11, 12, 13, 14}) {
    const sim::InsertionTask task = sim::canonicalTask(object);
    for (int trial = 0; trial < 2; ++trial) {
      sim::WorldConfig config;
      config.seed = 100 + trials;
      const Eigen::Quaterniond held =
          Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
      const Eigen::Quaterniond target =
          Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
      sim::KinematicWorld world(config, task.mesh, held);
      robot::RollerGrasper& grasper = world.grasper();
      grasper.step(0.01);
      ReorientationMotion motion(grasper.model(), options);
      motion.start(grasper, target, trueObjectInFlange(world, grasper), 0.02);
      while (motion.tick(trueObjectInFlange(world, grasper)) == MotionStatus::kRunning) {
      }
      const ReorientationMotionReport& report = motion.report();
      const std::string where = "object " + std::to_string(object) + " trial " +
                                std::to_string(trial) + ": " + report.reason;
      ASSERT_EQ(report.result, ReorientationMotionResult::kReached) << where;
      const double reached = trueObjectInFlange(world, grasper).angularDistance(target);
      EXPECT_LT(reached, options.goal_tolerance) << where;
      EXPECT_NEAR(report.final_error, reached, 1e-9) << where;
      // One press reaches any target; a replan after a drift may need one more.
      EXPECT_LE(report.plans, 2) << where;
      EXPECT_LE(report.presses, 2) << where;
      EXPECT_LE(report.seconds, timeBound(options, grasper.model(), report.plans, report.presses))
          << where;
      ++trials;
      total_plans += report.plans;
      total_presses += report.presses;
      total_seconds += report.seconds;
    }
  }
  std::cout << trials << " targets: " << static_cast<double>(total_plans) / trials << " plans, "
            << static_cast<double>(total_presses) / trials << " presses and "
            << total_seconds / trials << " s each on average\n";
}

// A plan made ahead of time from planRequest() and handed to start() is followed exactly as
// the motion would have followed its own: same readings, same report.
TEST(ReorientationMotionKinematic, AFirstPlanGivenToStartIsTheOneTheMotionWouldMake) {
  const sim::InsertionTask task = sim::canonicalTask(3);
  const Eigen::Quaterniond held(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 0).normalized()));
  const Eigen::Quaterniond target(Eigen::AngleAxisd(2.1, Eigen::Vector3d(0, 1, 1).normalized()));
  sim::WorldConfig config;
  config.seed = 77;
  std::vector<ReorientationMotionReport> reports;
  std::vector<Eigen::Quaterniond> ends;
  for (bool given : {false, true}) {
    sim::KinematicWorld world(config, task.mesh, held);
    robot::RollerGrasper& grasper = world.grasper();
    grasper.step(0.01);
    ReorientationMotion motion{grasper.model()};
    const Eigen::Quaterniond estimate = trueObjectInFlange(world, grasper);
    if (given) {
      const ReorientationPlanOutcome first =
          motion.planner().plan(motion.planRequest(grasper.latest(), target, estimate, 0.02));
      ASSERT_TRUE(first.success()) << first.reason;
      motion.start(grasper, target, estimate, 0.02, *first.plan);
    } else {
      motion.start(grasper, target, estimate, 0.02);
    }
    while (motion.tick(trueObjectInFlange(world, grasper)) == MotionStatus::kRunning) {
    }
    reports.push_back(motion.report());
    ends.push_back(trueObjectInFlange(world, grasper));
  }
  EXPECT_EQ(reports[0].result, ReorientationMotionResult::kReached) << reports[0].reason;
  EXPECT_EQ(reports[1].result, reports[0].result) << reports[1].reason;
  EXPECT_EQ(reports[1].plans, reports[0].plans);
  EXPECT_EQ(reports[1].presses, reports[0].presses);
  EXPECT_EQ(reports[1].seconds, reports[0].seconds);
  EXPECT_EQ(ends[1].coeffs(), ends[0].coeffs());
}

TEST(ReorientationMotion, AnEstimateAlreadyAtTheTargetSucceedsWithoutAPlan) {
  testing::FakeGrasper grasper;
  ReorientationMotion motion{grasper.model()};
  const Eigen::Quaterniond target(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()));
  const Eigen::Quaterniond near =
      Eigen::Quaterniond(Eigen::AngleAxisd(1.0 * kDeg, Eigen::Vector3d::UnitX())) * target;
  motion.start(grasper, target, near, 0.02);
  EXPECT_EQ(motion.status(), MotionStatus::kSucceeded);
  EXPECT_EQ(motion.report().result, ReorientationMotionResult::kReached);
  EXPECT_EQ(motion.report().plans, 0);
  EXPECT_EQ(grasper.steps(), 0);
  EXPECT_EQ(motion.tick(near), MotionStatus::kSucceeded);
  EXPECT_EQ(grasper.steps(), 0);
}

TEST(ReorientationMotion, ATargetOutOfReachEndsWithoutAPlanAndSaysWhy) {
  testing::FakeGrasper grasper;
  robot::GripperModel model = grasper.model();
  model.limits.pitch_min = -0.01;  // rolling about y only: y cannot be turned onto z
  model.limits.pitch_max = 0.01;
  ReorientationMotion motion{model};
  motion.start(grasper, Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX())),
               Eigen::Quaterniond::Identity(), 0.02);
  EXPECT_EQ(motion.status(), MotionStatus::kFailed);
  EXPECT_EQ(motion.report().result, ReorientationMotionResult::kNoPlan);
  EXPECT_NE(motion.report().reason.find("not reachable"), std::string::npos)
      << motion.report().reason;
  EXPECT_EQ(grasper.steps(), 0);
}

TEST(ReorientationMotion, HaltStopsRollersAndHandAtOnce) {
  sim::WorldConfig config;
  config.encoder_noise_sigma = 0.0;  // so that a still joint reads the same twice
  const geometry::TriangleMesh sphere = geometry::sphereMesh(0.015, 3);
  sim::KinematicWorld world(config, sphere, Eigen::Quaterniond::Identity());
  robot::RollerGrasper& grasper = world.grasper();
  grasper.step(0.01);
  ReorientationMotion motion{grasper.model()};
  const Eigen::Quaterniond target(Eigen::AngleAxisd(1.2, Eigen::Vector3d(1, 1, 0).normalized()));
  motion.start(grasper, target, trueObjectInFlange(world, grasper), 0.015);
  for (int i = 0; i < 30; ++i)
    ASSERT_EQ(motion.tick(trueObjectInFlange(world, grasper)), MotionStatus::kRunning);
  motion.halt();
  EXPECT_EQ(motion.status(), MotionStatus::kHalted);
  EXPECT_EQ(motion.report().result, ReorientationMotionResult::kHalted);
  const robot::SensorFrame before = grasper.latest();
  const robot::SensorFrame after = grasper.step(0.01);
  for (int joint : {robot::kWrist, robot::kLeftPitch, robot::kRightPitch, robot::kLeftRoll,
                    robot::kRightRoll}) {
    EXPECT_EQ(after.joints[joint], before.joints[joint]) << "joint " << joint;
  }
  EXPECT_TRUE(after.flange_pose.matrix() == before.flange_pose.matrix());
}

TEST(ReorientationMotion, MisuseAndBadInputThrow) {
  testing::FakeGrasper grasper;
  ReorientationMotion motion{grasper.model()};
  EXPECT_THROW(motion.tick(Eigen::Quaterniond::Identity()), std::logic_error);
  EXPECT_THROW(
      motion.start(grasper, Eigen::Quaterniond::Identity(), Eigen::Quaterniond::Identity(), 0.0),
      std::invalid_argument);
  ReorientationMotionOptions options;
  options.max_plans = 0;
  EXPECT_THROW(ReorientationMotion(grasper.model(), options), robot::InvalidParameter);
  EXPECT_EQ(ReorientationMotionOptions::parameters().names(),
            (std::vector<std::string>{"goal_tolerance", "max_plans", "max_seconds",
                                      "plan_tolerance_share"}));
}

}  // namespace
}  // namespace tactex::control
