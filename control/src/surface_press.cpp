#include "tactex/control/surface_press.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "recent_mean.hpp"

namespace tactex::control {
namespace {

double fingerOpening(const robot::SensorFrame& frame) {
  return frame.joints[robot::kLeftFinger] + frame.joints[robot::kRightFinger];
}

double meanPitch(const robot::SensorFrame& frame) {
  return 0.5 * (frame.joints[robot::kLeftPitch] + frame.joints[robot::kRightPitch]);
}

double flangeHeight(const robot::RollerGrasper& grasper) {
  return grasper.latest().flange_pose.translation().z();
}

void stopAll(robot::RollerGrasper& grasper) {
  grasper.commandJointRates(robot::JointRates{});
  grasper.commandFlangeTwist(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
}

}  // namespace

const robot::ParameterList<SurfacePressOptions>& SurfacePressOptions::parameters() {
  using robot::ValueRange;
  using O = SurfacePressOptions;
  static const robot::ParameterList<O> list = [] {
    robot::ParameterList<O> built("SurfacePressOptions");
    built
        .real("lowering_speed", &O::lowering_speed, "m/s", ValueRange::positive(),
              "hand speed down to the surface and back up")
        .real("contact_widening", &O::contact_widening, "m", ValueRange::positive(),
              "summed finger opening that means the object rests on the surface")
        .real("max_lowering", &O::max_lowering, "m", ValueRange::positive(),
              "lowering without contact before giving up")
        .real("pitch_tolerance", &O::pitch_tolerance, "rad", ValueRange::positive(),
              "pitch error at which both rollers count as settled")
        .real("pitch_gain", &O::pitch_gain, "1/s", ValueRange::positive(),
              "proportional gain of the pitch servo")
        .real("max_pitch_time", &O::max_pitch_time, "s", ValueRange::positive(),
              "pitching time before giving up")
        .real("period", &O::period, "s", ValueRange::positive(), "control period")
        .integer("rest_frames", &O::rest_frames, "", ValueRange::atLeast(1),
                 "readings averaged for the finger opening at rest")
        .integer("contact_frames", &O::contact_frames, "", ValueRange::atLeast(1),
                 "readings averaged for the contact decision")
        .real("press_speed", &O::press_speed, "m/s", ValueRange::nonNegative(),
              "hand descent while pitching")
        .real("max_pitch_rate", &O::max_pitch_rate, "rad/s", ValueRange::positive(),
              "pitch rate cap while pressed")
        .real("max_press_widening", &O::max_press_widening, "m", ValueRange::positive(),
              "finger opening above which the hand stops descending while pitching");
    return built;
  }();
  return list;
}

void SurfacePressOptions::validate() const {
  parameters().validate(*this);
  if (!(max_press_widening > contact_widening)) {
    std::ostringstream message;
    message << "SurfacePressOptions.max_press_widening = " << max_press_widening
            << " m, expected above contact_widening = " << contact_widening << " m";
    throw robot::InvalidParameter(message.str());
  }
}

struct SurfacePressMotion::Impl {
  enum class Phase { kRest, kLower, kPitch, kLift, kDone };

  Impl(robot::RollerGrasper& grasper_in, double target, const SurfacePressOptions& options_in)
      : grasper(grasper_in),
        options(options_in),
        target_pitch(target),
        recent_widening(options_in.contact_frames) {}

  robot::RollerGrasper& grasper;
  SurfacePressOptions options;
  double target_pitch;
  Phase phase = Phase::kRest;
  MotionStatus status = MotionStatus::kRunning;
  SurfacePressReport report;
  double start_height = 0.0;
  double rest_sum = 0.0;
  int rest_count = 0;
  double rest_opening = 0.0;
  detail::RecentMean recent_widening;
  std::deque<double> recent_heights;  // flange heights of the last contact_frames readings
  double lowering_time = 0.0;
  double pitch_time = 0.0;
  // The lift back up, and what to report once it is done.
  double lift_start = 0.0;
  double lift_height = 0.0;
  int lift_steps = 0;
  int lift_max_steps = 0;
  SurfacePressResult result_after_lift = SurfacePressResult::kRunning;
  std::string reason_after_lift;

  void begin() {
    stopAll(grasper);
    start_height = flangeHeight(grasper);
    report.pitch_before = meanPitch(grasper.latest());
  }

  void tick() {
    switch (phase) {
      case Phase::kRest:
        return tickRest();
      case Phase::kLower:
        return tickLower();
      case Phase::kPitch:
        return tickPitch();
      case Phase::kLift:
        return tickLift();
      case Phase::kDone:
        return;
    }
  }

