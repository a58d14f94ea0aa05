// Private to tactex::control: closed-form starting points for the reorientation planner, one
// per pitch structure (how many surface presses the plan makes).
//
// Within a segment of constant pitch p the rolling turns the object (hand frame) about the
// roller axis a(p) = Rx(p) y, and the wrist turns hand and object together about the flange
// z, so only the segments' turns and the final wrist angle decide where a plan ends:
//   target = Rz(wrist_N) * Exp(turn_S a(p_S)) * ... * Exp(turn_0 a(p_0)) * start_in_hand,
// with p_0 the pitch the rollers have now. A structure seed picks these numbers so the plan
// ends as near the target as the structure allows, as cheaply as it can (time at the rate
// limits plus the press pitching time).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "reorientation_nlp.hpp"

namespace tactex::control::detail {

struct StructureSeed {
  std::vector<double> pitch;  // rad, per segment; pitch[0] is the current pitch
  std::vector<double> turn;   // rad, object turn of each segment about its roller axis
  double wrist_turn = 0.0;    // rad, wrist_N - wrist_0
  double error = 0.0;         // rad, from where the seed ends to the target
  double cost = 0.0;          // s, rolling or wrist time at the rate limits plus pitching time
};

// The best seed without a press: one turn about a(p_0) and the wrist, chosen to end as near
// the target as possible (error is the smallest reachable this way).
[[nodiscard]] StructureSeed seedWithoutPress(const ShootingProblem& problem,
                                             const Eigen::Matrix3d& start_in_hand);

// The cheapest exact seed with `presses` pitch changes (1 or 2), each at least
// problem.min_press_change: the earlier segments' turns (and for two presses the middle
// pitch) from a grid, the last segment and the wrist in closed form. Empty when no grid
// point gives an exact solution within the pitch limits.
[[nodiscard]] std::optional<StructureSeed> seedWithPresses(const ShootingProblem& problem,
                                                           const Eigen::Matrix3d& start_in_hand,
                                                           int presses);

// Intervals of each segment (every one at least 1, N in all), in proportion to the time each
// segment's turn takes at the rate limit.
[[nodiscard]] std::vector<int> allocateIntervals(const ShootingProblem& problem,
                                                 const StructureSeed& seed);

// The seed as per-interval controls for a problem whose segment_of is already set: constant
// roll rate within each segment, constant wrist rate, one interval length long enough for the
// fastest segment at the rate limits.
[[nodiscard]] ShootingControls layOut(const ShootingProblem& problem, const StructureSeed& seed);

}  // namespace tactex::control::detail
