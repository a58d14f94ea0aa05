// The reconstruction pipeline. Per frame: validate, back-project, odometry step. Per keyframe
// (every few degrees): ICP against the previous keyframe seeded by odometry, and two chain
// edges for the pose graph (odometry, and ICP when accepted). Per revolution: loop closures
// by footprint search + ICP against a submap of earlier keyframes, then Gauss-Newton over the
// whole graph. Everything that can throw runs before the state is touched.
#include "tactex/estimation/reconstruction/tactile_reconstructor.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "tactex/estimation/reconstruction/cloud_merge.hpp"
#include "tactex/estimation/reconstruction/pose_graph.hpp"
#include "tactex/estimation/reconstruction/rolling_odometry.hpp"
#include "tactex/estimation/reconstruction/rotation_centre.hpp"
#include "tactex/estimation/reconstruction/tactile_patch.hpp"
#include "tactex/geometry/se3.hpp"

namespace tactex::estimation {
namespace {

struct Keyframe {
  double time = 0.0;
  double turned = 0.0;
  std::array<TactilePatch, 2> patches;  // hand frame at this keyframe, compacted
  std::array<bool, 2> touching{false, false};
  ContactEstimate contacts;                                // hand frame, at this keyframe
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // hand <- object
};

Eigen::Isometry3d translationOf(const Eigen::Vector3d& offset) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.translation() = offset;
  return motion;
}

// Both touching patches side by side, optionally moved by `motion`.
void stackPatches(const std::array<TactilePatch, 2>& patches, const std::array<bool, 2>& touching,
                  const Eigen::Isometry3d& motion, Eigen::Matrix3Xd& points,
                  Eigen::Matrix3Xd& normals) {
  Eigen::Index total = points.cols();
  Eigen::Index added = 0;
  for (int s = 0; s < 2; ++s)
    if (touching[s]) added += patches[s].count;
  points.conservativeResize(3, total + added);
  normals.conservativeResize(3, total + added);
  for (int s = 0; s < 2; ++s) {
    if (!touching[s]) continue;
    const Eigen::Index n = patches[s].count;
    points.middleCols(total, n) = motion * patches[s].pointView();
    normals.middleCols(total, n) = motion.linear() * patches[s].normalView();
    total += n;
  }
}

// Information of the right twist on an odometry edge Z (object frame of the later keyframe):
// the turned angle is uncertain in proportion to itself (slip), about an axis through the
// contact midpoint `pivot` (object coordinates); the rest gets the floors.
geometry::Matrix6d odometryInformation(const Eigen::Isometry3d& step, const Eigen::Vector3d& pivot,
                                       const ReconstructorOptions& options) {
  const Eigen::AngleAxisd rotation(step.linear());
  const double along =
      options.odometry_relative_sigma * rotation.angle() + options.odometry_rotation_sigma;
  const Eigen::Vector3d axis =
      rotation.angle() > 1e-9 ? Eigen::Vector3d(rotation.axis()) : Eigen::Vector3d::UnitY();
  const double floor2 = options.odometry_rotation_sigma * options.odometry_rotation_sigma;
  const Eigen::Matrix3d rotation_covariance =
      floor2 * Eigen::Matrix3d::Identity() + (along * along - floor2) * axis * axis.transpose();
  // A rotation omega about the pivot is the twist (omega, pivot x omega).
  Eigen::Matrix<double, 6, 3> lever;
  lever.topRows<3>().setIdentity();
  lever.bottomRows<3>() = geometry::skew(pivot);
  geometry::Matrix6d covariance = lever * rotation_covariance * lever.transpose();
  covariance.bottomRightCorner<3, 3>() += options.odometry_translation_sigma *
                                          options.odometry_translation_sigma *
                                          Eigen::Matrix3d::Identity();
  return covariance.inverse();
}

// Edge from an accepted registration A = X_from * X_to^-1 (target = hand at `from`):
// Z = X_from^-1 A^-1 X_from, and its information moved from A's left twist to Z's right twist.
PoseGraphEdge registrationEdge(int from, int to, const Eigen::Isometry3d& from_pose,
                               const RegistrationResult& result) {
  PoseGraphEdge edge;
  edge.from = from;
  edge.to = to;
  edge.measured = from_pose.inverse() * result.target_from_source.inverse() * from_pose;
  const geometry::Matrix6d ad = geometry::adjoint(from_pose);
  edge.information = ad.transpose() * result.information * ad;
  edge.information = 0.5 * (edge.information + edge.information.transpose());
  return edge;
}

// A roller that lost touch has no tactile contact; the fallback (the bare roller surface)
// would move the rotation centre by the object's contact offset. Keep the last midpoint and
// half-separation instead and mirror the touching side's contact about it.
ContactEstimate completeContacts(const ContactEstimate& now, const ContactEstimate& last) {
  if (now.from_tactile[0] && now.from_tactile[1]) return now;
  ContactEstimate completed = last;
  completed.from_tactile = now.from_tactile;
  const Eigen::Vector3d pivot = last.midpoint();
  for (int s = 0; s < 2; ++s) {
    if (now.from_tactile[s]) {
      completed.point[s] = now.point[s];
      completed.point[1 - s] = 2.0 * pivot - now.point[s];
    }
  }
  return completed;
}

// Contacts for the odometry step between two readings: the average of both ends.
ContactEstimate stepContacts(const ContactEstimate& before, const ContactEstimate& now) {
  const ContactEstimate after = completeContacts(now, before);
  ContactEstimate mean = after;
  for (int s = 0; s < 2; ++s)
    mean.point[s] = 0.5 * (before.point[s] + after.point[s]);
  mean.half_separation = 0.5 * (before.half_separation + after.half_separation);
  return mean;
}

// Information of a full-turn closure's hypothesis (the object back in the same pose in the hand)
// as a left twist in the earlier keyframe's hand frame: a rotation about the contact midpoint
// `pivot` and a translation, each as uncertain as the signature match resolves.
geometry::Matrix6d revolutionInformation(const Eigen::Vector3d& pivot,
                                         const ReconstructorOptions& options) {
  Eigen::Matrix<double, 6, 3> lever;
  lever.topRows<3>().setIdentity();
  lever.bottomRows<3>() = geometry::skew(pivot);
  const double rotation2 = options.revolution_rotation_sigma * options.revolution_rotation_sigma;
  geometry::Matrix6d covariance = rotation2 * lever * lever.transpose();
  covariance.bottomRightCorner<3, 3>() += options.revolution_translation_sigma *
                                          options.revolution_translation_sigma *
                                          Eigen::Matrix3d::Identity();
  return covariance.inverse();
}

FrameUse useOf(const RegistrationResult& result) {
  switch (result.status) {
    case RegistrationStatus::kConstrained:
      return FrameUse::kIcp;
    case RegistrationStatus::kPartiallyConstrained:
      return FrameUse::kIcpPartial;
    case RegistrationStatus::kRejected:
      break;
  }
  return FrameUse::kOdometryFallback;
}

}  // namespace

