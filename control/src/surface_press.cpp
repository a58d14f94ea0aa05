#include "tactex/control/surface_press.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "recent_mean.hpp"

namespace tactex::control {
namespace {

double fingerOpening(const robot::SensorFrame& frame) {
  return frame.joints[robot::kLeftFinger] + frame.joints[robot::kRightFinger];
}

double meanPitch(const robot::SensorFrame& frame) {
  return 0.5 * (frame.joints[robot::kLeftPitch] + frame.joints[robot::kRightPitch]);
}

void stopAll(robot::RollerGrasper& grasper) {
  grasper.commandJointRates(robot::JointRates{});
  grasper.commandFlangeTwist(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
}

// Raises the flange by `height` at `speed`.
void lift(robot::RollerGrasper& grasper, double height, const SurfacePressOptions& options,
          SurfacePressReport& report) {
  const double start = grasper.latest().flange_pose.translation().z();
  grasper.commandFlangeTwist(Eigen::Vector3d(0, 0, options.lowering_speed),
                             Eigen::Vector3d::Zero());
  const int max_steps =
      static_cast<int>(std::ceil(2.0 * height / (options.lowering_speed * options.period))) + 10;
  for (int i = 0; i < max_steps; ++i) {
    if (grasper.latest().flange_pose.translation().z() - start >= height) break;
    grasper.step(options.period);
    report.seconds += options.period;
  }
  grasper.commandFlangeTwist(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
}

}  // namespace

SurfacePressReport changePitchWithSurfacePress(robot::RollerGrasper& grasper, double target_pitch,
                                               const SurfacePressOptions& options) {
  const robot::JointLimits& limits = grasper.model().limits;
  if (!std::isfinite(target_pitch) || target_pitch < limits.pitch_min ||
      target_pitch > limits.pitch_max) {
    std::ostringstream message;
    message << "surface press: target pitch " << target_pitch << " rad outside ["
            << limits.pitch_min << ", " << limits.pitch_max << "]";
    throw std::invalid_argument(message.str());
  }
  if (!(options.lowering_speed > 0.0) || !(options.contact_widening > 0.0) ||
      !(options.max_lowering > 0.0) || !(options.pitch_tolerance > 0.0) ||
      !(options.pitch_gain > 0.0) || !(options.period > 0.0) || !(options.max_pitch_time > 0.0) ||
      options.rest_frames < 1 || options.contact_frames < 1 || !(options.press_speed >= 0.0) ||
      !(options.max_pitch_rate > 0.0) || !(options.max_press_widening > options.contact_widening)) {
    throw std::invalid_argument(
        "SurfacePressOptions: every field must be positive (press_speed may be 0) and "
        "max_press_widening above contact_widening");
  }
  SurfacePressReport report;
  stopAll(grasper);
  const double start_height = grasper.latest().flange_pose.translation().z();
  report.pitch_before = meanPitch(grasper.latest());
  double rest_opening = 0.0;
  for (int i = 0; i < options.rest_frames; ++i) {
    rest_opening += fingerOpening(grasper.step(options.period));
    report.seconds += options.period;
  }
  rest_opening /= options.rest_frames;
  detail::RecentMean recent_widening(options.contact_frames);

  // Lower until the surface pushes the object up between the rollers.
  grasper.commandFlangeTwist(Eigen::Vector3d(0, 0, -options.lowering_speed),
                             Eigen::Vector3d::Zero());
  while (true) {
    const robot::SensorFrame& frame = grasper.step(options.period);
    report.seconds += options.period;
    report.lowered = start_height - frame.flange_pose.translation().z();
    const double widening = recent_widening.add(fingerOpening(frame) - rest_opening);
    if (recent_widening.full() && widening >= options.contact_widening) {
      report.widening_at_contact = widening;
      break;
    }
    if (report.lowered > options.max_lowering) {
      stopAll(grasper);
      lift(grasper, report.lowered, options, report);
      std::ostringstream message;
      message << "surface press: no contact with the support surface after lowering "
              << report.lowered << " m (fingers opened " << widening << " m, contact needs "
              << options.contact_widening << " m)";
      throw std::runtime_error(message.str());
    }
  }

  // Pitch both rollers while the object is held on the surface (creeping down at press_speed,
  // zero by default: see the header).
  double pitch_time = 0.0;
  while (true) {
    const robot::SensorFrame& frame = grasper.latest();
    const double widening = recent_widening.add(fingerOpening(frame) - rest_opening);
    report.max_widening = std::max(report.max_widening, widening);
    const double descent = widening < options.max_press_widening ? options.press_speed : 0.0;
    grasper.commandFlangeTwist(Eigen::Vector3d(0, 0, -descent), Eigen::Vector3d::Zero());
    const double rate_cap = std::min(limits.pitch_rate_max, options.max_pitch_rate);
    robot::JointRates rates;
    bool settled = true;
    for (robot::Side side : robot::kBothSides) {
      const double error = target_pitch - frame.joints[robot::pitchJoint(side)];
      settled = settled && std::abs(error) < options.pitch_tolerance;
      // Do not overshoot within one period, and respect the rate limit.
      const double rate = std::clamp(options.pitch_gain * error, -rate_cap, rate_cap);
      rates.pitch[robot::index(side)] =
          std::abs(rate * options.period) > std::abs(error) ? error / options.period : rate;
      rates.pitch[robot::index(side)] =
          std::clamp(rates.pitch[robot::index(side)], -rate_cap, rate_cap);
    }
    if (settled) break;
    if (pitch_time > options.max_pitch_time) {
      const double reached = meanPitch(frame);
      stopAll(grasper);
      lift(grasper, start_height - grasper.latest().flange_pose.translation().z(), options, report);
      std::ostringstream message;
      message << "surface press: pitch did not reach " << target_pitch << " rad within "
              << options.max_pitch_time << " s (at " << reached << " rad)";
      throw std::runtime_error(message.str());
    }
    grasper.commandJointRates(rates);
    grasper.step(options.period);
    pitch_time += options.period;
    report.seconds += options.period;
  }
  stopAll(grasper);
  report.pitch_after = meanPitch(grasper.latest());

  // Lift back to where the press started.
  lift(grasper, start_height - grasper.latest().flange_pose.translation().z(), options, report);
  return report;
}

}  // namespace tactex::control
