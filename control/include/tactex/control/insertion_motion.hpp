// The insertion move: descend along the hole axis with the compliant fingers holding the
// object, watching the joint readings. Success when the flange has descended far enough for
// the object to have passed the plate by the set depth; failure (with the reason) when the
// fingers open beyond a threshold (the plate pushes the object up into the grasp: force over
// threshold) or the descent stops making progress.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "tactex/control/motion_status.hpp"
#include "tactex/robot/parameter_list.hpp"
#include "tactex/robot/roller_grasper.hpp"

namespace tactex::control {

struct InsertionOptions {
  Eigen::Vector3d axis{0.0, 0.0, -1.0};  // world insertion direction (unit)
  double speed = 0.005;                  // m/s
  double jam_widening = 1.5e-3;          // m of summed finger opening that means jammed
  double stall_window = 0.5;             // s over which progress is judged
  double min_progress = 0.5e-3;          // m per stall_window
  double period = 0.01;                  // s per grasper step (one tick)
  double max_time = 30.0;                // s of descent
  // Readings averaged for the finger opening at rest, and readings whose mean widening is
  // compared with jam_widening (encoder noise must not fake a jam).
  int rest_frames = 10;
  int jam_frames = 5;

  // The scalar fields (axis is a vector and checked by validate() alone).
  static const robot::ParameterList<InsertionOptions>& parameters();
  // Throws robot::InvalidParameter naming the field; the axis must be a finite unit vector.
  void validate() const;
};

enum class InsertionResult { kRunning, kInserted, kJammed, kNoProgress, kTimedOut, kHalted };

struct InsertionOutcome {
  InsertionResult result = InsertionResult::kRunning;
  std::string reason;         // human-readable, with the numbers
  double descended = 0.0;     // m along the axis
  double max_widening = 0.0;  // m
  double seconds = 0.0;       // s of descent (the rest readings before it excluded)
  [[nodiscard]] bool success() const { return result == InsertionResult::kInserted; }
};

// The insertion as a state machine, one grasper step per tick: rest_frames readings of the
// finger opening with the hand still, then the descent until inserted, jammed, stalled or out
// of time. The hand is stopped at the end either way.
class InsertionMotion {
 public:
  InsertionMotion();
  ~InsertionMotion();
  InsertionMotion(InsertionMotion&&) noexcept;
  InsertionMotion& operator=(InsertionMotion&&) noexcept;

  // `required_descent`: how far the flange must move along the axis from here for the object
  // to be past the plate by the wanted depth (from the predicted object extent and the plate
  // geometry). Commands zero joint rates and flange twist (no step). Throws
  // std::invalid_argument for a non-positive required descent and robot::InvalidParameter for
  // bad options; the motion is then unchanged. `grasper` must outlive the motion.
  void start(robot::RollerGrasper& grasper, double required_descent,
             const InsertionOptions& options = {});

  // Advances by one control period: at most one grasper.step(options.period). Ticking a
  // finished motion changes nothing and returns its final status; throws std::logic_error
  // before start.
  MotionStatus tick();

  // Stops a running motion at once: zero joint rates and zero flange twist are commanded
  // before halt() returns; the object stays where it is. Does nothing to a motion that is not
  // running.
  void halt();

  [[nodiscard]] MotionStatus status() const;
  [[nodiscard]] const InsertionOutcome& outcome() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The whole move at once: start, then tick until finished. Throws like start.
InsertionOutcome insertAlongAxis(robot::RollerGrasper& grasper, double required_descent,
                                 const InsertionOptions& options = {});

}  // namespace tactex::control
