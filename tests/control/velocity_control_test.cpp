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

TEST(PlanTracker, RejectsAnEmptyPlan) {
  PlanTracker tracker{GripperKinematics(robot::GripperModel{})};
  EXPECT_THROW(tracker.start(ReorientationPlan{}), std::invalid_argument);
}

}  // namespace
}  // namespace tactex::control
