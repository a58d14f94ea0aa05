#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/planning_support.hpp"
#include "tactex/control/plan_tracker.hpp"
#include "tactex/control/reorientation_planner.hpp"
#include "tactex/control/velocity_controller.hpp"
#include "tactex/geometry/so3.hpp"

namespace tactex::control {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The object in a grasp, moved by the robot's own forward map; a share of the commanded roll
// slips (is not transmitted), so joint odometry would drift and only feedback closes the gap.
struct RollingGrasp {
  robot::GripperModel model;
  robot::JointVector joints = robot::JointVector::Zero();
  Eigen::Matrix3d object_in_hand = Eigen::Matrix3d::Identity();
  double half_separation = 0.02;
  double slip = 0.0;

  Eigen::Quaterniond objectInFlange() const {
    return Eigen::Quaterniond(geometry::rotationAboutZ(joints[robot::kWrist]) * object_in_hand);
  }
  void step(const robot::JointRates& rates, double dt) {
    robot::JointRates transmitted = rates;
    transmitted.wrist = 0.0;
    for (double& roll : transmitted.roll)
      roll *= 1.0 - slip;
    const Eigen::Vector3d velocity =
        model.objectAngularVelocity(joints, transmitted, half_separation, true);
    object_in_hand = geometry::expMap<double>(velocity * dt) * object_in_hand;
    joints[robot::kWrist] += rates.wrist * dt;
    for (robot::Side side : robot::kBothSides) {
      joints[robot::pitchJoint(side)] += rates.pitch[robot::index(side)] * dt;
      joints[robot::rollJoint(side)] += rates.roll[robot::index(side)] * dt;
    }
  }
  void pressAndPitch(double pitch) {  // pressed: the object stays put
    joints[robot::kLeftPitch] = joints[robot::kRightPitch] = pitch;
  }
};

void expectWithinRateLimits(const robot::JointRates& rates, const robot::JointLimits& limits) {
  EXPECT_LE(std::abs(rates.wrist), limits.wrist_rate_max + 1e-12);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LE(std::abs(rates.roll[i]), limits.roll_rate_max + 1e-12);
    EXPECT_LE(std::abs(rates.pitch[i]), limits.pitch_rate_max + 1e-12);
  }
}

Eigen::Quaterniond randomOrientation(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  return Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
}

TEST(VelocityController, DrivesRandomOrientationsToTheTargetUnderSlip) {
  const robot::GripperModel model;
  const VelocityController controller{GripperKinematics(model)};
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    RollingGrasp grasp;
    grasp.slip = trial % 2 == 0 ? 0.0 : 0.3;
    grasp.object_in_hand = randomOrientation(rng).toRotationMatrix();
    const Eigen::Quaterniond target = randomOrientation(rng);
    bool converged = false;
    for (int tick = 0; tick < 3000 && !converged; ++tick) {
      const VelocityCommand command =
          controller.update(grasp.objectInFlange(), target, grasp.joints, grasp.half_separation);
      converged = command.converged;
      expectWithinRateLimits(command.rates, model.limits);
      grasp.step(command.rates, 0.01);
      ASSERT_LE(grasp.joints[robot::kLeftPitch], model.limits.pitch_max + 0.02);
      ASSERT_GE(grasp.joints[robot::kLeftPitch], model.limits.pitch_min - 0.02);
    }
    EXPECT_TRUE(converged) << "trial " << trial;
    EXPECT_LT(grasp.objectInFlange().angularDistance(target), 3.0 * kDeg);
  }
}

TEST(PlanTracker, FollowsAPlanThroughSlipWithPressesAndReplans) {
  const robot::GripperModel model;
  const GripperKinematics kinematics(model);
  const ReorientationPlanner planner(model);
  PlanTracker tracker(kinematics);
  const VelocityController finisher(kinematics);
  std::mt19937_64 rng(9);
  int replans = 0;
  for (int trial = 0; trial < 3; ++trial) {
    RollingGrasp grasp;
    grasp.slip = 0.15;
    grasp.object_in_hand = randomOrientation(rng).toRotationMatrix();
    ReorientationRequest request;
    request.start = grasp.objectInFlange();
    request.target = randomOrientation(rng);
    request.joints = grasp.joints;
    ReorientationPlan plan = testing::planOrThrow(planner, request);
    tracker.start(plan);
    for (int tick = 0; tick < 5000; ++tick) {
      const TrackingCommand command = tracker.update(grasp.objectInFlange(), grasp.joints);
      if (command.finished) break;
      if (command.replan) {
        request.start = grasp.objectInFlange();
        request.joints = grasp.joints;
        plan = testing::planOrThrow(planner, request, &tracker.plan());
        tracker.start(plan);
        ++replans;
        continue;
      }
      if (command.press_to_pitch) {
        grasp.pressAndPitch(*command.press_to_pitch);
        continue;
      }
      expectWithinRateLimits(command.rates, model.limits);
      grasp.step(command.rates, 0.01);
      tracker.advance(0.01);
    }
    // The plan ends within the replan threshold; closed-loop control takes the rest.
    EXPECT_LT(grasp.objectInFlange().angularDistance(request.target), 6.0 * kDeg);
    for (int tick = 0; tick < 1000; ++tick) {
      const VelocityCommand command = finisher.update(grasp.objectInFlange(), request.target,
                                                      grasp.joints, grasp.half_separation);
      if (command.converged) break;
      grasp.step(command.rates, 0.01);
    }
    EXPECT_LT(grasp.objectInFlange().angularDistance(request.target), 3.0 * kDeg)
        << "trial " << trial;
  }
  // 15 % slip cannot be absorbed by feedback alone on every plan.
  EXPECT_GT(replans, 0);
}

