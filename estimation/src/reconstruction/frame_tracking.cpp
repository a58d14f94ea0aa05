#include "frame_tracking.hpp"

#include <sstream>
#include <stdexcept>
#include <utility>

#include "pose_graph_edges.hpp"
#include "still_object.hpp"
#include "tactex/estimation/reconstruction/rolling_odometry.hpp"
#include "tactex/geometry/se3.hpp"

namespace tactex::estimation::detail {
namespace {

Eigen::Isometry3d translationOf(const Eigen::Vector3d& offset) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.translation() = offset;
  return motion;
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

// The odometry step `step` (from joints `before` to `after`, contacts `mean`) with what the
// closed revolutions taught: the share of the roll that reaches the object (slip), and the
// hand-frame rotation centre. The odometry alone, kept for comparison, uses neither.
Eigen::Isometry3d trackedIncrement(const robot::GripperModel& model,
                                   const ReconstructorOptions& options,
                                   const ReconstructorState& state,
                                   const robot::JointVector& before,
                                   const robot::JointVector& after, const ContactEstimate& mean,
                                   const Eigen::Isometry3d& step) {
  Eigen::Isometry3d tracked_step = step;
  if (state.transmission != 1.0) {
    robot::JointVector slipped = after;
    for (robot::Side side : robot::kBothSides) {
      const int roll = robot::rollJoint(side);
      slipped[roll] = before[roll] + state.transmission * (after[roll] - before[roll]);
    }
    tracked_step = rollingIncrement(model, before, slipped, mean, options.pitch_drags_object);
  }
  if (state.centre_known) {
    tracked_step.translation() = state.centre - tracked_step.linear() * state.centre;
  }
  return tracked_step;
}

// Keyframe decision: the hand-frame motion from the newest keyframe's pose to `tracked` turns by
// keyframe_angle or moves the contact midpoint `pivot` (hand frame) by keyframe_translation,
// and some roller touches.
bool movedToNewKeyframe(const ReconstructorOptions& options,
                        const Eigen::Isometry3d& newest_keyframe_pose,
                        const Eigen::Isometry3d& tracked, const Eigen::Vector3d& pivot,
                        const std::array<bool, 2>& touching) {
  const Eigen::Isometry3d since = tracked * newest_keyframe_pose.inverse();  // hand-frame motion
  const bool moved_enough = geometry::rotationAngle(since.linear()) >= options.keyframe_angle ||
                            (since * pivot - pivot).norm() >= options.keyframe_translation;
  return moved_enough && (touching[0] || touching[1]);
}

// Sequential ICP of the frame's touching patches onto the newest keyframe (the target of
// `registration`) from `seed` (newest keyframe's hand <- this frame's hand); rejected with the
// reason "sequential ICP off" when options.sequential_icp is false.
RegistrationResult registerOnNewestKeyframe(const ReconstructorOptions& options,
                                            PatchRegistration& registration,
                                            const std::array<TactilePatch, 2>& patches,
                                            const std::array<bool, 2>& touching,
                                            const Eigen::Isometry3d& seed) {
  RegistrationResult result;
  result.reason = "sequential ICP off";
  if (!options.sequential_icp) return result;
  Eigen::Matrix3Xd points(3, 0), normals(3, 0);
  stackPatches(patches, touching, Eigen::Isometry3d::Identity(), points, normals);
  return registration.align(points, normals, seed);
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

// The chain edges from the newest keyframe `from` (pose from_pose) to the frame of `update`:
// odometry always, the sequential registration when it was accepted (which then also corrects
// the tracked pose).
void addChainEdges(const ReconstructorOptions& options, int from,
                   const Eigen::Isometry3d& from_pose, const Eigen::Vector3d& pivot,
                   const RegistrationResult& result, FrameUpdate& update) {
  update.chain_edges.push_back(odometryEdge(from, from_pose, update.tracked, pivot, options));
  update.chain_from_odometry.push_back(true);
  update.record.use = useOf(result);
  update.record.icp_rms = result.rms_residual;
  update.record.icp_inliers = result.inlier_fraction;
  update.record.icp_reason = result.reason;
  if (result.status != RegistrationStatus::kRejected) {
    update.tracked = geometry::nearestRigid(result.target_from_source.inverse() * from_pose);
    update.chain_edges.push_back(registrationEdge(from, from + 1, from_pose, result));
    update.chain_from_odometry.push_back(false);
  }
}

// The keyframe `update` makes, with compacted copies of the frame's patches.
Keyframe makeKeyframe(const FrameUpdate& update, const std::array<TactilePatch, 2>& patches,
                      const std::array<bool, 2>& touching) {
  Keyframe keyframe;
  keyframe.time = update.record.time;
  keyframe.touching = touching;
  keyframe.contacts = update.contacts;
  for (int s = 0; s < 2; ++s)
    keyframe.patches[s] = patches[s].compacted();
  keyframe.pose = update.tracked;
  keyframe.turned = update.turned;
  return keyframe;
}

// A registration with `keyframe`'s patches as target, for the next keyframe's sequential ICP.
PatchRegistration sequentialTarget(const Keyframe& keyframe, const RegistrationOptions& options) {
  Eigen::Matrix3Xd points(3, 0), normals(3, 0);
  stackPatches(keyframe.patches, keyframe.touching, Eigen::Isometry3d::Identity(), points, normals);
  PatchRegistration target(options);
  target.setTarget(points, normals);
  return target;
}

// The keyframe's contact signature (loop_closure.hpp): the completed contacts, and each side's
// own contact point where its patch has at least `min_pixels` points. A contact too small to
// steer the odometry still locates itself well (the depth-weighted centre of a few pixels), and
// the signature needs both sides as often as possible.
ContactSignature makeSignature(double turned, const ContactEstimate& completed,
                               const std::array<TactilePatch, 2>& patches,
                               const robot::JointVector& joints, int min_pixels) {
  ContactSignature signature;
  signature.turned = turned;
  signature.contact = completed.point;
  for (int s = 0; s < 2; ++s) {
    signature.touching[s] = patches[s].count >= min_pixels;
    if (signature.touching[s]) signature.contact[s] = patches[s].contactPoint();
  }
  for (robot::Side side : robot::kBothSides) {
    signature.pitch[robot::index(side)] = joints[robot::pitchJoint(side)];
  }
  return signature;
}

// Whether the object has stood still since the still-object reference (still_object.hpp): the
// frame's patches repeat the reference's, and either it was already found still or the turn
// tracked since (within still_max_turn) would have moved the reference's surface visibly. The
// turn is taken about its own axis (rolling turns the object about the rollers' axes, pitching
// about the grasp axis, which leaves contacts on that axis in place) through the learnt
// rotation centre, else the reference's contact midpoint. Along the grasp axis the contacts
// must also have moved by less than half the predicted change: a part round about a point off
// the rotation centre (a sphere primitive) turns under fixed contacts across the axis, and
// only the fingers' opening, noisy as their encoders, shows that it turns.
bool standsStill(const ReconstructorOptions& options, const ReconstructorState& state,
                 const Eigen::Isometry3d& tracked, const std::array<bool, 2>& touching) {
  if (!options.detect_still_object || state.still_reference < 0) return false;
  const Keyframe& reference = state.keyframes[static_cast<std::size_t>(state.still_reference)];
  const double along = options.still_grasp_axis_distance;
  if (!patchesUnchanged(state.scratch, touching, reference, along, options)) return false;
  if (state.still) return true;
  const Eigen::AngleAxisd turn((tracked * reference.pose.inverse()).linear());
  if (turn.angle() > options.still_max_turn || turn.angle() <= 0.0) return false;
  const Eigen::Vector3d centre = state.centre_known ? state.centre : reference.contacts.midpoint();
  const double change =
      turn.angle() * surfaceSweepRate(reference.patches, reference.touching, turn.axis(), centre);
  return change > options.still_visible_change &&
         patchesUnchanged(state.scratch, touching, reference, std::min(along, 0.5 * change),
                          options);
}

// The still-object reference after `added` joined the keyframes: kept while the new keyframe's
// patches repeat it, it is in this revolution and within still_max_turn; else the new one.
int stillReferenceAfter(const ReconstructorOptions& options, const ReconstructorState& state,
                        const Keyframe& added, int added_index) {
  const int reference = state.still_reference;
  if (reference < 0 || reference < state.revolution_first) return added_index;
  const Keyframe& kept = state.keyframes[static_cast<std::size_t>(reference)];
  const double turned = geometry::rotationAngle((added.pose * kept.pose.inverse()).linear());
  if (turned > options.still_max_turn) return added_index;
  return patchesUnchanged(added.patches, added.touching, kept, options.still_grasp_axis_distance,
                          options)
             ? reference
             : added_index;
}

}  // namespace

void validateFrame(const robot::SensorFrame& frame, const robot::GripperModel& model,
                   const ReconstructorState& state) {
  robot::validateSensorFrame(frame, model);
  if (state.started && frame.time < state.last_time) {
    std::ostringstream message;
    message << "TactileReconstructor::addFrame: time " << frame.time
            << " s is before the previous frame's " << state.last_time << " s";
    throw std::invalid_argument(message.str());
  }
}

void backProjectFrame(const robot::GripperModel& model, const robot::SensorFrame& frame,
                      std::array<TactilePatch, 2>& patches) {
  for (robot::Side side : robot::kBothSides) {
    backProjectMap(model, side, frame.joints, frame.tactile[robot::index(side)],
                   patches[robot::index(side)]);
  }
}

FrameRecord noContactRecord(double time) {
  FrameRecord record;
  record.time = time;
  record.use = FrameUse::kNoContact;
  return record;
}

void skipEmptyGrasp(const robot::SensorFrame& frame, ReconstructorState& state) {
  FrameRecord record;
  record.time = frame.time;
  record.use = FrameUse::kEmptyGrasp;
  state.records.push_back(record);
  if (state.started) {
    state.last_time = frame.time;
    state.last_joints = frame.joints;
  }
}

FrameUpdate firstFrame(double time, const ContactEstimate& contacts, double turned) {
  FrameUpdate update;
  update.record.time = time;
  update.record.use = FrameUse::kFirstKeyframe;
  update.tracked = update.odometry = translationOf(contacts.midpoint());
  update.turned = turned;
  update.contacts = contacts;
  return update;
}

FrameUpdate trackFrame(const robot::GripperModel& model, const ReconstructorOptions& options,
                       ReconstructorState& state, const robot::SensorFrame& frame,
                       const ContactEstimate& contacts) {
  const ContactEstimate mean = stepContacts(state.last_contacts, contacts);
  const Eigen::Isometry3d step =
      rollingIncrement(model, state.last_joints, frame.joints, mean, options.pitch_drags_object);
  FrameUpdate update;
  update.record.time = frame.time;
  update.record.use = FrameUse::kOdometry;
  const Eigen::Isometry3d tracked_step =
      trackedIncrement(model, options, state, state.last_joints, frame.joints, mean, step);
  update.tracked = geometry::nearestRigid(tracked_step * state.tracked);
  update.odometry = geometry::nearestRigid(step * state.odometry);
  update.turned = state.turned + geometry::rotationAngle(step.linear());
  if (standsStill(options, state, update.tracked, contacts.from_tactile)) {
    const Keyframe& reference = state.keyframes[static_cast<std::size_t>(state.still_reference)];
    update.record.use = FrameUse::kStill;
    update.tracked = reference.pose;
    update.turned = reference.turned;
    update.still = true;
    update.still_since = state.still_reference;
    update.contacts = completeContacts(contacts, state.last_contacts);
    return update;
  }

  const Keyframe& newest = state.keyframes.back();
  const Eigen::Vector3d pivot = mean.midpoint();
  if (movedToNewKeyframe(options, newest.pose, update.tracked, pivot, contacts.from_tactile)) {
    const RegistrationResult result =
        registerOnNewestKeyframe(options, state.sequential, state.scratch, contacts.from_tactile,
                                 newest.pose * update.tracked.inverse());
    const int from = static_cast<int>(state.keyframes.size()) - 1;
    addChainEdges(options, from, newest.pose, pivot, result, update);
  }
  update.contacts = completeContacts(contacts, state.last_contacts);
  return update;
}

void addKeyframe(const ReconstructorOptions& options, const robot::SensorFrame& frame,
                 const ContactEstimate& contacts, FrameUpdate& update, ReconstructorState& state) {
  Keyframe keyframe = makeKeyframe(update, state.scratch, contacts.from_tactile);
  if (options.sequential_icp) {
    PatchRegistration next_target = sequentialTarget(keyframe, options.sequential);
    // Commit: nothing below throws except allocation.
    state.sequential = std::move(next_target);
  }
  update.record.keyframe = static_cast<int>(state.keyframes.size());
  state.signatures.push_back(makeSignature(update.turned, update.contacts, state.scratch,
                                           frame.joints, options.signature_min_pixels));
  LoopCandidate match;
  if (!state.full_turn_detected &&
      matchFullTurn(state.signatures, state.revolution_first, update.record.keyframe,
                    options.revolution_search, match)) {
    state.full_turn_detected = true;
    state.full_turn_keyframe = update.record.keyframe;
  }
  state.still_reference = stillReferenceAfter(options, state, keyframe, update.record.keyframe);
  state.keyframes.push_back(std::move(keyframe));
  state.chain_edges.insert(state.chain_edges.end(), update.chain_edges.begin(),
                           update.chain_edges.end());
  state.chain_from_odometry.insert(state.chain_from_odometry.end(),
                                   update.chain_from_odometry.begin(),
                                   update.chain_from_odometry.end());
}

void commitFrame(const ReconstructorOptions& options, const robot::SensorFrame& frame,
                 const FrameUpdate& update, ReconstructorState& state) {
  if (update.still) dropKeyframesAfter(update.still_since, options, state);
  state.still = update.still;
  state.started = true;
  state.tracked = update.tracked;
  state.odometry = update.odometry;
  state.turned = update.turned;
  state.last_time = frame.time;
  state.last_joints = frame.joints;
  state.last_contacts = update.contacts;
  state.records.push_back(update.record);
}

}  // namespace tactex::estimation::detail
