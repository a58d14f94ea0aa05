// The reconstruction pipeline. Per frame (frame_tracking.hpp): validate, back-project, locate
// the contacts, odometry step, and whether the object stands still although the rollers turn
// (then the pose stays and the repeated keyframes go); per keyframe (every few degrees) the
// chain edges for the pose
// graph (odometry, and sequential ICP when on and accepted). Per revolution
// (revolution_closing.hpp): full-turn closures from the contact signatures and footprint
// revisits, ICP against a submap of earlier keyframes, then the pose graph
// (Levenberg-Marquardt) over the revolution's keyframes, those of earlier revolutions fixed.
// Everything that can throw runs before the state is touched.
#include "tactex/estimation/reconstruction/tactile_reconstructor.hpp"

#include <algorithm>
#include <memory>
#include <utility>

#include "frame_tracking.hpp"
#include "reconstructor_state.hpp"
#include "revolution_closing.hpp"
#include "tactex/estimation/reconstruction/cloud_merge.hpp"

namespace tactex::estimation {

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
    case FrameUse::kStill:
      return "still";
    case FrameUse::kEmptyGrasp:
      return "empty grasp";
  }
  return "unknown";
}

TactileReconstructor::TactileReconstructor(const robot::GripperModel& model,
                                           const ReconstructorOptions& options)
    : model_(model), options_(options) {
  model_.validate();
  ReconstructorOptions::parameters().validate(options_);
  state_ = std::make_unique<detail::ReconstructorState>(options_);
}

TactileReconstructor::~TactileReconstructor() = default;
TactileReconstructor::TactileReconstructor(TactileReconstructor&&) noexcept = default;
TactileReconstructor& TactileReconstructor::operator=(TactileReconstructor&&) noexcept = default;

void TactileReconstructor::addFrame(const robot::SensorFrame& frame) {
  detail::ReconstructorState& state = *state_;
  detail::validateFrame(frame, model_, state);
  detail::backProjectFrame(model_, frame, state.scratch);
  const ContactEstimate contacts =
      estimateContacts(model_, frame.joints, state.scratch, options_.min_contact_pixels);
  if (!contacts.holdsSomething()) {
    detail::skipEmptyGrasp(frame, state);
    return;
  }
  if (!state.started && !contacts.from_tactile[0] && !contacts.from_tactile[1]) {
    state.records.push_back(detail::noContactRecord(frame.time));
    return;
  }
  detail::FrameUpdate update = state.started
                                   ? detail::trackFrame(model_, options_, state, frame, contacts)
                                   : detail::firstFrame(frame.time, contacts, state.turned);
  if (update.isKeyframe()) detail::addKeyframe(options_, frame, contacts, update, state);
  detail::commitFrame(options_, frame, update, state);
}

RevolutionSummary TactileReconstructor::closeRevolution() {
  detail::ReconstructorState& state = *state_;
  if (state.keyframes.size() < 2) return {};
  // Nothing new since the last closing, and the closed keyframes stay: nothing to do.
  if (options_.moving_revolutions > 0 &&
      state.revolution_first >= static_cast<int>(state.keyframes.size())) {
    return {};
  }
  detail::RevolutionClosure closure = detail::startRevolutionClosure(state, options_);
  const int passes = std::max(1, options_.loop_passes);
  for (int pass = 0; pass < passes; ++pass) {
    detail::runClosurePass(pass, pass == passes - 1, options_, state, closure);
  }
  return detail::commitRevolutionClosure(std::move(closure), options_, state);
}

Eigen::Matrix3Xd TactileReconstructor::cloud() const {
  Eigen::Matrix3Xd points(3, 0), normals(3, 0);
  for (const detail::Keyframe& keyframe : state_->keyframes) {
    detail::stackPatches(keyframe.patches, keyframe.touching, keyframe.pose.inverse(), points,
                         normals);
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
  for (const detail::Keyframe& keyframe : state_->keyframes)
    poses.push_back(keyframe.pose);
  return poses;
}

std::vector<double> TactileReconstructor::keyframeTimes() const {
  std::vector<double> times;
  for (const detail::Keyframe& keyframe : state_->keyframes)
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
