#include "tactex/control/insertion_motion.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "recent_mean.hpp"

namespace tactex::control {
namespace {

const Eigen::IOFormat kVectorFormat(Eigen::StreamPrecision, Eigen::DontAlignCols, ", ", ", ");

double fingerOpening(const robot::SensorFrame& frame) {
  return frame.joints[robot::kLeftFinger] + frame.joints[robot::kRightFinger];
}

}  // namespace

const robot::ParameterList<InsertionOptions>& InsertionOptions::parameters() {
  using robot::ValueRange;
  using O = InsertionOptions;
  static const robot::ParameterList<O> list = [] {
    robot::ParameterList<O> built("InsertionOptions");
    built.real("speed", &O::speed, "m/s", ValueRange::positive(), "descent speed")
        .real("jam_widening", &O::jam_widening, "m", ValueRange::positive(),
              "summed finger opening that means jammed")
        .real("stall_window", &O::stall_window, "s", ValueRange::positive(),
              "time over which progress is judged")
        .real("min_progress", &O::min_progress, "m", ValueRange::positive(),
              "least descent per stall window")
        .real("period", &O::period, "s", ValueRange::positive(), "control period")
        .real("max_time", &O::max_time, "s", ValueRange::positive(), "longest descent")
        .integer("rest_frames", &O::rest_frames, "", ValueRange::atLeast(1),
                 "readings averaged for the finger opening at rest")
        .integer("jam_frames", &O::jam_frames, "", ValueRange::atLeast(1),
                 "readings averaged for the jam decision");
    return built;
  }();
  return list;
}

void InsertionOptions::validate() const {
  parameters().validate(*this);
  if (!axis.allFinite() || std::abs(axis.norm() - 1.0) > 1e-6) {
    std::ostringstream message;
    message << "InsertionOptions.axis = (" << axis.format(kVectorFormat)
            << "), expected a finite unit vector";
    throw robot::InvalidParameter(message.str());
  }
}

struct InsertionMotion::Impl {
  Impl(robot::RollerGrasper& grasper_in, double descent, const InsertionOptions& options_in)
      : grasper(grasper_in),
        options(options_in),
        required_descent(descent),
        recent_widening(options_in.jam_frames),
        window_steps(std::max(
            1, static_cast<int>(std::lround(options_in.stall_window / options_in.period)))) {}

  robot::RollerGrasper& grasper;
  InsertionOptions options;
  double required_descent;
  MotionStatus status = MotionStatus::kRunning;
  InsertionOutcome outcome;
  bool descending = false;
  double rest_sum = 0.0;
  int rest_count = 0;
  double rest_opening = 0.0;
  Eigen::Vector3d start_position = Eigen::Vector3d::Zero();
  detail::RecentMean recent_widening;
  int window_steps;
  std::deque<double> history{0.0};  // descent at each of the last window_steps steps

  void tick() {
    if (descending) {
      tickDescent();
    } else {
      tickRest();
    }
  }

  void tickRest() {
    rest_sum += fingerOpening(grasper.step(options.period));
    if (++rest_count < options.rest_frames) return;
    rest_opening = rest_sum / options.rest_frames;
    start_position = grasper.latest().flange_pose.translation();
    grasper.commandFlangeTwist(options.speed * options.axis, Eigen::Vector3d::Zero());
    descending = true;
  }

  void tickDescent() {
    const robot::SensorFrame frame = grasper.step(options.period);
    outcome.seconds += options.period;
    outcome.descended = (frame.flange_pose.translation() - start_position).dot(options.axis);
    const double widening = recent_widening.add(fingerOpening(frame) - rest_opening);
    outcome.max_widening = std::max(outcome.max_widening, widening);
    history.push_back(outcome.descended);
    if (static_cast<int>(history.size()) > window_steps + 1) history.pop_front();

    std::ostringstream reason;
    if (outcome.descended >= required_descent) {
      reason << "inserted: descended " << outcome.descended << " m of " << required_descent << " m";
      return finish(InsertionResult::kInserted, reason.str());
    }
    if (recent_widening.full() && widening > options.jam_widening) {
      reason << "jammed: the fingers opened " << widening << " m (threshold "
             << options.jam_widening << " m) after " << outcome.descended << " m of descent";
      return finish(InsertionResult::kJammed, reason.str());
    }
    if (static_cast<int>(history.size()) == window_steps + 1 &&
        history.back() - history.front() < options.min_progress) {
      reason << "no progress: " << history.back() - history.front() << " m in the last "
             << options.stall_window << " s (need " << options.min_progress << " m) after "
             << outcome.descended << " m of descent";
      return finish(InsertionResult::kNoProgress, reason.str());
    }
    if (outcome.seconds >= options.max_time) {
      reason << "timed out after " << options.max_time << " s at " << outcome.descended << " m of "
             << required_descent << " m";
      return finish(InsertionResult::kTimedOut, reason.str());
    }
  }

  void finish(InsertionResult result, std::string reason) {
    grasper.commandFlangeTwist(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    outcome.result = result;
    outcome.reason = std::move(reason);
    status =
        result == InsertionResult::kInserted ? MotionStatus::kSucceeded : MotionStatus::kFailed;
  }
};

InsertionMotion::InsertionMotion() = default;
InsertionMotion::~InsertionMotion() = default;
InsertionMotion::InsertionMotion(InsertionMotion&&) noexcept = default;
InsertionMotion& InsertionMotion::operator=(InsertionMotion&&) noexcept = default;

void InsertionMotion::start(robot::RollerGrasper& grasper, double required_descent,
                            const InsertionOptions& options) {
  if (!(required_descent > 0.0) || !std::isfinite(required_descent)) {
    throw std::invalid_argument("insertAlongAxis: required descent must be positive, got " +
                                std::to_string(required_descent));
  }
  options.validate();
  impl_ = std::make_unique<Impl>(grasper, required_descent, options);
  grasper.commandJointRates(robot::JointRates{});
  grasper.commandFlangeTwist(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
}

MotionStatus InsertionMotion::tick() {
  if (!impl_) throw std::logic_error("InsertionMotion::tick before start");
  if (impl_->status == MotionStatus::kRunning) impl_->tick();
  return impl_->status;
}

void InsertionMotion::halt() {
  if (!impl_ || impl_->status != MotionStatus::kRunning) return;
  impl_->grasper.commandJointRates(robot::JointRates{});
  impl_->grasper.commandFlangeTwist(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  std::ostringstream reason;
  reason << "insertion halted after " << impl_->outcome.descended << " m of "
         << impl_->required_descent << " m, " << impl_->outcome.seconds << " s of descent";
  impl_->outcome.result = InsertionResult::kHalted;
  impl_->outcome.reason = reason.str();
  impl_->status = MotionStatus::kHalted;
}

MotionStatus InsertionMotion::status() const {
  return impl_ ? impl_->status : MotionStatus::kIdle;
}

const InsertionOutcome& InsertionMotion::outcome() const {
  static const InsertionOutcome kNotStarted;
  return impl_ ? impl_->outcome : kNotStarted;
}

InsertionOutcome insertAlongAxis(robot::RollerGrasper& grasper, double required_descent,
                                 const InsertionOptions& options) {
  InsertionMotion motion;
  motion.start(grasper, required_descent, options);
  while (!isFinished(motion.tick())) {
  }
  return motion.outcome();
}

}  // namespace tactex::control
