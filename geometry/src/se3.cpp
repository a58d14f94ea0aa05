// Closed-form SE(3) exponential and logarithm (rotation by Rodrigues, translation through the
// left Jacobian V of SO(3)), with series expansions near zero rotation where the closed forms
// divide by vanishing angles.
#include "tactex/geometry/se3.hpp"

#include <cmath>

namespace tactex::geometry {
namespace {

constexpr double kSmallAngle = 1e-6;

// V = I + b W + c W^2 with W = skew(omega), theta = |omega|.
Eigen::Matrix3d leftJacobian(const Eigen::Vector3d& omega) {
  const double theta = omega.norm();
  const Eigen::Matrix3d w = skew(omega);
  if (theta < kSmallAngle) return Eigen::Matrix3d::Identity() + 0.5 * w + w * w / 6.0;
  const double theta2 = theta * theta;
  const double b = (1.0 - std::cos(theta)) / theta2;
  const double c = (theta - std::sin(theta)) / (theta2 * theta);
  return Eigen::Matrix3d::Identity() + b * w + c * w * w;
}

Eigen::Matrix3d inverseLeftJacobian(const Eigen::Vector3d& omega) {
  const double theta = omega.norm();
  const Eigen::Matrix3d w = skew(omega);
  if (theta < kSmallAngle) return Eigen::Matrix3d::Identity() - 0.5 * w + w * w / 12.0;
  const double half = 0.5 * theta;
  const double c = (1.0 - half * std::cos(half) / std::sin(half)) / (theta * theta);
  return Eigen::Matrix3d::Identity() - 0.5 * w + c * w * w;
}

}  // namespace

Eigen::Isometry3d se3Exp(const Vector6d& twist) {
  const Eigen::Vector3d omega = twist.head<3>();
  const double theta = omega.norm();
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  if (theta > 0.0) motion.linear() = Eigen::AngleAxisd(theta, omega / theta).toRotationMatrix();
  motion.translation() = leftJacobian(omega) * twist.tail<3>();
  return motion;
}

Vector6d se3Log(const Eigen::Isometry3d& motion) {
  const Eigen::Vector3d omega = logMap<double>(motion.linear());
  Vector6d twist;
  twist.head<3>() = omega;
  twist.tail<3>() = inverseLeftJacobian(omega) * motion.translation();
  return twist;
}

Matrix6d adjoint(const Eigen::Isometry3d& motion) {
  const Eigen::Matrix3d rotation = motion.linear();
  Matrix6d ad = Matrix6d::Zero();
  ad.topLeftCorner<3, 3>() = rotation;
  ad.bottomRightCorner<3, 3>() = rotation;
  ad.bottomLeftCorner<3, 3>() = skew(motion.translation()) * rotation;
  return ad;
}

Eigen::Isometry3d nearestRigid(const Eigen::Isometry3d& motion) {
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  result.linear() = Eigen::Quaterniond(motion.linear()).normalized().toRotationMatrix();
  result.translation() = motion.translation();
  return result;
}

}  // namespace tactex::geometry
