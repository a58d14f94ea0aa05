// The steps of TactileReconstructor::closeRevolution: full-turn closures detected from the
// contact signatures, then passes of loop-closure candidates, their registration against a
// submap of earlier keyframes, the pose graph built from the chain and the closures and
// optimized, and the poses moved about the rotation centre (and, in the last pass, centred
// between their contacts). Everything is computed into a RevolutionClosure and committed at
// the end. Poses are hand <- object; the hand frame is GripperModel's.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "reconstructor_state.hpp"
#include "tactex/estimation/reconstruction/tactile_reconstructor.hpp"

namespace tactex::estimation::detail {

// What closing a revolution computes before it is committed to the state.
struct RevolutionClosure {
  std::vector<Eigen::Isometry3d> poses;    // per keyframe, hand <- object
  std::vector<PoseGraphEdge> chain_edges;  // the state's; the centring re-derives the odometry
  // Full-turn closures: this revolution's, and all (earlier revolutions' first). Earlier
  // closures stay in the graph (their hypothesis does not depend on the poses); without them
  // this revolution's loop would be free to bend the earlier sections.
  std::vector<LoopCandidate> new_revolutions;
  std::vector<LoopCandidate> revolutions;
  std::vector<Eigen::Matrix3Xd> hand_points;  // per keyframe, its touching patches, hand frame
  // Where the rotation-centre search starts: the mean contact midpoint (hand frame).
  Eigen::Vector3d centre_guess = Eigen::Vector3d::Zero();
  bool centre_known = false;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // hand frame
  std::vector<LoopClosureRecord> loops;              // of the latest pass
  RevolutionSummary summary;
};

// The poses and chain as they stand, and the full-turn closures from the contact signatures:
// independent of the chain's drift, so found once (the footprint search needs the poses and is
// redone in every pass). Requires at least two keyframes.
[[nodiscard]] RevolutionClosure startRevolutionClosure(const ReconstructorState& state,
                                                       const ReconstructorOptions& options);

// One pass over all keyframes: candidates, their registration (state.loop and state.revisit
// hold the targets; nothing else of the state changes), graph build and optimization, then the
// rotation centre and, when `last_pass`, the centring between the contacts.
void runClosurePass(int pass, bool last_pass, const ReconstructorOptions& options,
                    ReconstructorState& state, RevolutionClosure& closure);

// Moves the state onto the closure's poses and chain: the tracker keeps its motion since the
// newest keyframe; the slip share is re-estimated from this revolution's full turns. Returns
// the summary with the closures counted.
RevolutionSummary commitRevolutionClosure(RevolutionClosure closure, ReconstructorState& state);

}  // namespace tactex::estimation::detail