const char* toString(FrameUse use) {
  switch (use) {
    case FrameUse::kNoContact:
      return "no contact";
    case FrameUse::kOdometry:
      return "odometry";
    case FrameUse::kFirstKeyframe:
      return "first keyframe";
    case FrameUse::kIcp:
      return "icp";
    case FrameUse::kIcpPartial:
      return "icp partial";
    case FrameUse::kOdometryFallback:
      return "odometry fallback";
  }
  return "unknown";
}

struct TactileReconstructor::State {
  explicit State(const ReconstructorOptions& options)
      : sequential(options.sequential), loop(options.loop), revisit(options.revisit) {}

  bool started = false;
  int revolution_first = 0;  // first keyframe after the previous closeRevolution()
  bool full_turn_detected = false;
  bool centre_known = false;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // hand frame, see rotation_centre.hpp
  // Object turn per odometric turn while rolling, from the full-turn closures (1: not known).
  double transmission = 1.0;
  std::vector<Keyframe> keyframes;
  std::vector<ContactSignature> signatures;  // one per keyframe
  std::vector<LoopCandidate> revolutions;    // full-turn closures of the closed revolutions
  std::vector<PoseGraphEdge> chain_edges;    // odometry + sequential ICP, kept across revolutions
  std::vector<bool> chain_from_odometry;     // per chain edge: odometry (not a registration)
  std::vector<LoopClosureRecord> loops;
  std::vector<FrameRecord> records;
  Eigen::Isometry3d tracked = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d odometry = Eigen::Isometry3d::Identity();
  double turned = 0.0;
  double last_time = 0.0;
  robot::JointVector last_joints = robot::JointVector::Zero();
  ContactEstimate last_contacts;
  std::array<TactilePatch, 2> scratch;
  PatchRegistration sequential;  // target: the newest keyframe
  PatchRegistration loop;        // full-turn closures
  PatchRegistration revisit;     // footprint closures
};

