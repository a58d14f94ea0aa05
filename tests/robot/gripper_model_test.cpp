// Forward kinematics of the roller grasper: frames, pixel geometry and the no-slip rolling map.
#include "tactex/robot/gripper_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace tactex::robot {
namespace {

constexpr double kPi = 3.141592653589793;

JointVector jointsWithPitch(double pitch) {
  JointVector joints = JointVector::Zero();
  joints[kLeftPitch] = pitch;
  joints[kRightPitch] = pitch;
  return joints;
}

TEST(GripperModelTest, DefaultsAreValidAndMatchThePaperGripper) {
  const GripperModel model;
  EXPECT_NO_THROW(model.validate());
  EXPECT_DOUBLE_EQ(model.roller_radius, 0.020);
  EXPECT_DOUBLE_EQ(model.roller_length, 0.050);
  EXPECT_EQ(model.sensor.cols, 64);
  EXPECT_EQ(model.sensor.rows, 32);
}

TEST(GripperModelTest, ValidateNamesTheBadField) {
  GripperModel model;
  model.roller_radius = -1.0;
  try {
    model.validate();
    FAIL() << "a negative roller radius was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("roller_radius"), std::string::npos) << e.what();
  }
}

TEST(GripperModelTest, RollerFramesFaceTheGraspCentreAndAreRotations) {
  const GripperModel model;
  JointVector joints = jointsWithPitch(0.3);
  joints[kLeftFinger] = -0.01;
  joints[kRightFinger] = 0.005;
  for (Side side : kBothSides) {
    const Eigen::Isometry3d frame = model.rollerFrame(side, joints);
    EXPECT_NEAR((frame.linear().transpose() * frame.linear() - Eigen::Matrix3d::Identity()).norm(),
                0.0, 1e-12);
    EXPECT_NEAR(frame.linear().determinant(), 1.0, 1e-12);
    // The inward direction points at the grasp centre from the roller axis.
    const Eigen::Vector3d inward = frame.linear().col(0);
    EXPECT_LT(inward.dot(frame.translation()), 0.0);
    EXPECT_NEAR((frame.linear().col(1) - GripperModel::rollerAxis(0.3)).norm(), 0.0, 1e-12);
  }
  EXPECT_NEAR(model.rollerFrame(Side::kLeft, joints).translation().x(), -0.035, 1e-12);
  EXPECT_NEAR(model.rollerFrame(Side::kRight, joints).translation().x(), 0.050, 1e-12);
  EXPECT_NEAR(model.rollerGap(joints), 0.035 + 0.050 - 0.040, 1e-12);
}

TEST(GripperModelTest, PixelPointsLieOnTheGelAndCoverThePatch) {
  const GripperModel model;
  const auto& sensor = model.sensor;
  for (int row = 0; row < sensor.rows; ++row) {
    for (int col = 0; col < sensor.cols; ++col) {
      const Eigen::Vector3d surface = model.pixelPoint(row, col, 0.0);
      EXPECT_NEAR(std::hypot(surface.x(), surface.z()), model.roller_radius, 1e-12);
      const Eigen::Vector3d pressed = model.pixelPoint(row, col, 0.001);
      EXPECT_NEAR((surface - pressed).norm(), 0.001, 1e-12);
    }
  }
  // Pixel centres are half a pixel inside the covered length and arc.
  const double pitch = sensor.axial_length / sensor.cols;
  EXPECT_NEAR(sensor.axialPosition(0), -sensor.axial_length / 2 + pitch / 2, 1e-15);
  EXPECT_NEAR(sensor.axialPosition(sensor.cols - 1), sensor.axial_length / 2 - pitch / 2, 1e-15);
  EXPECT_NEAR(sensor.arcAngle(0) + sensor.arcAngle(sensor.rows - 1), 0.0, 1e-15);
}

TEST(GripperModelTest, EqualRollRatesTurnTheObjectAboutTheRollerAxis) {
  const GripperModel model;
  const double d = 0.015;
  JointRates rates;
  rates.roll = {2.0, 2.0};
  for (double pitch : {0.0, 0.4, -1.2}) {
    const Eigen::Vector3d omega =
        model.objectAngularVelocity(jointsWithPitch(pitch), rates, d, true);
    // r / (2d) times the roll-rate sum, opposite to the rollers' own spin.
    const Eigen::Vector3d expected =
        -model.roller_radius / (2 * d) * 4.0 * GripperModel::rollerAxis(pitch);
    EXPECT_NEAR((omega - expected).norm(), 0.0, 1e-12) << "pitch " << pitch;
  }
}

TEST(GripperModelTest, PitchDragsTheObjectOnlyWhenItIsFree) {
  const GripperModel model;
  JointRates rates;
  rates.pitch = {0.5, 0.5};
  rates.wrist = 0.25;
  const JointVector joints = jointsWithPitch(0.0);
  const Eigen::Vector3d free = model.objectAngularVelocity(joints, rates, 0.02, true);
  const Eigen::Vector3d pressed = model.objectAngularVelocity(joints, rates, 0.02, false);
  EXPECT_NEAR((free - Eigen::Vector3d(0.5, 0.0, 0.25)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((pressed - Eigen::Vector3d(0.0, 0.0, 0.25)).norm(), 0.0, 1e-15);
}

TEST(GripperModelTest, AFullRevolutionOfBothRollersTurnsTheObjectByRadiusOverHalfSeparation) {
  const GripperModel model;
  const double d = 0.025;
  JointRates rates;
  rates.roll = {1.0, 1.0};
  const double seconds = 2 * kPi;  // one revolution of each roller at 1 rad/s
  const Eigen::Vector3d omega = model.objectAngularVelocity(jointsWithPitch(0.0), rates, d, true);
  EXPECT_NEAR(omega.norm() * seconds, 2 * kPi * model.roller_radius / d, 1e-12);
}

TEST(GripperModelTest, RejectsANonPositiveHalfSeparation) {
  const GripperModel model;
  EXPECT_THROW((void)model.objectAngularVelocity(JointVector::Zero(), JointRates{}, 0.0, true),
               std::invalid_argument);
}

TEST(GripperModelTest, RotationBetweenReadingsAppliesTheRatesAtTheMidpointPitch) {
  const GripperModel model;
  const double d = 0.02;
  JointVector before = jointsWithPitch(0.2);
  JointVector after = jointsWithPitch(0.6);
  before[kLeftRoll] = 0.1;
  after[kLeftRoll] = 0.4;
  before[kRightRoll] = -0.2;
  after[kRightRoll] = 0.3;
  after[kWrist] = 1.0;  // the wrist turns hand and object together: no relative rotation
  const Eigen::Vector3d rotation = model.objectRotationBetween(before, after, d, true);
  // Rolling of 0.3 + 0.5 rad about the roller axis at the midpoint pitch 0.4, and the common
  // pitch increment 0.4 rad about the grasp axis.
  const Eigen::Vector3d expected =
      -model.roller_radius / (2 * d) * 0.8 * GripperModel::rollerAxis(0.4) +
      Eigen::Vector3d(0.4, 0.0, 0.0);
  EXPECT_NEAR((rotation - expected).norm(), 0.0, 1e-15);
  const Eigen::Vector3d pressed = model.objectRotationBetween(before, after, d, false);
  EXPECT_NEAR((pressed - (expected - Eigen::Vector3d(0.4, 0.0, 0.0))).norm(), 0.0, 1e-15);
}

TEST(GripperModelTest, RollWeightsScaleEachSidesShareOfTheRotation) {
  const GripperModel model;
  const double d = 0.025;
  JointVector before = jointsWithPitch(0.0);
  JointVector after = before;
  after[kLeftRoll] = 0.5;
  after[kRightRoll] = 0.5;
  const Eigen::Vector3d full = model.objectRotationBetween(before, after, d, true);
  const Eigen::Vector3d left_only = model.objectRotationBetween(before, after, d, true, {1.0, 0.0});
  const Eigen::Vector3d half = model.objectRotationBetween(before, after, d, true, {0.5, 0.5});
  EXPECT_NEAR((left_only - 0.5 * full).norm(), 0.0, 1e-15);
  EXPECT_NEAR((half - 0.5 * full).norm(), 0.0, 1e-15);
  EXPECT_NEAR(full.norm(), model.roller_radius / (2 * d) * 1.0, 1e-15);
}

}  // namespace
}  // namespace tactex::robot
