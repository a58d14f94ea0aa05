#include "tactex/control/gripper_kinematics.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "tactex/geometry/so3.hpp"

namespace tactex::control {
namespace {

void requirePositive(double value, const char* what) {
  if (!std::isfinite(value) || value <= 0.0) {
    std::ostringstream message;
    message << what << " must be finite and positive, got " << value;
    throw std::invalid_argument(message.str());
  }
}

void requireFinite(const robot::JointVector& joints, const char* what) {
  for (int i = 0; i < robot::kJointCount; ++i) {
    if (!std::isfinite(joints[i])) {
      std::ostringstream message;
      message << what << ": joint " << i << " is not finite (" << joints[i] << ")";
      throw std::invalid_argument(message.str());
    }
  }
}

}  // namespace

GripperKinematics::GripperKinematics(robot::GripperModel model, InverseKinematicsOptions options)
    : model_(std::move(model)), options_(options) {
  model_.validate();
  requirePositive(options_.singular_threshold, "InverseKinematicsOptions::singular_threshold");
  requirePositive(options_.max_damping, "InverseKinematicsOptions::max_damping");
}

RateJacobian GripperKinematics::jacobian(const robot::JointVector& joints, double half_separation,
                                         bool pitch_drags_object) const {
  requirePositive(half_separation, "half_separation");
  RateJacobian j;
  // Both rollers roll at half the sum, each about its own axis (the axes differ when the
  // pitches do), so the column is the mean of the two axes.
  const Eigen::Vector3d mean_axis =
      0.5 * (robot::GripperModel::rollerAxis(joints[robot::kLeftPitch]) +
             robot::GripperModel::rollerAxis(joints[robot::kRightPitch]));
  j.col(0) = -(model_.roller_radius / (2.0 * half_separation)) * mean_axis;
  j.col(1) = Eigen::Vector3d(pitch_drags_object ? 1.0 : 0.0, 0.0, 0.0);
  j.col(2) = Eigen::Vector3d::UnitZ();
  return j;
}

InverseKinematicsResult GripperKinematics::inverse(const Eigen::Vector3d& object_velocity_hand,
                                                   const robot::JointVector& joints,
                                                   double half_separation,
                                                   bool pitch_drags_object) const {
  if (!object_velocity_hand.allFinite()) {
    throw std::invalid_argument("GripperKinematics::inverse: desired velocity is not finite");
  }
  requireFinite(joints, "GripperKinematics::inverse");
  const RateJacobian j = jacobian(joints, half_separation, pitch_drags_object);

  // Normalising the columns makes the singular values comparable between rolling (scaled by
  // r / 2d) and the unit pitch and wrist columns, so one threshold fits every grasp width.
  Eigen::Vector3d scale = j.colwise().norm().transpose();
  for (int i = 0; i < 3; ++i)
    scale[i] = scale[i] > 0.0 ? scale[i] : 1.0;
  const Eigen::Matrix3d normalised = j * scale.cwiseInverse().asDiagonal();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd;
  svd.compute(normalised, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d singular_values = svd.singularValues();

  // Selectively damped pseudo-inverse: a singular value at or above the threshold is inverted
  // exactly; below it the damping grows smoothly to max_damping at zero, so the gain
  // sigma / (sigma^2 + lambda^2) stays bounded and vanishes for a lost direction.
  InverseKinematicsResult result;
  const Eigen::Vector3d projected = svd.matrixU().transpose() * object_velocity_hand;
  Eigen::Vector3d gains = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const double sigma = singular_values[i];
    double lambda_squared = 0.0;
    if (sigma < options_.singular_threshold) {
      const double ratio = sigma / options_.singular_threshold;
      lambda_squared = options_.max_damping * options_.max_damping * (1.0 - ratio * ratio);
      result.damped = true;
    }
    const double denominator = sigma * sigma + lambda_squared;
    gains[i] = denominator > 0.0 ? sigma / denominator : 0.0;
  }
  result.smallest_singular_value = singular_values[2];
  const Eigen::Vector3d normalised_rates = svd.matrixV() * gains.cwiseProduct(projected);
  const Eigen::Vector3d rates = normalised_rates.cwiseQuotient(scale);

  result.rates.roll = {0.5 * rates[0], 0.5 * rates[0]};
  result.rates.pitch = {rates[1], rates[1]};
  result.rates.wrist = rates[2];
  result.achieved_velocity = j * rates;
  return result;
}

double GripperKinematics::scaleToLimits(robot::JointRates& rates) const {
  const robot::JointLimits& limits = model_.limits;
  double largest_ratio = std::abs(rates.wrist) / limits.wrist_rate_max;
  for (robot::Side side : robot::kBothSides) {
    largest_ratio =
        std::max(largest_ratio, std::abs(rates.pitch[robot::index(side)]) / limits.pitch_rate_max);
    largest_ratio =
        std::max(largest_ratio, std::abs(rates.roll[robot::index(side)]) / limits.roll_rate_max);
  }
  if (!std::isfinite(largest_ratio)) {
    throw std::invalid_argument("GripperKinematics::scaleToLimits: rates are not finite");
  }
  const double factor = largest_ratio > 1.0 ? 1.0 / largest_ratio : 1.0;
  // The clamp only removes rounding: after scaling every rate is within its limit up to an
  // ulp, and a gripper rejects even that.
  rates.wrist = std::clamp(rates.wrist * factor, -limits.wrist_rate_max, limits.wrist_rate_max);
  for (int i = 0; i < 2; ++i) {
    rates.pitch[i] =
        std::clamp(rates.pitch[i] * factor, -limits.pitch_rate_max, limits.pitch_rate_max);
    rates.roll[i] = std::clamp(rates.roll[i] * factor, -limits.roll_rate_max, limits.roll_rate_max);
  }
  return factor;
}

OrientationOdometry::OrientationOdometry(robot::GripperModel model) : model_(std::move(model)) {
  model_.validate();
}

void OrientationOdometry::reset(const Eigen::Quaterniond& object_in_flange,
                                const robot::JointVector& joints, double time) {
  requireFinite(joints, "OrientationOdometry::reset");
  if (!object_in_flange.coeffs().allFinite() || !std::isfinite(time)) {
    throw std::invalid_argument("OrientationOdometry::reset: orientation or time not finite");
  }
  joints_ = joints;
  time_ = time;
  const Eigen::Matrix3d hand_from_flange = geometry::rotationAboutZ(-joints[robot::kWrist]);
  object_in_hand_ = Eigen::Quaterniond(hand_from_flange * object_in_flange.normalized());
}

void OrientationOdometry::update(const robot::JointVector& joints, double time,
                                 double half_separation, bool pitch_drags_object) {
  requireFinite(joints, "OrientationOdometry::update");
  requirePositive(half_separation, "OrientationOdometry::update: half_separation");
  const double dt = time - time_;
  if (!std::isfinite(time) || dt <= 0.0) {
    std::ostringstream message;
    message << "OrientationOdometry::update: time " << time << " does not follow " << time_;
    throw std::invalid_argument(message.str());
  }
  // The wrist reading places the hand directly, so only rolling and pitch drag are integrated
  // (relative to the hand).
  const Eigen::Vector3d rotation =
      model_.objectRotationBetween(joints_, joints, half_separation, pitch_drags_object);
  const Eigen::Matrix3d increment = geometry::expMap<double>(rotation);
  object_in_hand_ = Eigen::Quaterniond(increment * object_in_hand_.toRotationMatrix());
  object_in_hand_.normalize();
  joints_ = joints;
  time_ = time;
}

Eigen::Quaterniond OrientationOdometry::objectInFlange() const {
  return Eigen::Quaterniond(geometry::rotationAboutZ(joints_[robot::kWrist]) *
                            object_in_hand_.toRotationMatrix());
}

}  // namespace tactex::control
