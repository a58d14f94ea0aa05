// Forward kinematics of the roller grasper from its own geometry and joint readings.
#include "tactex/robot/gripper_model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tactex::robot {
namespace {

void requirePositive(double value, const char* field) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("GripperModel: ") + field + " = " +
                                std::to_string(value) + ", expected a finite value > 0");
  }
}

void requireOrdered(double low, double high, const char* field) {
  if (!(low < high) || !std::isfinite(low) || !std::isfinite(high)) {
    throw std::invalid_argument(std::string("GripperModel: ") + field + " range [" +
                                std::to_string(low) + ", " + std::to_string(high) +
                                "] is empty or not finite");
  }
}

}  // namespace

double TactileSensorGeometry::axialPosition(int col) const {
  return ((col + 0.5) / cols - 0.5) * axial_length;
}

double TactileSensorGeometry::arcAngle(int row) const {
  return ((row + 0.5) / rows - 0.5) * arc_angle;
}

void GripperModel::validate() const {
  requirePositive(roller_radius, "roller_radius");
  requirePositive(roller_length, "roller_length");
  requirePositive(finger_offset, "finger_offset");
  requireOrdered(limits.finger_min, limits.finger_max, "finger");
  requireOrdered(limits.pitch_min, limits.pitch_max, "pitch");
  requirePositive(limits.wrist_rate_max, "limits.wrist_rate_max");
  requirePositive(limits.pitch_rate_max, "limits.pitch_rate_max");
  requirePositive(limits.roll_rate_max, "limits.roll_rate_max");
  if (sensor.cols < 2 || sensor.rows < 2) {
    throw std::invalid_argument("GripperModel: tactile map " + std::to_string(sensor.rows) + " x " +
                                std::to_string(sensor.cols) + " pixels, expected at least 2 x 2");
  }
  requirePositive(sensor.axial_length, "sensor.axial_length");
  requirePositive(sensor.arc_angle, "sensor.arc_angle");
  requirePositive(sensor.gel_thickness, "sensor.gel_thickness");
  if (sensor.axial_length > roller_length) {
    throw std::invalid_argument("GripperModel: sensor.axial_length exceeds roller_length");
  }
  if (sensor.gel_thickness >= roller_radius) {
    throw std::invalid_argument("GripperModel: sensor.gel_thickness must be below roller_radius");
  }
}

Eigen::Vector3d GripperModel::rollerAxis(double pitch) {
  return {0.0, std::cos(pitch), std::sin(pitch)};
}

Eigen::Isometry3d GripperModel::rollerFrame(Side side, const JointVector& joints) const {
  const double s = sign(side);
  const double pitch = joints[pitchJoint(side)];
  const Eigen::Vector3d x_axis(-s, 0.0, 0.0);
  const Eigen::Vector3d y_axis = rollerAxis(pitch);
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  frame.linear().col(0) = x_axis;
  frame.linear().col(1) = y_axis;
  frame.linear().col(2) = x_axis.cross(y_axis);
  frame.translation() = Eigen::Vector3d(s * (finger_offset + joints[fingerJoint(side)]), 0, 0);
  return frame;
}

Eigen::Isometry3d GripperModel::handFrame(const Eigen::Isometry3d& world_from_flange,
                                          const JointVector& joints) {
  return world_from_flange * Eigen::AngleAxisd(joints[kWrist], Eigen::Vector3d::UnitZ());
}

Eigen::Vector3d GripperModel::pixelRay(int row) const {
  const double phi = sensor.arcAngle(row);
  return {std::cos(phi), 0.0, std::sin(phi)};
}

Eigen::Vector3d GripperModel::pixelPoint(int row, int col, double depth) const {
  Eigen::Vector3d point = (roller_radius - depth) * pixelRay(row);
  point.y() = sensor.axialPosition(col);
  return point;
}

double GripperModel::rollerGap(const JointVector& joints) const {
  return 2.0 * finger_offset + joints[kLeftFinger] + joints[kRightFinger] - 2.0 * roller_radius;
}

Eigen::Vector3d GripperModel::objectAngularVelocity(const JointVector& joints,
                                                    const JointRates& rates, double half_separation,
                                                    bool pitch_drags_object) const {
  requirePositive(half_separation, "half_separation");
  // Each roller's surface drags its contact point; with contacts at +-d on the grasp axis the
  // difference of the two contact velocities fixes the rotation perpendicular to that axis.
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();
  for (Side side : kBothSides) {
    const Eigen::Vector3d axis = rollerAxis(joints[pitchJoint(side)]);
    omega -= roller_radius / (2.0 * half_separation) * rates.roll[index(side)] * axis;
  }
  if (pitch_drags_object) {
    omega.x() += 0.5 * (rates.pitch[0] + rates.pitch[1]);
  }
  omega.z() += rates.wrist;
  return omega;
}

Eigen::Vector3d GripperModel::objectRotationBetween(
    const JointVector& before, const JointVector& after, double half_separation,
    bool pitch_drags_object, const std::array<double, 2>& roll_weights) const {
  JointRates increments;
  for (Side side : kBothSides) {
    const int s = index(side);
    increments.pitch[s] = after[pitchJoint(side)] - before[pitchJoint(side)];
    increments.roll[s] = roll_weights[s] * (after[rollJoint(side)] - before[rollJoint(side)]);
  }
  const JointVector middle = 0.5 * (before + after);
  return objectAngularVelocity(middle, increments, half_separation, pitch_drags_object);
}

}  // namespace tactex::robot
