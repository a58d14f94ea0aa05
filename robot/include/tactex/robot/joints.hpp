// The gripper's seven joints and the rate command that drives them.
#pragma once

#include <Eigen/Core>
#include <array>

namespace tactex::robot {

// The two fingers. Left sits at negative x of the hand frame, right at positive x.
enum class Side : int { kLeft = 0, kRight = 1 };

constexpr std::array<Side, 2> kBothSides{Side::kLeft, Side::kRight};

constexpr int index(Side side) {
  return static_cast<int>(side);
}

// +1 for the right finger, -1 for the left: the side of the grasp axis a finger is on.
constexpr double sign(Side side) {
  return side == Side::kRight ? 1.0 : -1.0;
}

// Order of the joint vector X in R^7 the gripper reports.
enum JointIndex : int {
  kWrist = 0,        // rad, revolute about the approach axis (hand z)
  kLeftFinger = 1,   // m, prismatic, positive opens (see GripperModel::finger_offset)
  kRightFinger = 2,  // m
  kLeftPitch = 3,    // rad, roller axis turned about the grasp axis (hand x)
  kRightPitch = 4,   // rad
  kLeftRoll = 5,     // rad, unwrapped, right-handed about the roller's own axis
  kRightRoll = 6,    // rad
  kJointCount = 7
};

using JointVector = Eigen::Matrix<double, kJointCount, 1>;

constexpr JointIndex fingerJoint(Side side) {
  return side == Side::kLeft ? kLeftFinger : kRightFinger;
}
constexpr JointIndex pitchJoint(Side side) {
  return side == Side::kLeft ? kLeftPitch : kRightPitch;
}
constexpr JointIndex rollJoint(Side side) {
  return side == Side::kLeft ? kLeftRoll : kRightRoll;
}

// Velocity command for the revolute joints, held until the next command (rad/s).
struct JointRates {
  double wrist = 0.0;
  std::array<double, 2> pitch{0.0, 0.0};  // indexed by index(Side)
  std::array<double, 2> roll{0.0, 0.0};
};

}  // namespace tactex::robot
