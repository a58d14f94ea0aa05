// The steps of TactileReconstructor::closeRevolution: full-turn closures detected from the
// contact signatures, then passes of loop-closure candidates, their registration against a
// submap of earlier keyframes, the pose graph built from the chain and the closures and
// optimized, and the poses moved about the rotation centre (and, in the last pass, centred
// between their contacts). With ReconstructorOptions::moving_revolutions only the newest
// revolutions' keyframes move: the older ones stay as their last closing left them, so a
// closing costs what those revolutions cost, not what the whole mission so far does. Everything is
// computed into a RevolutionClosure and committed at the end. Poses are hand <- object; the hand
// frame is GripperModel's.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "reconstructor_state.hpp"
#include "tactex/estimation/reconstruction/tactile_reconstructor.hpp"

namespace tactex::estimation::detail {

// What closing a revolution computes before it is committed to the state.
struct RevolutionClosure {
  // The keyframes from `first` on move; the earlier ones belong to revolutions closed before and
  // are settled (ReconstructorOptions::moving_revolutions): fixed anchors of the pose graph and
  // a fixed part of the cloud. 0: every keyframe moves.
  int first = 0;
  std::vector<Eigen::Isometry3d> poses;    // per keyframe, hand <- object
  std::vector<PoseGraphEdge> chain_edges;  // the state's; the centring re-derives the odometry
  // Full-turn closures: this revolution's, and all (earlier revolutions' first). Earlier
  // closures stay in the graph (their hypothesis does not depend on the poses); without them
  // this revolution's loop would be free to bend the earlier sections.
  std::vector<LoopCandidate> new_revolutions;
  std::vector<LoopCandidate> revolutions;
  // Per moving keyframe (first + i for entry i), its touching patches, hand frame.
  std::vector<Eigen::Matrix3Xd> hand_points;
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

// One pass over the moving keyframes: candidates (a moving keyframe is the later one of each),
// their registration (state.loop and state.revisit hold the targets; nothing else of the state
// changes), graph build and optimization, then the rotation centre and, when `last_pass`, the
// centring between the contacts.
void runClosurePass(int pass, bool last_pass, const ReconstructorOptions& options,
                    ReconstructorState& state, RevolutionClosure& closure);

// Moves the state onto the closure's poses and chain: the tracker keeps its motion since the
// newest keyframe; the slip share is re-estimated from this revolution's full turns. Returns
// the summary with the closures counted. The closed keyframes join the settled cells and cloud.
RevolutionSummary commitRevolutionClosure(RevolutionClosure closure,
                                          const ReconstructorOptions& options,
                                          ReconstructorState& state);

}  // namespace tactex::estimation::detail
