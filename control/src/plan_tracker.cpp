#include "tactex/control/plan_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "tactex/geometry/so3.hpp"

namespace tactex::control {
namespace {

// Share of an interval within which a plan time counts as that interval's start or the end.
constexpr double kRoundingSlack = 1e-9;

}  // namespace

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
  return update(estimate, joints, plan_.half_separation);
}

int PlanTracker::currentInterval() const {
  // Periods add up to the start of an interval only within rounding.
  const double position = elapsed_ / plan_.interval + kRoundingSlack;
  return std::min(static_cast<int>(position), plan_.intervalCount() - 1);
}

double PlanTracker::nextStop(int interval) const {
  for (int k = interval + 1; k < plan_.intervalCount(); ++k) {
    if (std::abs(plan_.pitch[k] - plan_.pitch[interval]) > ReorientationPlan::kPressTolerance) {
      return k * plan_.interval;
    }
  }
  return plan_.motionDuration();
}

TrackingCommand PlanTracker::update(const Eigen::Quaterniond& estimate,
                                    const robot::JointVector& joints, double half_separation,
                                    double period, double max_rolling_turn) const {
  if (plan_.intervalCount() == 0) throw std::logic_error("PlanTracker::update before start");
  if (!std::isfinite(half_separation) || half_separation <= 0.0) {
    std::ostringstream message;
    message << "PlanTracker::update: half_separation must be positive, got " << half_separation;
    throw std::invalid_argument(message.str());
  }
  if (!std::isfinite(period) || period < 0.0) {
    std::ostringstream message;
    message << "PlanTracker::update: period must be finite and >= 0, got " << period;
    throw std::invalid_argument(message.str());
  }
  if (!(max_rolling_turn > 0.0)) {
    std::ostringstream message;
    message << "PlanTracker::update: max_rolling_turn must be positive, got " << max_rolling_turn;
    throw std::invalid_argument(message.str());
  }
  TrackingCommand command;
  const Eigen::Matrix3d planned = plan_.orientationAt(elapsed_).toRotationMatrix();
  const Eigen::Vector3d error = geometry::logMap<double>(
      Eigen::Matrix3d(planned * estimate.normalized().toRotationMatrix().transpose()));
  const Eigen::Vector3d error_in_hand = geometry::rotationAboutZ(-joints[robot::kWrist]) * error;
  command.tracking_error = error.norm();
  // Rolling turns the object about an axis in the hand's y-z plane and the wrist about z:
  // together they reach every direction but the grasp axis x.
  command.correctable_error = std::hypot(error_in_hand.y(), error_in_hand.z());
  command.replan = command.tracking_error > options_.replan_threshold;
  command.finished = elapsed_ >= plan_.motionDuration() - kRoundingSlack * plan_.interval;
  const int k = currentInterval();
  command.interval = k;
  const double pitch_now = 0.5 * (joints[robot::kLeftPitch] + joints[robot::kRightPitch]);
  const bool press_due = !command.finished &&
                         std::abs(plan_.pitch[k] - pitch_now) > ReorientationPlan::kPressTolerance;
  if (press_due) command.press_to_pitch = plan_.pitch[k];

  // Feedforward: the planned object rate at the lever measured now (same axis, the roll sum
  // scaled by d_now / d_plan); nothing once the plan's time is over.
  robot::JointRates feedforward;
  if (!command.finished && !press_due) {
    feedforward = plan_.rates(k);
    const double lever_ratio = half_separation / plan_.half_separation;
    for (double& roll : feedforward.roll)
      roll *= lever_ratio;
  }
  // Feedback through rolling and the wrist (pitch would need a press to leave the object be).
  const robot::JointRates correction =
      kinematics_.inverse(options_.feedback_gain * error_in_hand, joints, half_separation, false)
          .rates;
  robot::JointRates feedback;
  feedback.wrist = correction.wrist;
  for (robot::Side side : robot::kBothSides) {
    const int i = robot::index(side);
    feedback.roll[i] = correction.roll[i];
    // Small pitch offsets are closed while free; they drag the object by at most the
    // press tolerance, which the feedback above absorbs.
    if (!press_due) {
      feedback.pitch[i] = options_.pitch_gain * (plan_.pitch[k] - joints[robot::pitchJoint(side)]);
    }
  }
  command.time_scale =
      command.finished || press_due ? 0.0 : feedforwardShare(feedforward, feedback);
  if (period > 0.0) {
    command.time_scale =
        std::min(command.time_scale, std::max(0.0, nextStop(k) - elapsed_) / period);
    const double rolling_turn = rollingVelocity(plan_.pitch[k], plan_.roll_sum_rate[k],
                                                plan_.roller_radius, plan_.half_separation)
                                    .norm() *
                                period;
    if (rolling_turn > max_rolling_turn) {
      command.time_scale = std::min(command.time_scale, max_rolling_turn / rolling_turn);
    }
  }
  command.rates = feedback;
  command.rates.wrist += command.time_scale * feedforward.wrist;
  for (int i = 0; i < 2; ++i)
    command.rates.roll[i] += command.time_scale * feedforward.roll[i];
  kinematics_.scaleToLimits(command.rates);
  return command;
}

double PlanTracker::feedforwardShare(const robot::JointRates& feedforward,
                                     const robot::JointRates& feedback) const {
  // Largest share s in [0, 1] with |s * feedforward + feedback| within every limit; zero when
  // the feedback alone is beyond one (the caller then scales the feedback into the limits).
  const robot::JointLimits& limits = kinematics_.model().limits;
  double share = 1.0;
  auto limit = [&share](double forward, double back, double most) {
    if (std::abs(back) >= most) {
      share = 0.0;
      return;
    }
    if (forward > 0.0) share = std::min(share, (most - back) / forward);
    if (forward < 0.0) share = std::min(share, (most + back) / -forward);
  };
  limit(feedforward.wrist, feedback.wrist, limits.wrist_rate_max);
  for (int i = 0; i < 2; ++i) {
    limit(feedforward.roll[i], feedback.roll[i], limits.roll_rate_max);
    limit(feedforward.pitch[i], feedback.pitch[i], limits.pitch_rate_max);
  }
  return std::max(share, 0.0);
}

}  // namespace tactex::control