TactileReconstructor::TactileReconstructor(const robot::GripperModel& model,
                                           const ReconstructorOptions& options)
    : model_(model), options_(options), state_(std::make_unique<State>(options)) {
  model_.validate();
  if (!(options.keyframe_angle > 0.0) || !(options.keyframe_translation > 0.0) ||
      !(options.voxel_leaf > 0.0) || options.min_contact_pixels < 1) {
    throw std::invalid_argument(
        "ReconstructorOptions: keyframe_angle, keyframe_translation, voxel_leaf must be > 0 and "
        "min_contact_pixels >= 1");
  }
}

TactileReconstructor::~TactileReconstructor() = default;
TactileReconstructor::TactileReconstructor(TactileReconstructor&&) noexcept = default;
TactileReconstructor& TactileReconstructor::operator=(TactileReconstructor&&) noexcept = default;

void TactileReconstructor::addFrame(const robot::SensorFrame& frame) {
  robot::validateSensorFrame(frame, model_);
  State& state = *state_;
  if (state.started && frame.time < state.last_time) {
    std::ostringstream message;
    message << "TactileReconstructor::addFrame: time " << frame.time
            << " s is before the previous frame's " << state.last_time << " s";
    throw std::invalid_argument(message.str());
  }
  for (robot::Side side : robot::kBothSides) {
    backProjectMap(model_, side, frame.joints, frame.tactile[robot::index(side)],
                   state.scratch[robot::index(side)]);
  }
  const ContactEstimate contacts =
      estimateContacts(model_, frame.joints, state.scratch, options_.min_contact_pixels);
  const std::array<bool, 2> touching = contacts.from_tactile;
  FrameRecord record;
  record.time = frame.time;

  Keyframe keyframe;
  keyframe.time = frame.time;
  keyframe.touching = touching;
  std::vector<PoseGraphEdge> new_edges;
  std::vector<bool> new_from_odometry;
  Eigen::Isometry3d tracked;
  Eigen::Isometry3d odometry;
  double turned = state.turned;

  if (!state.started) {
    if (!touching[0] && !touching[1]) {
      record.use = FrameUse::kNoContact;
      state.records.push_back(record);
      return;
    }
    tracked = odometry = translationOf(contacts.midpoint());
    record.use = FrameUse::kFirstKeyframe;
  } else {
    const ContactEstimate mean = stepContacts(state.last_contacts, contacts);
    const Eigen::Isometry3d step = rollingIncrement(model_, state.last_joints, frame.joints, mean,
                                                    options_.pitch_drags_object);
    // The tracker uses what the closed revolutions taught: the share of the roll that reaches
    // the object (slip), and the hand-frame rotation centre. The odometry alone, kept for
    // comparison, uses neither.
    Eigen::Isometry3d tracked_step = step;
    if (state.transmission != 1.0) {
      robot::JointVector slipped = frame.joints;
      for (robot::Side side : robot::kBothSides) {
        const int roll = robot::rollJoint(side);
        slipped[roll] = state.last_joints[roll] +
                        state.transmission * (frame.joints[roll] - state.last_joints[roll]);
      }
      tracked_step =
          rollingIncrement(model_, state.last_joints, slipped, mean, options_.pitch_drags_object);
    }
    if (state.centre_known) {
      tracked_step.translation() = state.centre - tracked_step.linear() * state.centre;
    }
    tracked = geometry::nearestRigid(tracked_step * state.tracked);
    odometry = geometry::nearestRigid(step * state.odometry);
    turned += geometry::rotationAngle(step.linear());
    record.use = FrameUse::kOdometry;

    const Keyframe& previous = state.keyframes.back();
    const Eigen::Isometry3d since = tracked * previous.pose.inverse();  // hand-frame motion
    const Eigen::Vector3d pivot = mean.midpoint();
    const bool moved_enough = geometry::rotationAngle(since.linear()) >= options_.keyframe_angle ||
                              (since * pivot - pivot).norm() >= options_.keyframe_translation;
    if (moved_enough && (touching[0] || touching[1])) {
      Eigen::Matrix3Xd points(3, 0), normals(3, 0);
      if (options_.sequential_icp) {
        stackPatches(state.scratch, touching, Eigen::Isometry3d::Identity(), points, normals);
      }
      RegistrationResult result;
      result.reason = "sequential ICP off";
      if (options_.sequential_icp) {
        result = state.sequential.align(points, normals, previous.pose * tracked.inverse());
      }
      const int from = static_cast<int>(state.keyframes.size()) - 1;
      PoseGraphEdge odometry_edge;
      odometry_edge.from = from;
      odometry_edge.to = from + 1;
      odometry_edge.measured = previous.pose.inverse() * tracked;
      odometry_edge.information =
          odometryInformation(odometry_edge.measured, tracked.inverse() * pivot, options_);
      new_edges.push_back(odometry_edge);
      new_from_odometry.push_back(true);
      record.use = useOf(result);
      record.icp_rms = result.rms_residual;
      record.icp_inliers = result.inlier_fraction;
      record.icp_reason = result.reason;
      if (result.status != RegistrationStatus::kRejected) {
        tracked = geometry::nearestRigid(result.target_from_source.inverse() * previous.pose);
        new_edges.push_back(registrationEdge(from, from + 1, previous.pose, result));
        new_from_odometry.push_back(false);
      }
    }
  }

  const ContactEstimate completed =
      state.started ? completeContacts(contacts, state.last_contacts) : contacts;
  const bool is_keyframe = record.use != FrameUse::kOdometry;
  if (is_keyframe) {
    keyframe.contacts = completed;
    for (int s = 0; s < 2; ++s)
      keyframe.patches[s] = state.scratch[s].compacted();
    keyframe.pose = tracked;
    keyframe.turned = turned;
    if (options_.sequential_icp) {
      Eigen::Matrix3Xd points(3, 0), normals(3, 0);
      stackPatches(keyframe.patches, touching, Eigen::Isometry3d::Identity(), points, normals);
      PatchRegistration next_target(options_.sequential);
      next_target.setTarget(points, normals);
      // Commit: nothing below throws except allocation.
      state.sequential = std::move(next_target);
    }
    record.keyframe = static_cast<int>(state.keyframes.size());
    ContactSignature signature;
    signature.turned = turned;
    signature.contact = completed.point;
    // A contact too small to steer the odometry still locates itself well (the depth-weighted
    // centre of a few pixels), and the signature needs both sides as often as possible.
    for (int s = 0; s < 2; ++s) {
      signature.touching[s] = state.scratch[s].count >= options_.signature_min_pixels;
      if (signature.touching[s]) signature.contact[s] = state.scratch[s].contactPoint();
    }
    for (robot::Side side : robot::kBothSides) {
      signature.pitch[robot::index(side)] = frame.joints[robot::pitchJoint(side)];
    }
    state.signatures.push_back(signature);
    LoopCandidate match;
    state.full_turn_detected = state.full_turn_detected ||
                               matchFullTurn(state.signatures, state.revolution_first,
                                             record.keyframe, options_.revolution_search, match);
    state.keyframes.push_back(std::move(keyframe));
    state.chain_edges.insert(state.chain_edges.end(), new_edges.begin(), new_edges.end());
    state.chain_from_odometry.insert(state.chain_from_odometry.end(), new_from_odometry.begin(),
                                     new_from_odometry.end());
  }
  state.started = true;
  state.tracked = tracked;
  state.odometry = odometry;
  state.turned = turned;
  state.last_time = frame.time;
  state.last_joints = frame.joints;
  state.last_contacts = completed;
  state.records.push_back(record);
}

