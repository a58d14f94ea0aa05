#include "tactex/control/plan_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tactex/geometry/so3.hpp"

namespace tactex::control {

const robot::ParameterList<PlanTrackerOptions>& PlanTrackerOptions::parameters() {
  using robot::ValueRange;
  using O = PlanTrackerOptions;
  static const robot::ParameterList<O> list = [] {
    robot::ParameterList<O> built("PlanTrackerOptions");
    built
        .real("feedback_gain", &O::feedback_gain, "1/s", ValueRange::nonNegative(),
              "correction rate per radian of tracking error")
        .real("replan_threshold", &O::replan_threshold, "rad", ValueRange::positive(),
              "tracking error that asks for a replan")
        .real("pitch_gain", &O::pitch_gain, "1/s", ValueRange::positive(),
              "servo gain of the small pitch corrections made without a press");
    return built;
  }();
  return list;
}

void PlanTrackerOptions::validate() const {
  parameters().validate(*this);
}

PlanTracker::PlanTracker(GripperKinematics kinematics, PlanTrackerOptions options)
    : kinematics_(kinematics), options_(options) {
  options_.validate();
}

void PlanTracker::start(ReorientationPlan plan) {
  if (plan.intervalCount() == 0 || !(plan.interval > 0.0) ||
      static_cast<int>(plan.object_in_flange.size()) != plan.intervalCount() + 1) {
    throw std::invalid_argument("PlanTracker::start: the plan has no intervals or no states");
  }
  plan_ = std::move(plan);
  elapsed_ = 0.0;
}

void PlanTracker::advance(double dt) {
  if (!(dt >= 0.0) || !std::isfinite(dt)) {
    throw std::invalid_argument("PlanTracker::advance: dt must be finite and >= 0");
  }
  elapsed_ += dt;
}

TrackingCommand PlanTracker::update(const Eigen::Quaterniond& estimate,
                                    const robot::JointVector& joints) const {
  TrackingCommand command;
  if (plan_.intervalCount() == 0) throw std::logic_error("PlanTracker::update before start");
  const Eigen::Matrix3d planned = plan_.orientationAt(elapsed_).toRotationMatrix();
  const Eigen::Vector3d error = geometry::logMap<double>(
      Eigen::Matrix3d(planned * estimate.normalized().toRotationMatrix().transpose()));
  command.tracking_error = error.norm();
  command.replan = command.tracking_error > options_.replan_threshold;
  if (elapsed_ >= plan_.motionDuration()) {
    command.finished = true;
    return command;
  }
  const int k = std::min(static_cast<int>(elapsed_ / plan_.interval), plan_.intervalCount() - 1);
  command.interval = k;
  const double pitch_now = 0.5 * (joints[robot::kLeftPitch] + joints[robot::kRightPitch]);
  if (std::abs(plan_.pitch[k] - pitch_now) > ReorientationPlan::kPressTolerance) {
    command.press_to_pitch = plan_.pitch[k];
    return command;
  }
  command.rates = plan_.rates(k);
  // Feedback through rolling and the wrist (pitch would need a press to leave the object be).
  const Eigen::Vector3d correction_in_hand =
      geometry::rotationAboutZ(-joints[robot::kWrist]) * (options_.feedback_gain * error);
  const robot::JointRates correction =
      kinematics_.inverse(correction_in_hand, joints, plan_.half_separation, false).rates;
  command.rates.wrist += correction.wrist;
  for (robot::Side side : robot::kBothSides) {
    const int i = robot::index(side);
    command.rates.roll[i] += correction.roll[i];
    // Small pitch offsets are closed while free; they drag the object by at most the
    // press tolerance, which the feedback above absorbs.
    command.rates.pitch[i] =
        options_.pitch_gain * (plan_.pitch[k] - joints[robot::pitchJoint(side)]);
  }
  kinematics_.scaleToLimits(command.rates);
  return command;
}

}  // namespace tactex::control
