// The start of a reorientation when a roller's tactile map shows no contact: the lever is then
// a guess (the finger readings' one, which assumes both contacts on the grasp axis), and the
// object held by a contact far round the roller turns by much less per roll than the plan
// assumes. Executing the plan on the kinematic world must still keep the object on the plan:
// the execution rolls little until the object's motion shows the lever.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "tactex/control/grasp_width.hpp"
#include "tactex/control/plan_tracker.hpp"
#include "tactex/control/reorientation_execution.hpp"
#include "tactex/control/reorientation_motion.hpp"
#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/geometry/so3.hpp"
#include "tactex/sim/kinematic_world.hpp"

namespace tactex::control {
namespace {

constexpr double kDeg = M_PI / 180.0;

// A 50 x 20 x 10 mm box turned 40 degrees about the roller axis: its corners touch the
// rollers, the one on the right far round the roller circle, outside the sensor's window, so
// the right map is empty; the left contact is on the map.
struct CornerGrasp {
  std::unique_ptr<sim::KinematicWorld> world;
  CornerGrasp() {
    sim::WorldConfig config;
    config.encoder_noise_sigma = 0.0;
    world = std::make_unique<sim::KinematicWorld>(
        config, geometry::boxMesh(Eigen::Vector3d(0.05, 0.02, 0.01), 4),
        Eigen::Quaterniond(Eigen::AngleAxisd(40.0 * kDeg, Eigen::Vector3d::UnitY())));
  }
  robot::RollerGrasper& grasper() const { return world->grasper(); }
  // The estimate a perfect sensing gives (the ideal mode's): flange <- object.
  Eigen::Quaterniond truth() const {
    return Eigen::Quaterniond(grasper().latest().flange_pose.linear().transpose() *
                              world->oracle().objectPose().linear());
  }
  // What the motion plans with when a map shows no contact: the finger readings' lever.
  double fingerLever() const {
    const robot::GripperModel& model = grasper().model();
    const robot::JointVector& joints = grasper().latest().joints;
    return model.finger_offset - model.roller_radius +
           0.5 * (joints[robot::kLeftFinger] + joints[robot::kRightFinger]);
  }
};

// Rolling only, at the present pitch and wrist: `angle` rad about the roller axis at 80 % of
// the roll rate limit, knots on the plan's own rolling map, assuming `half_separation`.
ReorientationPlan rollOnly(const robot::GripperModel& model, const Eigen::Quaterniond& start,
                           const robot::JointVector& joints, double half_separation, double angle,
                           int intervals) {
  ReorientationPlan plan;
  plan.initial_pitch = 0.5 * (joints[robot::kLeftPitch] + joints[robot::kRightPitch]);
  plan.initial_wrist = joints[robot::kWrist];
  plan.half_separation = half_separation;
  plan.roller_radius = model.roller_radius;
  const double roll_sum = -0.8 * 2.0 * model.limits.roll_rate_max;
  const Eigen::Vector3d velocity =
      rollingVelocity(plan.initial_pitch, roll_sum, model.roller_radius, half_separation);
  plan.interval = angle / velocity.norm() / intervals;
  plan.pitch.assign(intervals, plan.initial_pitch);
  plan.roll_sum_rate.assign(intervals, roll_sum);
  plan.wrist_rate.assign(intervals, 0.0);
  const Eigen::Matrix3d flange_from_hand = geometry::rotationAboutZ(plan.initial_wrist);
  Eigen::Quaterniond knot = start;
  plan.object_in_flange.push_back(knot);
  for (int k = 0; k < intervals; ++k) {
    const Eigen::Matrix3d step =
        geometry::expMap<double>(Eigen::Vector3d(plan.interval * velocity));
    knot = Eigen::Quaterniond(flange_from_hand * step * flange_from_hand.transpose() *
                              knot.toRotationMatrix());
    plan.object_in_flange.push_back(knot);
  }
  return plan;
}

TEST(ReorientationStart, TheSceneHasAnEmptyMapAndALeverFarAboveTheFingersOne) {
  // The premise of the tests below, measured: one roll period's turn of the true object gives
  // the lever it rolls with.
  CornerGrasp scene;
  const robot::SensorFrame& frame = scene.grasper().latest();
  ASSERT_GT(frame.tactile[robot::index(robot::Side::kLeft)].contactPixelCount(), 0);
  ASSERT_EQ(frame.tactile[robot::index(robot::Side::kRight)].contactPixelCount(), 0);
  ASSERT_FALSE(measuredHalfSeparation(scene.grasper().model(), frame));
  const double guess = scene.fingerLever();
  const Eigen::Quaterniond before = scene.truth();
  robot::JointRates rates;
  rates.roll = {1.0, 1.0};
  scene.grasper().commandJointRates(rates);
  scene.grasper().step(0.01);
  const double turn = scene.truth().angularDistance(before);
  const double lever = scene.grasper().model().roller_radius * 0.5 * 0.02 / turn;
  std::cout << "lever from the fingers " << guess << " m, from the motion " << lever << " m\n";
  EXPECT_GT(lever, 1.4 * guess);
}

TEST(ReorientationStart, APlanMadeWithTheFingersLeverIsFollowedFromItsFirstPeriods) {
  CornerGrasp scene;
  const ReorientationPlan plan =
      rollOnly(scene.grasper().model(), scene.truth(), scene.grasper().latest().joints,
               scene.fingerLever(), 0.6, 20);
  ReorientationExecution execution{GripperKinematics(scene.grasper().model())};
  execution.start(scene.grasper(), plan);
  // rad, over the first five control periods: while the lever is learnt from the motion
  double worst_early = 0.0;
  int ticks = 0;
  while (!isFinished(execution.tick(scene.truth()))) {
    const double error =
        scene.truth().angularDistance(plan.orientationAt(execution.report().motion_seconds));
    if (execution.report().seconds <= 0.05 + 1e-9) worst_early = std::max(worst_early, error);
    ASSERT_LT(++ticks, 10000) << "does not end";
  }
  const ReorientationExecutionReport& report = execution.report();
  std::cout << report.reason << "; in the first 0.05 s at most " << worst_early / kDeg
            << " deg from the plan\n";
  // Rolling at the plan's rate with the fingers' lever, the object falls 40 % of the planned
  // turn behind per period, 1.4 degrees, until the motion shows the lever: 3.2 degrees behind
  // by 0.05 s (on the canonical objects, levers 2-3 times the fingers' one pass the replan
  // threshold within three periods).
  EXPECT_LT(worst_early, 0.5 * kDeg);
  ASSERT_EQ(report.result, ReorientationExecutionResult::kCompleted) << report.reason;
  EXPECT_LT(report.final_error, 1.0 * kDeg);
  EXPECT_GT(report.unmeasured_lever_ticks, 0);
}

TEST(ReorientationStart, TheMotionReachesItsTargetWithTheFirstPlan) {
  // The mission's path: plan with the lever the fingers give (no contact in a map), follow.
  CornerGrasp scene;
  const Eigen::Quaterniond start = scene.truth();
  const Eigen::Quaterniond target = Eigen::Quaterniond(
      geometry::rotationAboutZ(0.3) * geometry::expMap<double>(Eigen::Vector3d(0.0, -0.5, 0.0)) *
      start.toRotationMatrix());
  ReorientationMotion motion(scene.grasper().model());
  motion.start(scene.grasper(), target, start, scene.fingerLever());
  int ticks = 0;
  while (!isFinished(motion.tick(scene.truth())))
    ASSERT_LT(++ticks, 100000) << "does not end";
  const ReorientationMotionReport& report = motion.report();
  std::cout << report.reason << "\n";
  ASSERT_EQ(report.result, ReorientationMotionResult::kReached) << report.reason;
  EXPECT_EQ(report.plans, 1);
  EXPECT_LT(scene.truth().angularDistance(target), ReorientationMotionOptions{}.goal_tolerance);
}

TEST(ReorientationStart, TheTrackerFollowsAtMostTheRollingItIsAllowedPerPeriod) {
  const robot::GripperModel model;
  const robot::JointVector joints = robot::JointVector::Zero();
  const double lever = 0.015;
  const ReorientationPlan plan =
      rollOnly(model, Eigen::Quaterniond::Identity(), joints, lever, 0.5, 10);
  PlanTracker tracker{GripperKinematics(model)};
  tracker.start(plan);
  const double period = 0.01;
  const double full_turn =
      rollingVelocity(0.0, plan.roll_sum_rate[0], model.roller_radius, lever).norm() * period;
  const TrackingCommand free = tracker.update(plan.object_in_flange[0], joints, lever, period);
  EXPECT_DOUBLE_EQ(free.time_scale, 1.0);
  const TrackingCommand capped =
      tracker.update(plan.object_in_flange[0], joints, lever, period, 0.1 * full_turn);
  EXPECT_NEAR(capped.time_scale, 0.1, 1e-12);
  EXPECT_NEAR(capped.rates.roll[0], 0.1 * free.rates.roll[0], 1e-12);
  // A cap above the plan's turn changes nothing.
  EXPECT_DOUBLE_EQ(
      tracker.update(plan.object_in_flange[0], joints, lever, period, 2.0 * full_turn).time_scale,
      1.0);
  EXPECT_THROW((void)tracker.update(plan.object_in_flange[0], joints, lever, period, 0.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace tactex::control