namespace {

// The fingers close on the object's two extremes along the grasp axis, which a lumpy object
// does not have symmetric about the point it turns about: the hand shifts it along that axis
// as it turns (up to ~7 mm on canonical object 0). Each pose moves along hand x to where the
// cloud's extent is centred on its keyframe's contacts. The odometry edges of the chain were
// derived under the fixed-centre model, which has no such shift; their translations are
// re-derived from the centred poses, or the next optimization pulls the shift back out
// through the rotations (final drift of objects 0/1/2 grew to 9.8/4.6/3.0 degrees that way).
void centreBetweenContacts(const std::vector<double>& contact_midpoint_x,
                           const std::vector<Eigen::Matrix3Xd>& hand_points,
                           const std::vector<bool>& from_odometry,
                           const ReconstructorOptions& options,
                           std::vector<PoseGraphEdge>& chain_edges,
                           std::vector<Eigen::Isometry3d>& poses) {
  poses = centredBetweenContacts(poses, hand_points, contact_midpoint_x,
                                 options.contact_centring_iterations, options.voxel_leaf);
  for (std::size_t e = 0; e < chain_edges.size(); ++e) {
    if (!from_odometry[e]) continue;
    PoseGraphEdge& edge = chain_edges[e];
    edge.measured.translation() = (poses[edge.from].inverse() * poses[edge.to]).translation();
  }
}

}  // namespace

