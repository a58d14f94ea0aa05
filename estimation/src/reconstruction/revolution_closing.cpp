#include "revolution_closing.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "pose_graph_edges.hpp"
#include "tactex/estimation/reconstruction/cloud_merge.hpp"
#include "tactex/estimation/reconstruction/rotation_centre.hpp"
#include "tactex/geometry/se3.hpp"

namespace tactex::estimation::detail {
namespace {

// Where each keyframe's patches lie on the object under `poses`.
std::vector<KeyframeFootprint> footprintsAt(const std::vector<Keyframe>& keyframes,
                                            const std::vector<Eigen::Isometry3d>& poses) {
  std::vector<KeyframeFootprint> footprints(keyframes.size());
  for (std::size_t k = 0; k < keyframes.size(); ++k) {
    const Keyframe& keyframe = keyframes[k];
    footprints[k].turned = keyframe.turned;
    for (int s = 0; s < 2; ++s) {
      footprints[k].touching[s] = keyframe.touching[s];
      if (!keyframe.touching[s]) continue;
      const TactilePatch& patch = keyframe.patches[s];
      footprints[k].centre[s] = poses[k].inverse() * patch.contactPoint();
      footprints[k].normal[s] =
          (poses[k].linear().transpose() * patch.normalView().rowwise().sum()).normalized();
    }
  }
  return footprints;
}

struct ClosureCandidates {
  std::vector<LoopCandidate> candidates;  // footprint revisits first, then the full turns
  std::size_t by_footprint = 0;           // how many are footprint revisits
};

// Closure detection for one pass. The first pass closes the full turns alone: before that the
// poses can be tens of degrees off, and patches that only seem to overlap under them register
// to false minima.
ClosureCandidates closureCandidates(int pass, const std::vector<Keyframe>& keyframes,
                                    const RevolutionClosure& closure,
                                    const LoopClosureOptions& options) {
  ClosureCandidates found;
  if (pass > 0) {
    found.candidates =
        findLoopCandidates(footprintsAt(keyframes, closure.poses), options, closure.first);
  }
  found.by_footprint = found.candidates.size();
  // A full turn lies within one revolution: a settled one's joins settled keyframes only.
  for (const LoopCandidate& turn : closure.revolutions)
    if (turn.later >= closure.first) found.candidates.push_back(turn);
  return found;
}

// The pose graph of one closing. Every moving keyframe is a free node; a settled keyframe is a
// fixed node, added when an edge reaches it (the one before the first moving keyframe always
// is: the chain joins them), and edges between two settled keyframes stay out. With nothing
// settled, node k is keyframe k (node 0 fixed: it defines the object frame).
class ClosureGraph {
 public:
  explicit ClosureGraph(const RevolutionClosure& closure)
      : closure_(closure), node_of_(closure.poses.size(), -1) {
    if (closure.first > 0) nodeOf(closure.first - 1);
    for (std::size_t k = static_cast<std::size_t>(closure.first); k < closure.poses.size(); ++k)
      node_of_[k] = graph_.addNode(closure.poses[k]);
    for (const PoseGraphEdge& edge : closure.chain_edges)
      addEdge(edge);
  }

  // `edge` between keyframes, unless both are settled.
  void addEdge(PoseGraphEdge edge) {
    if (edge.from < closure_.first && edge.to < closure_.first) return;
    edge.from = nodeOf(edge.from);
    edge.to = nodeOf(edge.to);
    graph_.addEdge(edge);
  }

  PoseGraph& graph() { return graph_; }
  [[nodiscard]] int node(int keyframe) const { return node_of_[keyframe]; }

 private:
  int nodeOf(int keyframe) {
    int& node = node_of_[keyframe];
    if (node < 0) node = graph_.addNode(closure_.poses[keyframe], true);
    return node;
  }

