// A reorientation plan: piecewise-constant roller and wrist rates over N equal intervals,
// with both rollers at one pitch per interval. A pitch change between intervals is done while
// the object is pressed on the support surface, so it does not turn the object; within an
// interval the object turns about the roller axis (rolling) and with the wrist, and the plan's
// orientations follow that motion exactly.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "tactex/robot/gripper_model.hpp"
#include "tactex/robot/joints.hpp"

namespace tactex::control {

struct ReorientationPlan {
  double interval = 0.0;              // s, length of each of the N intervals
  double initial_pitch = 0.0;         // rad, mean roller pitch before the plan
  double initial_wrist = 0.0;         // rad
  double half_separation = 0.0;       // m, contact half-separation the plan assumes
  double roller_radius = 0.0;         // m
  std::vector<double> pitch;          // rad, per interval, both rollers
  std::vector<double> roll_sum_rate;  // rad/s, per interval: roll_L + roll_R (each half)
  std::vector<double> wrist_rate;     // rad/s, per interval
  std::vector<Eigen::Quaterniond> object_in_flange;  // at the N + 1 knots

  // What the solver said.
  std::string solver_status;
  int iterations = 0;
  double solve_seconds = 0.0;
  double objective = 0.0;
  double terminal_error = 0.0;  // rad, planned final orientation to the target

  [[nodiscard]] int intervalCount() const { return static_cast<int>(pitch.size()); }
  // Rolling and wrist time (pitch changes excluded).
  [[nodiscard]] double motionDuration() const { return interval * intervalCount(); }
  // Intervals k before which the pitch moves by more than `tolerance` (k = 0 compares with
  // the initial pitch): each needs a surface press. Smaller moves drag the object by at most
  // that angle and are left to the tracking feedback.
  [[nodiscard]] std::vector<int> pitchChanges(double tolerance = kPressTolerance) const;
  static constexpr double kPressTolerance = 0.05;  // rad
  // The rate command of interval k (pitch rates zero; the pitch is set beforehand).
  [[nodiscard]] robot::JointRates rates(int interval_index) const;
  // Planned flange <- object orientation `elapsed` seconds of motion into the plan (clamped
  // to the plan), exact within an interval.
  [[nodiscard]] Eigen::Quaterniond orientationAt(double elapsed) const;
  // Planned wrist angle at `elapsed` seconds of motion.
  [[nodiscard]] double wristAt(double elapsed) const;
};

// Object angular velocity relative to the hand (hand frame) while rolling at `pitch` with
// the given roll-rate sum: -(r / 2d) * sum about the roller axis.
[[nodiscard]] Eigen::Vector3d rollingVelocity(double pitch, double roll_sum_rate,
                                              double roller_radius, double half_separation);

}  // namespace tactex::control