RevolutionSummary TactileReconstructor::closeRevolution() {
  State& state = *state_;
  RevolutionSummary summary;
  const int count = static_cast<int>(state.keyframes.size());
  if (count < 2) return summary;

  std::vector<Eigen::Isometry3d> poses(count);
  for (int k = 0; k < count; ++k)
    poses[k] = state.keyframes[k].pose;
  // Full-turn closures from the hand-frame contacts: independent of the chain's drift, so found
  // once; the footprint search below needs the poses and is redone after each optimization.
  // Earlier revolutions' closures stay in the graph (their hypothesis does not depend on the
  // poses); without them this revolution's loop would be free to bend the earlier sections.
  std::vector<LoopCandidate> revolutions = state.revolutions;
  const std::vector<LoopCandidate> new_revolutions = findRevolutionCandidates(
      state.signatures, state.revolution_first, options_.revolution_search);
  revolutions.insert(revolutions.end(), new_revolutions.begin(), new_revolutions.end());
  // Each keyframe's touching patches in its hand frame, and the mean contact midpoint: the
  // rotation-centre search starts there and moves along the hand's z (the fingers centre the
  // object along x; its height below the roller axes is what is unknown).
  std::vector<Eigen::Matrix3Xd> hand_points(count);
  Eigen::Vector3d centre_guess = Eigen::Vector3d::Zero();
  for (int k = 0; k < count; ++k) {
    Eigen::Matrix3Xd normals(3, 0);
    hand_points[k].resize(3, 0);
    stackPatches(state.keyframes[k].patches, state.keyframes[k].touching,
                 Eigen::Isometry3d::Identity(), hand_points[k], normals);
    centre_guess += state.keyframes[k].contacts.midpoint() / count;
  }
  bool centre_known = state.centre_known;
  // The centring re-derives the odometry edges; like the poses they are committed at the end.
  std::vector<PoseGraphEdge> chain_edges = state.chain_edges;
  Eigen::Vector3d centre = state.centre;
  std::vector<LoopClosureRecord> loops;
  for (int pass = 0; pass < std::max(1, options_.loop_passes); ++pass) {
    std::vector<KeyframeFootprint> footprints(count);
    for (int k = 0; k < count; ++k) {
      const Keyframe& keyframe = state.keyframes[k];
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
    // The first pass closes the full turns alone: before that the poses can be tens of degrees
    // off, and patches that only seem to overlap under them register to false minima.
    std::vector<LoopCandidate> candidates;
    if (pass > 0) candidates = findLoopCandidates(footprints, options_.loop_search);
    const std::size_t by_footprint = candidates.size();
    candidates.insert(candidates.end(), revolutions.begin(), revolutions.end());
    summary.loop_candidates = static_cast<int>(candidates.size());

    PoseGraph graph;
    for (const Eigen::Isometry3d& pose : poses)
      graph.addNode(pose);
    for (const PoseGraphEdge& edge : chain_edges)
      graph.addEdge(edge);
    loops.clear();
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      const LoopCandidate& candidate = candidates[c];
      const bool full_turn = c >= by_footprint;
      const int e = candidate.earlier;
      const int l = candidate.later;
      Eigen::Matrix3Xd target(3, 0), target_normals(3, 0);
      for (int m = std::max(0, e - options_.loop_submap_half_width);
           m <= std::min(count - 1, e + options_.loop_submap_half_width); ++m) {
        if (m == l) continue;
        stackPatches(state.keyframes[m].patches, state.keyframes[m].touching,
                     poses[e] * poses[m].inverse(), target, target_normals);
      }
      Eigen::Matrix3Xd source(3, 0), source_normals(3, 0);
      stackPatches(state.keyframes[l].patches, state.keyframes[l].touching,
                   Eigen::Isometry3d::Identity(), source, source_normals);
      PatchRegistration& registration = full_turn ? state.loop : state.revisit;
      registration.setTarget(target, target_normals);
      const Eigen::Vector3d pivot = state.keyframes[e].contacts.midpoint();
      // A full turn brings the object back to the same pose in the hand.
      const Eigen::Isometry3d seed = full_turn ? Eigen::Isometry3d::Identity()
                                               : Eigen::Isometry3d(poses[e] * poses[l].inverse());
      RegistrationResult result = registration.align(source, source_normals, seed);
      LoopClosureRecord loop_record{
          e,
          l,
          result.status,
          geometry::rotationAngle((result.target_from_source * seed.inverse()).linear()),
          result.rms_residual,
          full_turn};
      loops.push_back(loop_record);
      // A full turn is detected by its contacts; ICP only refines it. Small patches often fail
      // ICP's checks, and the hypothesis then stands alone (result holds the seed, no
      // information).
      if (result.status == RegistrationStatus::kRejected && !full_turn) continue;
      if (full_turn) {
        result.information += revolutionInformation(pivot, options_);
      }
      graph.addEdge(registrationEdge(e, l, poses[e], result));
    }
    const PoseGraphSummary optimized = graph.optimize();
    if (pass == 0) summary.graph_initial_cost = optimized.initial_cost;
    summary.graph_final_cost = optimized.final_cost;
    summary.graph_iterations += optimized.iterations;
    for (int k = 0; k < count; ++k)
      poses[k] = graph.pose(k);
    if (options_.fixed_rotation_centre) {
      summary.rotation_centre = estimateRotationCentre(
          poses, hand_points, centre_guess, Eigen::Vector3d::UnitZ(), options_.rotation_centre);
      poses = aboutFixedCentre(poses, summary.rotation_centre);
      const bool last_pass = pass == std::max(1, options_.loop_passes) - 1;
      if (last_pass && options_.contact_centring_iterations > 0) {
        std::vector<double> midpoints(count);
        for (int k = 0; k < count; ++k)
          midpoints[k] = state.keyframes[k].contacts.midpoint().x();
        centreBetweenContacts(midpoints, hand_points, state.chain_from_odometry, options_,
                              chain_edges, poses);
      }
      centre = summary.rotation_centre;
      centre_known = true;
    }
  }
  summary.loop_closures = 0;
  for (const LoopClosureRecord& loop : loops)
    if (loop.status != RegistrationStatus::kRejected || loop.full_turn) ++summary.loop_closures;

  // Commit: the tracker keeps its motion since the newest keyframe, now on the optimized pose.
  const Eigen::Isometry3d since_last = state.tracked * state.keyframes.back().pose.inverse();
  for (int k = 0; k < count; ++k)
    state.keyframes[k].pose = poses[k];
  state.chain_edges = std::move(chain_edges);
  state.tracked = geometry::nearestRigid(since_last * poses.back());
  state.revolution_first = count;
  if (!new_revolutions.empty()) {
    // A full turn is 2 pi of object rotation over the odometric angle between its keyframes.
    std::vector<double> shares;
    for (const LoopCandidate& closure : new_revolutions) {
      shares.push_back(
          2.0 * M_PI /
          (state.signatures[closure.later].turned - state.signatures[closure.earlier].turned));
    }
    std::nth_element(shares.begin(), shares.begin() + shares.size() / 2, shares.end());
    state.transmission = shares[shares.size() / 2];
    summary.transmission = state.transmission;
  }
  state.centre_known = centre_known;
  state.centre = centre;
  state.revolutions = std::move(revolutions);
  state.full_turn_detected = false;
  state.loops.insert(state.loops.end(), loops.begin(), loops.end());
  return summary;
}

