#include "tactex/control/insertion_motion.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <sstream>
#include <stdexcept>

#include "recent_mean.hpp"

namespace tactex::control {
namespace {

double fingerOpening(const robot::SensorFrame& frame) {
  return frame.joints[robot::kLeftFinger] + frame.joints[robot::kRightFinger];
}

}  // namespace

InsertionOutcome insertAlongAxis(robot::RollerGrasper& grasper, double required_descent,
                                 const InsertionOptions& options) {
  if (!(required_descent > 0.0) || !std::isfinite(required_descent)) {
    throw std::invalid_argument("insertAlongAxis: required descent must be positive, got " +
                                std::to_string(required_descent));
  }
  if (!options.axis.allFinite() || std::abs(options.axis.norm() - 1.0) > 1e-6 ||
      !(options.speed > 0.0) || !(options.jam_widening > 0.0) || !(options.stall_window > 0.0) ||
      !(options.min_progress > 0.0) || !(options.period > 0.0) || !(options.max_time > 0.0) ||
      options.rest_frames < 1 || options.jam_frames < 1) {
    throw std::invalid_argument(
        "InsertionOptions: the axis must be a unit vector and every other field positive");
  }
  grasper.commandJointRates(robot::JointRates{});
  grasper.commandFlangeTwist(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  double rest_opening = 0.0;
  for (int i = 0; i < options.rest_frames; ++i)
    rest_opening += fingerOpening(grasper.step(options.period));
  rest_opening /= options.rest_frames;
  const Eigen::Vector3d start_position = grasper.latest().flange_pose.translation();
  detail::RecentMean recent_widening(options.jam_frames);
  const int window_steps =
      std::max(1, static_cast<int>(std::lround(options.stall_window / options.period)));
  std::deque<double> history{0.0};  // descent at each of the last window_steps steps

  InsertionOutcome outcome;
  grasper.commandFlangeTwist(options.speed * options.axis, Eigen::Vector3d::Zero());
  std::ostringstream reason;
  while (true) {
    const robot::SensorFrame& frame = grasper.step(options.period);
    outcome.seconds += options.period;
    outcome.descended = (frame.flange_pose.translation() - start_position).dot(options.axis);
    const double widening = recent_widening.add(fingerOpening(frame) - rest_opening);
    outcome.max_widening = std::max(outcome.max_widening, widening);
    history.push_back(outcome.descended);
    if (static_cast<int>(history.size()) > window_steps + 1) history.pop_front();

    if (outcome.descended >= required_descent) {
      outcome.result = InsertionResult::kInserted;
      reason << "inserted: descended " << outcome.descended << " m of " << required_descent << " m";
      break;
    }
    if (recent_widening.full() && widening > options.jam_widening) {
      outcome.result = InsertionResult::kJammed;
      reason << "jammed: the fingers opened " << widening << " m (threshold "
             << options.jam_widening << " m) after " << outcome.descended << " m of descent";
      break;
    }
    if (static_cast<int>(history.size()) == window_steps + 1 &&
        history.back() - history.front() < options.min_progress) {
      outcome.result = InsertionResult::kNoProgress;
      reason << "no progress: " << history.back() - history.front() << " m in the last "
             << options.stall_window << " s (need " << options.min_progress << " m) after "
             << outcome.descended << " m of descent";
      break;
    }
    if (outcome.seconds >= options.max_time) {
      outcome.result = InsertionResult::kTimedOut;
      reason << "timed out after " << options.max_time << " s at " << outcome.descended << " m of "
             << required_descent << " m";
      break;
    }
  }
  grasper.commandFlangeTwist(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  outcome.reason = reason.str();
  return outcome;
}

}  // namespace tactex::control
