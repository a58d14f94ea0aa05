#include "tactex/control/reorientation_plan.hpp"

#include <algorithm>
#include <cmath>

#include "tactex/geometry/so3.hpp"

namespace tactex::control {

Eigen::Vector3d rollingVelocity(double pitch, double roll_sum_rate, double roller_radius,
                                double half_separation) {
  return -(roller_radius / (2.0 * half_separation)) * roll_sum_rate *
         robot::GripperModel::rollerAxis(pitch);
}

std::vector<int> ReorientationPlan::pitchChanges(double tolerance) const {
  std::vector<int> changes;
  double previous = initial_pitch;
  for (int k = 0; k < intervalCount(); ++k) {
    if (std::abs(pitch[k] - previous) > tolerance) changes.push_back(k);
    previous = pitch[k];
  }
  return changes;
}

robot::JointRates ReorientationPlan::rates(int interval_index) const {
  robot::JointRates command;
  const double half = 0.5 * roll_sum_rate.at(interval_index);
  command.roll = {half, half};
  command.wrist = wrist_rate.at(interval_index);
  return command;
}

Eigen::Quaterniond ReorientationPlan::orientationAt(double elapsed) const {
  if (intervalCount() == 0 || interval <= 0.0) return object_in_flange.front();
  const double clamped = std::clamp(elapsed, 0.0, motionDuration());
  const int k = std::min(static_cast<int>(clamped / interval), intervalCount() - 1);
  const double into = clamped - k * interval;
  // Flange <- object = Rz(wrist) * hand <- object; rolling acts on the hand-relative part.
  const double wrist_at_knot = wristAt(k * interval);
  const Eigen::Matrix3d hand_from_object =
      geometry::rotationAboutZ(-wrist_at_knot) * object_in_flange[k].toRotationMatrix();
  const Eigen::Matrix3d rolled =
      geometry::expMap<double>(
          into * rollingVelocity(pitch[k], roll_sum_rate[k], roller_radius, half_separation)) *
      hand_from_object;
  return Eigen::Quaterniond(geometry::rotationAboutZ(wristAt(clamped)) * rolled);
}

double ReorientationPlan::wristAt(double elapsed) const {
  double wrist = initial_wrist;
  double remaining = std::clamp(elapsed, 0.0, motionDuration());
  for (int k = 0; k < intervalCount() && remaining > 0.0; ++k) {
    const double step = std::min(interval, remaining);
    wrist += wrist_rate[k] * step;
    remaining -= step;
  }
  return wrist;
}

}  // namespace tactex::control
