// The insertion move: descend along the hole axis with the compliant fingers holding the
// object, watching the joint readings. Success when the flange has descended far enough for
// the object to have passed the plate by the set depth; failure (with the reason) when the
// fingers open beyond a threshold (the plate pushes the object up into the grasp: force over
// threshold) or the descent stops making progress.
#pragma once

#include <Eigen/Core>
#include <string>

#include "tactex/robot/roller_grasper.hpp"

namespace tactex::control {

struct InsertionOptions {
  Eigen::Vector3d axis{0.0, 0.0, -1.0};  // world insertion direction (unit)
  double speed = 0.005;                  // m/s
  double jam_widening = 1.5e-3;          // m of summed finger opening that means jammed
  double stall_window = 0.5;             // s over which progress is judged
  double min_progress = 0.5e-3;          // m per stall_window
  double period = 0.01;                  // s per grasper step
  double max_time = 30.0;                // s
  // Readings averaged for the finger opening at rest, and readings whose mean widening is
  // compared with jam_widening (encoder noise must not fake a jam).
  int rest_frames = 10;
  int jam_frames = 5;
};

enum class InsertionResult { kInserted, kJammed, kNoProgress, kTimedOut };

struct InsertionOutcome {
  InsertionResult result = InsertionResult::kTimedOut;
  std::string reason;         // human-readable, with the numbers
  double descended = 0.0;     // m along the axis
  double max_widening = 0.0;  // m
  double seconds = 0.0;
  [[nodiscard]] bool success() const { return result == InsertionResult::kInserted; }
};

// `required_descent`: how far the flange must move along the axis from here for the object to
// be past the plate by the wanted depth (from the predicted object extent and the plate
// geometry). The hand is stopped at the end either way. Throws std::invalid_argument on bad
// options or a non-positive required descent.
InsertionOutcome insertAlongAxis(robot::RollerGrasper& grasper, double required_descent,
                                 const InsertionOptions& options = {});

}  // namespace tactex::control
