// The per-frame steps of TactileReconstructor::addFrame: validation, back-projection, the
// odometry step (with the slip and rotation centre learnt from closed revolutions), the
// still-object test (still_object.hpp), the keyframe decision, sequential registration and the
// chain edges, and the keyframe itself.
// What can throw runs before the state changes: trackFrame() changes nothing but the
// registration's buffers, addKeyframe() builds its registration target first, commitFrame()
// only assigns, appends and drops the keyframes a still object repeated.
// Poses are hand <- object; the hand frame is GripperModel's.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "reconstructor_state.hpp"
#include "tactex/estimation/reconstruction/tactile_reconstructor.hpp"
#include "tactex/robot/gripper_model.hpp"
#include "tactex/robot/sensor_frame.hpp"

namespace tactex::estimation::detail {

// What one frame changes, computed before anything is committed.
struct FrameUpdate {
  FrameRecord record;
  Eigen::Isometry3d tracked = Eigen::Isometry3d::Identity();   // hand <- object after the frame
  Eigen::Isometry3d odometry = Eigen::Isometry3d::Identity();  // the same from odometry alone
  double turned = 0.0;       // rad, odometric, since tracking started
  ContactEstimate contacts;  // both sides (completeContacts), hand frame
  // Chain edges from the newest keyframe to this frame, when it becomes a keyframe.
  std::vector<PoseGraphEdge> chain_edges;
  std::vector<bool> chain_from_odometry;  // per edge: odometry (not a registration)
  // The object stands still (still_object.hpp) since keyframe `still_since`: the keyframes after
  // it are dropped when the frame is committed.
  bool still = false;
  int still_since = -1;

  [[nodiscard]] bool isKeyframe() const {
    return record.use != FrameUse::kOdometry && record.use != FrameUse::kStill;
  }
};

// Throws std::invalid_argument when the frame fails robot::validateSensorFrame, or once
// tracking when its time is before the previous frame's.
void validateFrame(const robot::SensorFrame& frame, const robot::GripperModel& model,
                   const ReconstructorState& state);

// Both rollers' maps as hand-frame patches (reusing the buffers of `patches`).
void backProjectFrame(const robot::GripperModel& model, const robot::SensorFrame& frame,
                      std::array<TactilePatch, 2>& patches);

// The record of a frame before tracking started in which neither roller touches.
[[nodiscard]] FrameRecord noContactRecord(double time);

// A frame whose rollers closed past each other's contact: recorded as an empty grasp, and once
// tracking the next frame's odometry step starts from this frame's joints, so the roll of
// frames with nothing in the hand does not turn the estimate.
void skipEmptyGrasp(const robot::SensorFrame& frame, ReconstructorState& state);

// The first frame in contact: it defines the object frame (origin at the contact midpoint, axes
// of the hand) and becomes the first keyframe.
[[nodiscard]] FrameUpdate firstFrame(double time, const ContactEstimate& contacts, double turned);

// A frame once tracking: the odometry step from the previous frame and, when the object has
// moved enough since the newest keyframe, the keyframe's registration and chain edges. Uses
// state.sequential (the newest keyframe's patches as target) and the frame's patches in
// state.scratch; changes nothing else.
[[nodiscard]] FrameUpdate trackFrame(const robot::GripperModel& model,
                                     const ReconstructorOptions& options, ReconstructorState& state,
                                     const robot::SensorFrame& frame,
                                     const ContactEstimate& contacts);

// Makes the keyframe of `update` (a keyframe update) and adds it with its chain edges and
// signature to the state; notes when its contacts repeat those of one full turn before, and
// makes it the still-object reference unless its contacts repeat the current one's.
void addKeyframe(const ReconstructorOptions& options, const robot::SensorFrame& frame,
                 const ContactEstimate& contacts, FrameUpdate& update, ReconstructorState& state);

// The tracker's state after the frame, and its record; a still frame drops the keyframes made
// since the object stopped.
void commitFrame(const ReconstructorOptions& options, const robot::SensorFrame& frame,
                 const FrameUpdate& update, ReconstructorState& state);

}  // namespace tactex::estimation::detail