  const RevolutionClosure& closure_;
  std::vector<int> node_of_;  // per keyframe, -1: not in the graph
  PoseGraph graph_;
};

// ICP of the later keyframe of `candidate` onto a submap of the keyframes around the earlier
// one (in the earlier keyframe's hand frame), from `seed`.
RegistrationResult registerClosure(const LoopCandidate& candidate, const Eigen::Isometry3d& seed,
                                   const std::vector<Keyframe>& keyframes,
                                   const std::vector<Eigen::Isometry3d>& poses,
                                   int submap_half_width, PatchRegistration& registration) {
  const int count = static_cast<int>(keyframes.size());
  const int e = candidate.earlier;
  const int l = candidate.later;
  Eigen::Matrix3Xd target(3, 0), target_normals(3, 0);
  for (int m = std::max(0, e - submap_half_width); m <= std::min(count - 1, e + submap_half_width);
       ++m) {
    if (m == l) continue;
    stackPatches(keyframes[m].patches, keyframes[m].touching, poses[e] * poses[m].inverse(), target,
                 target_normals);
  }
  Eigen::Matrix3Xd source(3, 0), source_normals(3, 0);
  stackPatches(keyframes[l].patches, keyframes[l].touching, Eigen::Isometry3d::Identity(), source,
               source_normals);
  registration.setTarget(target, target_normals);
  return registration.align(source, source_normals, seed);
}

// Registers one candidate and adds it to `graph` when it stands. A full turn is detected by its
// contacts and ICP only refines it: small patches often fail ICP's checks, and the hypothesis
// (the same pose in the hand as one turn before) then stands alone (result holds the seed, no
// information), unless its revolution had too few matches to cross-check it. A footprint
// revisit stands only when ICP accepts it.
LoopClosureRecord addClosure(const LoopCandidate& candidate, bool full_turn,
                             const ReconstructorOptions& options, ReconstructorState& state,
                             const RevolutionClosure& closure, ClosureGraph& graph) {
  const int e = candidate.earlier;
  const int l = candidate.later;
  const std::vector<Eigen::Isometry3d>& poses = closure.poses;
  const Eigen::Isometry3d seed =
      full_turn ? Eigen::Isometry3d::Identity() : Eigen::Isometry3d(poses[e] * poses[l].inverse());
  RegistrationResult result =
      registerClosure(candidate, seed, state.keyframes, poses, options.loop_submap_half_width,
                      full_turn ? state.loop : state.revisit);
  LoopClosureRecord record{
      e,
      l,
      result.status,
      geometry::rotationAngle((result.target_from_source * seed.inverse()).linear()),
      result.rms_residual,
      full_turn,
      false,
      result.target_from_source};
  const bool needs_icp = !full_turn || !candidate.cross_checked;
  if (result.status == RegistrationStatus::kRejected && needs_icp) return record;
  record.in_graph = true;
  if (full_turn) {
    result.information += revolutionInformation(state.keyframes[e].contacts.midpoint(), options);
  }
  graph.addEdge(registrationEdge(e, l, poses[e], result));
  return record;
}

// Optimizes the graph and takes its poses; the summary keeps the first pass's initial cost.
void optimizeGraph(int pass, ClosureGraph& graph, RevolutionClosure& closure) {
  const PoseGraphSummary optimized = graph.graph().optimize();
  if (pass == 0) closure.summary.graph_initial_cost = optimized.initial_cost;
  closure.summary.graph_final_cost = optimized.final_cost;
  closure.summary.graph_iterations += optimized.iterations;
  for (std::size_t k = static_cast<std::size_t>(closure.first); k < closure.poses.size(); ++k)
    closure.poses[k] = graph.graph().pose(graph.node(static_cast<int>(k)));
}

// The moving keyframes' poses.
std::vector<Eigen::Isometry3d> movingPoses(const RevolutionClosure& closure) {
  return {closure.poses.begin() + closure.first, closure.poses.end()};
}

void setMovingPoses(const std::vector<Eigen::Isometry3d>& moving, RevolutionClosure& closure) {
  std::copy(moving.begin(), moving.end(), closure.poses.begin() + closure.first);
}

// The fingers keep the object centred, so it turns about a point fixed in the hand: the poses
// keep their rotations and take their translations from that point, whose height is the one
// that makes the cloud most compact (rotation_centre.hpp). Against a settled past the moving
// poses turn from the first keyframe's, and compactness counts the cells they add to the past's.
void turnAboutRotationCentre(const ReconstructorOptions& options, const ReconstructorState& state,
                             RevolutionClosure& closure) {
  if (closure.first == 0) {
    closure.summary.rotation_centre =
        estimateRotationCentre(closure.poses, closure.hand_points, closure.centre_guess,
                               Eigen::Vector3d::UnitZ(), options.rotation_centre);
    closure.poses = aboutFixedCentre(closure.poses, closure.summary.rotation_centre);
    return;
  }
  const Eigen::Isometry3d reference = closure.poses.front();
  const std::vector<Eigen::Isometry3d> moving = movingPoses(closure);
  closure.summary.rotation_centre = estimateRotationCentre(
      reference, moving, closure.hand_points, state.settled_cells, closure.centre_guess,
      Eigen::Vector3d::UnitZ(), options.rotation_centre);
  setMovingPoses(aboutFixedCentre(reference, moving, closure.summary.rotation_centre), closure);
}

// The fingers close on the object's two extremes along the grasp axis, which a lumpy object
// does not have symmetric about the point it turns about: the hand shifts it along that axis
// as it turns. Each pose moves along hand x to where the cloud's extent is centred on its
// keyframe's contacts. The odometry edges of the chain were derived under the fixed-centre
// model, which has no such shift; their translations are re-derived from the centred poses,
// or the next optimization pulls the shift back out through the rotations.
void centreBetweenContacts(const ReconstructorOptions& options, const ReconstructorState& state,
                           RevolutionClosure& closure) {
  const std::size_t count = state.keyframes.size();
  const std::size_t first = static_cast<std::size_t>(closure.first);
  std::vector<double> midpoints(count - first);
  for (std::size_t k = first; k < count; ++k)
    midpoints[k - first] = state.keyframes[k].contacts.midpoint().x();
  setMovingPoses(centredBetweenContacts(movingPoses(closure), closure.hand_points, midpoints,
                                        options.contact_centring_iterations, options.voxel_leaf,
                                        state.settled_cloud),
                 closure);
  const std::vector<Eigen::Isometry3d>& poses = closure.poses;
  for (std::size_t e = 0; e < closure.chain_edges.size(); ++e) {
    if (!state.chain_from_odometry[e]) continue;
    PoseGraphEdge& edge = closure.chain_edges[e];
    if (edge.to < closure.first) continue;  // settled: derived when its revolution closed
    edge.measured.translation() = (poses[edge.from].inverse() * poses[edge.to]).translation();
  }
}

// The rotation centre searched again with the centring's shifts along the grasp axis held
// (estimateShiftedRotationCentre), the poses turned about it and centred anew, round after
// round. Without a settled past only (the shifts are relative to the fixed-centre poses of all
// keyframes), and once a full turn has closed: over part of a turn an offset of the centre along
// x hardly moves the patches (a 40 degree scan of an ellipsoid took one 8 mm off and left its
// cloud 0.55 mm off the surface).
void recentreWithShifts(const ReconstructorOptions& options, const ReconstructorState& state,
                        RevolutionClosure& closure) {
  for (int round = 0; round < options.shifted_centre_rounds; ++round) {
    const Eigen::Vector3d centre = closure.summary.rotation_centre;
    const std::vector<Eigen::Isometry3d> unshifted = aboutFixedCentre(closure.poses, centre);
    std::vector<double> shifts(unshifted.size());
    for (std::size_t k = 0; k < shifts.size(); ++k)
      shifts[k] = closure.poses[k].translation().x() - unshifted[k].translation().x();
    closure.summary.rotation_centre = estimateShiftedRotationCentre(
        closure.poses, closure.hand_points, shifts, centre, options.rotation_centre);
    closure.poses = aboutFixedCentre(closure.poses, closure.summary.rotation_centre);
    centreBetweenContacts(options, state, closure);
  }
}

// A full turn is 2 pi of object rotation over the odometric angle between its keyframes: the
// median of that share over the closures.
double medianTransmission(const std::vector<LoopCandidate>& closures,
                          const std::vector<ContactSignature>& signatures) {
  std::vector<double> shares;
  shares.reserve(closures.size());
  for (const LoopCandidate& closure : closures) {
    shares.push_back(2.0 * M_PI /
                     (signatures[closure.later].turned - signatures[closure.earlier].turned));
  }
  const auto middle = shares.begin() + static_cast<std::ptrdiff_t>(shares.size() / 2);
  std::nth_element(shares.begin(), middle, shares.end());
  return *middle;
}

// The keyframes of revolutions that the next closing does not move (all but the newest
// moving_revolutions - 1 closed ones, the next one being new) are settled from now on: their
// points at the poses this closing gave them join the settled cells and cloud. They all moved
// in this closing, so their hand points are the closure's.
void settle(const RevolutionClosure& closure, const ReconstructorOptions& options,
            ReconstructorState& state) {
  const int revolutions = static_cast<int>(state.revolution_starts.size());  // with the next
  const int oldest_moving = std::max(0, revolutions - options.moving_revolutions);
  const int until = state.revolution_starts[static_cast<std::size_t>(oldest_moving)];
  if (until <= state.settled_until) return;
  Eigen::Index total = 0;
  for (int k = state.settled_until; k < until; ++k)
    total += closure.hand_points[k - closure.first].cols();
  Eigen::Matrix3Xd object(3, total);
  Eigen::Index column = 0;
  for (int k = state.settled_until; k < until; ++k) {
    const Eigen::Matrix3Xd& points = closure.hand_points[k - closure.first];
    object.middleCols(column, points.cols()) = closure.poses[k].inverse() * points;
    column += points.cols();
  }
  state.settled_cells.insert(object);
  const Eigen::Matrix3Xd voxels = voxelDownsample(object, options.voxel_leaf);
  Eigen::Matrix3Xd cloud(3, state.settled_cloud.cols() + voxels.cols());
  cloud << state.settled_cloud, voxels;
  state.settled_cloud.swap(cloud);
  state.settled_until = until;
}

}  // namespace

RevolutionClosure startRevolutionClosure(const ReconstructorState& state,
                                         const ReconstructorOptions& options) {
  const int count = static_cast<int>(state.keyframes.size());
  RevolutionClosure closure;
  closure.first = state.settled_until;
  closure.poses.resize(count);
  for (int k = 0; k < count; ++k)
    closure.poses[k] = state.keyframes[k].pose;
  closure.revolutions = state.revolutions;
  closure.new_revolutions =
      findRevolutionCandidates(state.signatures, state.revolution_first, options.revolution_search);
  closure.revolutions.insert(closure.revolutions.end(), closure.new_revolutions.begin(),
                             closure.new_revolutions.end());
  // The rotation-centre search starts at the mean contact midpoint and moves along the hand's
  // z (the fingers centre the object along x; its height below the roller axes is unknown).
  closure.hand_points.resize(count - closure.first);
  for (int k = 0; k < count; ++k) {
    closure.centre_guess += state.keyframes[k].contacts.midpoint() / count;
    if (k < closure.first) continue;
    Eigen::Matrix3Xd normals(3, 0);
    Eigen::Matrix3Xd& points = closure.hand_points[k - closure.first];
    points.resize(3, 0);
    stackPatches(state.keyframes[k].patches, state.keyframes[k].touching,
                 Eigen::Isometry3d::Identity(), points, normals);
  }
  closure.centre_known = state.centre_known;
  closure.chain_edges = state.chain_edges;
  closure.centre = state.centre;
  return closure;
}

void runClosurePass(int pass, bool last_pass, const ReconstructorOptions& options,
                    ReconstructorState& state, RevolutionClosure& closure) {
  const ClosureCandidates found =
      closureCandidates(pass, state.keyframes, closure, options.loop_search);
  closure.summary.loop_candidates = static_cast<int>(found.candidates.size());
  ClosureGraph graph(closure);
  closure.loops.clear();
  for (std::size_t c = 0; c < found.candidates.size(); ++c) {
    const bool full_turn = c >= found.by_footprint;
    closure.loops.push_back(
        addClosure(found.candidates[c], full_turn, options, state, closure, graph));
  }
  optimizeGraph(pass, graph, closure);
  if (!options.fixed_rotation_centre) return;
  turnAboutRotationCentre(options, state, closure);
  if (last_pass && options.contact_centring_iterations > 0) {
    centreBetweenContacts(options, state, closure);
    // The centre's offset along x shows only in a turn that comes round to where it started.
    if (closure.first == 0 && !closure.revolutions.empty()) {
      recentreWithShifts(options, state, closure);
    }
  }
  closure.centre = closure.summary.rotation_centre;
  closure.centre_known = true;
}

RevolutionSummary commitRevolutionClosure(RevolutionClosure closure,
                                          const ReconstructorOptions& options,
                                          ReconstructorState& state) {
  RevolutionSummary summary = closure.summary;
  summary.loop_closures = 0;
  for (const LoopClosureRecord& loop : closure.loops)
    if (loop.in_graph) ++summary.loop_closures;

  const int count = static_cast<int>(state.keyframes.size());
  const Eigen::Isometry3d since_last = state.tracked * state.keyframes.back().pose.inverse();
  for (int k = 0; k < count; ++k)
    state.keyframes[k].pose = closure.poses[k];
  state.chain_edges = std::move(closure.chain_edges);
  state.tracked = geometry::nearestRigid(since_last * closure.poses.back());
  state.revolution_first = count;
  state.revolution_starts.push_back(count);
  if (options.moving_revolutions > 0) settle(closure, options, state);
  if (!closure.new_revolutions.empty()) {
    state.transmission = medianTransmission(closure.new_revolutions, state.signatures);
    summary.transmission = state.transmission;
  }
  state.centre_known = closure.centre_known;
  state.centre = closure.centre;
  state.revolutions = std::move(closure.revolutions);
  state.full_turn_detected = false;
  state.full_turn_keyframe = -1;
  // The still-object test restarts in the next revolution (its keyframes are not dropped).
  state.still_reference = -1;
  state.still = false;
  state.loops.insert(state.loops.end(), closure.loops.begin(), closure.loops.end());
  return summary;
}

}  // namespace tactex::estimation::detail