  void tickRest() {
    rest_sum += fingerOpening(grasper.step(options.period));
    report.seconds += options.period;
    if (++rest_count < options.rest_frames) return;
    rest_opening = rest_sum / options.rest_frames;
    grasper.commandFlangeTwist(Eigen::Vector3d(0, 0, -options.lowering_speed),
                               Eigen::Vector3d::Zero());
    phase = Phase::kLower;
  }

  // Lower until the surface pushes the object up between the rollers, or until the hand stops
  // descending: an arm that cannot go further is held up by the object resting on the surface
  // (a prism gripped on parallel faces slides up in the grasp without opening the fingers, and
  // the arm stops at its force limit).
  void tickLower() {
    const robot::SensorFrame frame = grasper.step(options.period);
    report.seconds += options.period;
    lowering_time += options.period;
    const double height = frame.flange_pose.translation().z();
    report.lowered = start_height - height;
    const double widening = recent_widening.add(fingerOpening(frame) - rest_opening);
    // The section under the contacts may be wider or narrower than the one above them: either
    // way the opening changes once the surface pushes the object up.
    if (recent_widening.full() && std::abs(widening) >= options.contact_widening) {
      report.widening_at_contact = widening;
      phase = Phase::kPitch;
      return;
    }
    if (handStalled(height)) {
      report.widening_at_contact = widening;
      report.contact_by_stall = true;
      phase = Phase::kPitch;
      return;
    }
    // At the commanded speed max_lowering takes max_lowering / lowering_speed; the time bound
    // ends the lowering whatever the readings do.
    const double lowering_time_limit = 2.0 * options.max_lowering / options.lowering_speed;
    if (report.lowered > options.max_lowering || lowering_time > lowering_time_limit) {
      stopAll(grasper);
      report.pitch_after = meanPitch(grasper.latest());
      std::ostringstream reason;
      reason << "surface press: no contact with the support surface after lowering "
             << report.lowered << " m in " << lowering_time << " s (fingers opened " << widening
             << " m, contact needs " << options.contact_widening << " m either way)";
      beginLift(report.lowered, SurfacePressResult::kNoContact, reason.str());
    }
  }

  // True when the flange went down by less than half the commanded descent over the last
  // contact_frames readings.
  bool handStalled(double height) {
    recent_heights.push_back(height);
    const auto window = static_cast<std::size_t>(options.contact_frames) + 1;
    if (recent_heights.size() > window) recent_heights.pop_front();
    if (recent_heights.size() < window) return false;
    const double commanded = options.lowering_speed * options.period * options.contact_frames;
    return recent_heights.front() - recent_heights.back() < 0.5 * commanded;
  }

  // Pitch both rollers while the object is held on the surface (creeping down at press_speed,
  // zero by default: see the header).
  void tickPitch() {
    const robot::SensorFrame& frame = grasper.latest();
    const double widening = recent_widening.add(fingerOpening(frame) - rest_opening);
    report.max_widening = std::max(report.max_widening, std::abs(widening));
    const double descent =
        std::abs(widening) < options.max_press_widening ? options.press_speed : 0.0;
    grasper.commandFlangeTwist(Eigen::Vector3d(0, 0, -descent), Eigen::Vector3d::Zero());
    const double rate_cap = std::min(grasper.model().limits.pitch_rate_max, options.max_pitch_rate);
    robot::JointRates rates;
    bool settled = true;
    for (robot::Side side : robot::kBothSides) {
      const double error = target_pitch - frame.joints[robot::pitchJoint(side)];
      settled = settled && std::abs(error) < options.pitch_tolerance;
      // Do not overshoot within one period, and respect the rate limit.
      const double rate = std::clamp(options.pitch_gain * error, -rate_cap, rate_cap);
      double& command = rates.pitch[robot::index(side)];
      command = std::abs(rate * options.period) > std::abs(error) ? error / options.period : rate;
      command = std::clamp(command, -rate_cap, rate_cap);
    }
    if (settled) {
      stopAll(grasper);
      report.pitch_after = meanPitch(grasper.latest());
      std::ostringstream reason;
      reason << "pitch changed from " << report.pitch_before << " to " << report.pitch_after
             << " rad on the surface: lowered " << report.lowered << " m"
             << (report.contact_by_stall ? " until the hand stopped" : "") << ", fingers opened "
             << report.widening_at_contact << " m at contact and " << report.max_widening
             << " m at most";
      beginLift(start_height - flangeHeight(grasper), SurfacePressResult::kPitchChanged,
                reason.str());
      tickLift();  // this tick's step
      return;
    }
    if (pitch_time > options.max_pitch_time) {
      report.pitch_after = meanPitch(frame);
      stopAll(grasper);
      std::ostringstream reason;
      reason << "surface press: pitch did not reach " << target_pitch << " rad within "
             << options.max_pitch_time << " s (at " << report.pitch_after << " rad)";
      beginLift(start_height - flangeHeight(grasper), SurfacePressResult::kPitchNotSettled,
                reason.str());
      tickLift();
      return;
    }
    grasper.commandJointRates(rates);
    grasper.step(options.period);
    pitch_time += options.period;
    report.seconds += options.period;
  }