// Follows `plan` on `grasp` with the tracker given `lever` (m) each tick and the control
// period, the clock advanced by the command's time scale, presses done at once. Returns the
// largest tracking error while rolling, and how much plan time it took.
struct TrackedRun {
  double largest_error = 0.0;
  double seconds = 0.0;
  bool drifted = false;
  bool stopped_before_each_press = true;
};
TrackedRun trackWithLever(const robot::GripperModel& model, const ReorientationPlan& plan,
                          RollingGrasp& grasp, double lever) {
  PlanTracker tracker{GripperKinematics(model)};
  tracker.start(plan);
  TrackedRun run;
  constexpr double kPeriod = 0.01;
  for (int tick = 0; tick < 5000; ++tick) {
    const TrackingCommand command =
        tracker.update(grasp.objectInFlange(), grasp.joints, lever, kPeriod);
    if (command.finished) break;
    if (command.replan) {
      run.drifted = true;
      break;
    }
    if (command.press_to_pitch) {
      // The clock stopped where the press is due: at the start of the press's interval.
      const double boundary = command.interval * plan.interval;
      run.stopped_before_each_press =
          run.stopped_before_each_press && std::abs(tracker.elapsed() - boundary) < 1e-9;
      grasp.pressAndPitch(*command.press_to_pitch);
      continue;
    }
    EXPECT_GE(command.time_scale, 0.0);
    EXPECT_LE(command.time_scale, 1.0);
    expectWithinRateLimits(command.rates, model.limits);
    grasp.step(command.rates, kPeriod);
    tracker.advance(kPeriod * command.time_scale);
    run.seconds += kPeriod;
    run.largest_error = std::max(run.largest_error, command.tracking_error);
  }
  EXPECT_LE(tracker.elapsed(), plan.motionDuration() + 1e-9);
  return run;
}

// The object's lever is half again what the plan assumed (a non-round object turned to a
// wider section). Fed the lever it has, the feedforward keeps the plan's path: the rolling it
// asks for is 1.5 x the plan's, beyond the limits wherever the (time-optimal) plan rolls near
// them, so the plan's clock runs slower than real time there. What is left is the tick that
// straddles an interval boundary (one interval's rate for the whole period), which the
// feedback removes again. Fed the plan's lever instead, the object turns two thirds as fast as
// planned and drifts away.
TEST(PlanTracker, TheMeasuredLeverKeepsThePlansPathAndSlowsItsClock) {
  const robot::GripperModel model;
  const ReorientationPlanner planner(model);
  std::mt19937_64 rng(31);
  for (int trial = 0; trial < 3; ++trial) {
    RollingGrasp grasp;
    grasp.half_separation = 0.03;
    grasp.object_in_hand = randomOrientation(rng).toRotationMatrix();
    ReorientationRequest request;
    request.start = grasp.objectInFlange();
    request.target = randomOrientation(rng);
    request.half_separation = 0.02;
    const ReorientationPlan plan = testing::planOrThrow(planner, request);
    RollingGrasp blind = grasp;
    const TrackedRun run = trackWithLever(model, plan, grasp, grasp.half_separation);
    EXPECT_FALSE(run.drifted) << "trial " << trial;
    EXPECT_TRUE(run.stopped_before_each_press) << "trial " << trial;
    EXPECT_LT(run.largest_error, 1.0 * kDeg) << "trial " << trial;
    EXPECT_GT(run.seconds, plan.motionDuration() + 0.01) << "trial " << trial;
    EXPECT_LT(grasp.objectInFlange().angularDistance(request.target), 1.0 * kDeg)
        << "trial " << trial;
    const TrackedRun with_plan_lever = trackWithLever(model, plan, blind, plan.half_separation);
    EXPECT_TRUE(with_plan_lever.drifted) << "trial " << trial;
  }
}

TEST(PlanTracker, RejectsAnEmptyPlan) {
  PlanTracker tracker{GripperKinematics(robot::GripperModel{})};
  EXPECT_THROW(tracker.start(ReorientationPlan{}), std::invalid_argument);
}

}  // namespace
}  // namespace tactex::control