Eigen::Matrix3Xd TactileReconstructor::cloud() const {
  Eigen::Matrix3Xd points(3, 0), normals(3, 0);
  for (const Keyframe& keyframe : state_->keyframes) {
    stackPatches(keyframe.patches, keyframe.touching, keyframe.pose.inverse(), points, normals);
  }
  return voxelDownsample(points, options_.voxel_leaf);
}

bool TactileReconstructor::tracking() const {
  return state_->started;
}
Eigen::Isometry3d TactileReconstructor::currentPose() const {
  return state_->tracked;
}
Eigen::Isometry3d TactileReconstructor::odometryPose() const {
  return state_->odometry;
}
double TactileReconstructor::turnedAngle() const {
  return state_->turned;
}
bool TactileReconstructor::fullTurnDetected() const {
  return state_->full_turn_detected;
}

std::vector<Eigen::Isometry3d> TactileReconstructor::keyframePoses() const {
  std::vector<Eigen::Isometry3d> poses;
  for (const Keyframe& keyframe : state_->keyframes)
    poses.push_back(keyframe.pose);
  return poses;
}

std::vector<double> TactileReconstructor::keyframeTimes() const {
  std::vector<double> times;
  for (const Keyframe& keyframe : state_->keyframes)
    times.push_back(keyframe.time);
  return times;
}

const std::vector<FrameRecord>& TactileReconstructor::frameRecords() const {
  return state_->records;
}

const std::vector<LoopClosureRecord>& TactileReconstructor::loopClosures() const {
  return state_->loops;
}

FrameReconstruction reconstructFromFrames(const std::vector<robot::SensorFrame>& frames,
                                          const robot::GripperModel& model,
                                          const ReconstructorOptions& options) {
  TactileReconstructor reconstructor(model, options);
  for (const robot::SensorFrame& frame : frames)
    reconstructor.addFrame(frame);
  FrameReconstruction result;
  result.summary = reconstructor.closeRevolution();
  result.cloud = reconstructor.cloud();
  result.keyframe_poses = reconstructor.keyframePoses();
  result.frames = reconstructor.frameRecords();
  result.loops = reconstructor.loopClosures();
  return result;
}

}  // namespace tactex::estimation