  // Raises the flange by `height` at lowering_speed, then reports `result`.
  void beginLift(double height, SurfacePressResult result, std::string reason) {
    lift_start = flangeHeight(grasper);
    lift_height = height;
    lift_steps = 0;
    lift_max_steps =
        static_cast<int>(std::ceil(2.0 * height / (options.lowering_speed * options.period))) + 10;
    result_after_lift = result;
    reason_after_lift = std::move(reason);
    grasper.commandFlangeTwist(Eigen::Vector3d(0, 0, options.lowering_speed),
                               Eigen::Vector3d::Zero());
    phase = Phase::kLift;
  }

  [[nodiscard]] bool liftDone() const {
    return lift_steps >= lift_max_steps || flangeHeight(grasper) - lift_start >= lift_height;
  }

  void tickLift() {
    if (!liftDone()) {
      grasper.step(options.period);
      report.seconds += options.period;
      ++lift_steps;
      if (!liftDone()) return;
    }
    grasper.commandFlangeTwist(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    finish(result_after_lift, std::move(reason_after_lift));
  }

  void finish(SurfacePressResult result, std::string reason) {
    report.result = result;
    report.reason = std::move(reason);
    status = result == SurfacePressResult::kPitchChanged ? MotionStatus::kSucceeded
                                                         : MotionStatus::kFailed;
    phase = Phase::kDone;
  }

  [[nodiscard]] const char* phaseName() const {
    switch (phase) {
      case Phase::kRest:
        return "reading the fingers at rest";
      case Phase::kLower:
        return "lowering";
      case Phase::kPitch:
        return "pitching on the surface";
      case Phase::kLift:
        return "lifting";
      case Phase::kDone:
        return "done";
    }
    return "";
  }
};

SurfacePressMotion::SurfacePressMotion() = default;
SurfacePressMotion::~SurfacePressMotion() = default;
SurfacePressMotion::SurfacePressMotion(SurfacePressMotion&&) noexcept = default;
SurfacePressMotion& SurfacePressMotion::operator=(SurfacePressMotion&&) noexcept = default;

void SurfacePressMotion::start(robot::RollerGrasper& grasper, double target_pitch,
                               const SurfacePressOptions& options) {
  const robot::JointLimits& limits = grasper.model().limits;
  if (!std::isfinite(target_pitch) || target_pitch < limits.pitch_min ||
      target_pitch > limits.pitch_max) {
    std::ostringstream message;
    message << "surface press: target pitch " << target_pitch << " rad outside ["
            << limits.pitch_min << ", " << limits.pitch_max << "]";
    throw std::invalid_argument(message.str());
  }
  options.validate();
  auto impl = std::make_unique<Impl>(grasper, target_pitch, options);
  impl->begin();
  impl_ = std::move(impl);
}

MotionStatus SurfacePressMotion::tick() {
  if (!impl_) throw std::logic_error("SurfacePressMotion::tick before start");
  if (impl_->status == MotionStatus::kRunning) impl_->tick();
  return impl_->status;
}

void SurfacePressMotion::halt() {
  if (!impl_ || impl_->status != MotionStatus::kRunning) return;
  stopAll(impl_->grasper);
  std::ostringstream reason;
  reason << "surface press halted while " << impl_->phaseName() << " after "
         << impl_->report.seconds << " s";
  impl_->report.pitch_after = meanPitch(impl_->grasper.latest());
  impl_->report.result = SurfacePressResult::kHalted;
  impl_->report.reason = reason.str();
  impl_->status = MotionStatus::kHalted;
  impl_->phase = Impl::Phase::kDone;
}

MotionStatus SurfacePressMotion::status() const {
  return impl_ ? impl_->status : MotionStatus::kIdle;
}

const SurfacePressReport& SurfacePressMotion::report() const {
  static const SurfacePressReport kNotStarted;
  return impl_ ? impl_->report : kNotStarted;
}

bool SurfacePressMotion::pitching() const {
  return impl_ && impl_->status == MotionStatus::kRunning && impl_->phase == Impl::Phase::kPitch;
}

SurfacePressReport changePitchWithSurfacePress(robot::RollerGrasper& grasper, double target_pitch,
                                               const SurfacePressOptions& options) {
  SurfacePressMotion motion;
  motion.start(grasper, target_pitch, options);
  while (!isFinished(motion.tick())) {
  }
  return motion.report();
}

}  // namespace tactex::control
