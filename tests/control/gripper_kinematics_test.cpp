#include "tactex/control/gripper_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tactex/geometry/so3.hpp"

namespace tactex::control {
namespace {

robot::JointVector jointsWithPitch(double left, double right, double wrist = 0.3) {
  robot::JointVector joints = robot::JointVector::Zero();
  joints[robot::kWrist] = wrist;
  joints[robot::kLeftPitch] = left;
  joints[robot::kRightPitch] = right;
  return joints;
}

Eigen::Vector3d randomVector(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> uniform(-scale, scale);
  return {uniform(rng), uniform(rng), uniform(rng)};
}

TEST(GripperKinematics, InverseThenForwardReproducesTheRequestAwayFromSingularities) {
  const robot::GripperModel model;
  const GripperKinematics kinematics(model);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pitch(-1.2, 1.2);
  std::uniform_real_distribution<double> separation(0.008, 0.03);
  for (int trial = 0; trial < 500; ++trial) {
    const double p = pitch(rng);
    const robot::JointVector joints = jointsWithPitch(p, p);
    const double d = separation(rng);
    const Eigen::Vector3d wanted = randomVector(rng, 3.0);
    const InverseKinematicsResult result = kinematics.inverse(wanted, joints, d, true);
    // The lead's forward map is the reference, not this class's own Jacobian.
    const Eigen::Vector3d forward = model.objectAngularVelocity(joints, result.rates, d, true);
    EXPECT_LT((forward - wanted).norm(), 1e-9) << "pitch " << p << " d " << d;
    EXPECT_FALSE(result.damped);
    EXPECT_DOUBLE_EQ(result.rates.roll[0], result.rates.roll[1]);
    EXPECT_DOUBLE_EQ(result.rates.pitch[0], result.rates.pitch[1]);
  }
}

TEST(GripperKinematics, ForwardThenInverseRecoversSymmetricRates) {
  const robot::GripperModel model;
  const GripperKinematics kinematics(model);
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const robot::JointVector joints = jointsWithPitch(0.4, 0.4);
    const Eigen::Vector3d u = randomVector(rng, 2.0);
    robot::JointRates rates;
    rates.roll = {u[0], u[0]};
    rates.pitch = {u[1], u[1]};
    rates.wrist = u[2];
    const Eigen::Vector3d omega = model.objectAngularVelocity(joints, rates, 0.02, true);
    const InverseKinematicsResult back = kinematics.inverse(omega, joints, 0.02, true);
    EXPECT_NEAR(back.rates.roll[0], u[0], 1e-9);
    EXPECT_NEAR(back.rates.pitch[0], u[1], 1e-9);
    EXPECT_NEAR(back.rates.wrist, u[2], 1e-9);
  }
}

TEST(GripperKinematics, PressedObjectIgnoresPitchAndKeepsTheReachablePlaneExact) {
  const robot::GripperModel model;
  const GripperKinematics kinematics(model);
  const robot::JointVector joints = jointsWithPitch(0.2, 0.2);
  // Reachable while pressed: the roller axis and the wrist axis only.
  const Eigen::Vector3d wanted =
      1.3 * robot::GripperModel::rollerAxis(0.2) + 0.7 * Eigen::Vector3d::UnitZ();
  const InverseKinematicsResult result = kinematics.inverse(wanted, joints, 0.015, false);
  EXPECT_EQ(result.rates.pitch[0], 0.0);
  EXPECT_LT((model.objectAngularVelocity(joints, result.rates, 0.015, false) - wanted).norm(),
            1e-9);
}

TEST(GripperKinematics, SingularPitchGivesFiniteBoundedRates) {
  const robot::GripperModel model;
  const GripperKinematics kinematics(model);
  const double d = 0.02;
  for (double p : {M_PI / 2, -M_PI / 2, M_PI / 2 - 1e-9, M_PI / 2 - 1e-4, -M_PI / 2 + 1e-6}) {
    const robot::JointVector joints = jointsWithPitch(p, p);
    // y is the direction lost when the roller axis lines up with the wrist axis.
    const Eigen::Vector3d wanted(0.5, 2.0, 1.0);
    const InverseKinematicsResult result = kinematics.inverse(wanted, joints, d, true);
    ASSERT_TRUE(std::isfinite(result.rates.wrist));
    ASSERT_TRUE(std::isfinite(result.rates.roll[0]));
    ASSERT_TRUE(std::isfinite(result.rates.pitch[0]));
    EXPECT_TRUE(result.damped);
    // Damping bounds every gain by 1 / (2 max_damping) in normalised units: with a column
    // scale of at least r / 2d this caps the roll sum at |w| / (2 * 0.05 * r / 2d).
    const double bound = wanted.norm() / (2.0 * 0.05 * model.roller_radius / (2.0 * d));
    EXPECT_LE(std::abs(2.0 * result.rates.roll[0]), bound + 1e-9);
    // The grasp-axis part is still delivered exactly by the pitch twist.
    EXPECT_NEAR(result.achieved_velocity.x(), 0.5, 1e-9);
    EXPECT_LT(
        (result.achieved_velocity - model.objectAngularVelocity(joints, result.rates, d, true))
            .norm(),
        1e-12);
  }
}

TEST(GripperKinematics, RatesAreContinuousThroughTheSingularity) {
  const GripperKinematics kinematics{robot::GripperModel{}};
  const Eigen::Vector3d wanted(0.1, 0.3, 0.8);
  double previous_wrist = 0.0;
  bool first = true;
  for (double p = M_PI / 2 - 0.2; p <= M_PI / 2 + 1e-12; p += 1e-3) {
    const auto result = kinematics.inverse(wanted, jointsWithPitch(p, p), 0.02, true);
    if (!first) {
      EXPECT_LT(std::abs(result.rates.wrist - previous_wrist), 0.2) << p;
    }
    previous_wrist = result.rates.wrist;
    first = false;
  }
}

TEST(GripperKinematics, ScaleToLimitsKeepsDirection) {
  const robot::GripperModel model;
  const GripperKinematics kinematics(model);
  robot::JointRates rates;
  rates.wrist = 2.0 * model.limits.wrist_rate_max;
  rates.roll = {0.5, 0.5};
  const double factor = kinematics.scaleToLimits(rates);
  EXPECT_NEAR(factor, 0.5, 1e-12);
  EXPECT_NEAR(rates.wrist, model.limits.wrist_rate_max, 1e-12);
  EXPECT_NEAR(rates.roll[0], 0.25, 1e-12);
}

TEST(GripperKinematics, RejectsBadInput) {
  const GripperKinematics kinematics{robot::GripperModel{}};
  const robot::JointVector joints = jointsWithPitch(0, 0);
  EXPECT_THROW((void)kinematics.inverse(Eigen::Vector3d(NAN, 0, 0), joints, 0.02, true),
               std::invalid_argument);
  EXPECT_THROW((void)kinematics.inverse(Eigen::Vector3d::UnitX(), joints, 0.0, true),
               std::invalid_argument);
}

TEST(OrientationOdometry, IntegratesPiecewiseConstantRatesExactly) {
  const robot::GripperModel model;
  OrientationOdometry odometry(model);
  robot::JointVector joints = jointsWithPitch(0.5, 0.5, 0.1);
  const Eigen::Quaterniond start(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  odometry.reset(start, joints, 0.0);
  // Roll at constant pitch for 1 s, then turn the wrist: both have closed forms.
  const double d = 0.02;
  const double roll_rate = 1.5;
  const double dt = 0.01;
  for (int k = 1; k <= 100; ++k) {
    joints[robot::kLeftRoll] += roll_rate * dt;
    joints[robot::kRightRoll] += roll_rate * dt;
    odometry.update(joints, k * dt, d, true);
  }
  joints[robot::kWrist] += 0.7;
  odometry.update(joints, 1.01, d, true);
  const double angle = -(model.roller_radius / (2 * d)) * 2.0 * roll_rate * 1.0;
  const Eigen::Matrix3d hand_from_flange = geometry::rotationAboutZ(-0.1);
  const Eigen::Matrix3d expected =
      geometry::rotationAboutZ(0.8) *
      Eigen::AngleAxisd(angle, robot::GripperModel::rollerAxis(0.5)).toRotationMatrix() *
      hand_from_flange * start.toRotationMatrix();
  EXPECT_LT(geometry::angularDistance(odometry.objectInFlange().toRotationMatrix(), expected),
            1e-9);
}

TEST(OrientationOdometry, RejectsTimeGoingBackAndKeepsState) {
  OrientationOdometry odometry{robot::GripperModel{}};
  robot::JointVector joints = robot::JointVector::Zero();
  odometry.reset(Eigen::Quaterniond::Identity(), joints, 1.0);
  joints[robot::kLeftRoll] = 1.0;
  EXPECT_THROW(odometry.update(joints, 0.5, 0.02, true), std::invalid_argument);
  EXPECT_LT(odometry.objectInFlange().angularDistance(Eigen::Quaterniond::Identity()), 1e-15);
}

}  // namespace
}  // namespace tactex::control
