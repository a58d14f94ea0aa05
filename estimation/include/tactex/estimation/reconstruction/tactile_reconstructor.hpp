// Tactile frames -> object-frame point cloud: back-projection, rolling odometry, ICP between
// neighbouring keyframes, loop closure and pose-graph optimization, voxel-merged cloud.
//
// The object frame is the reconstructor's own: its origin is the contact midpoint of the
// first frame in contact, its axes those of the hand frame then. Nothing about the object is
// known beforehand.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "tactex/estimation/reconstruction/patch_registration.hpp"
#include "tactex/estimation/reconstruction/reconstructor_options.hpp"
#include "tactex/robot/gripper_model.hpp"
#include "tactex/robot/sensor_frame.hpp"

namespace tactex::estimation {

namespace detail {
struct ReconstructorState;
}  // namespace detail

// How a frame was used.
enum class FrameUse {
  kNoContact,         // neither roller touching before tracking started; ignored
  kOdometry,          // between keyframes: odometry only
  kFirstKeyframe,     // defines the object frame
  kIcp,               // keyframe registered by ICP in all directions
  kIcpPartial,        // ICP where the geometry constrains it, odometry elsewhere
  kOdometryFallback,  // keyframe where ICP was rejected: odometry only
  // The object stands still although the rollers turn (its contacts repeat a keyframe's while
  // the turn tracked since would have moved them): the pose stays at that keyframe's.
  kStill,
  // The rollers closed past each other's contact, so nothing is between them (the object
  // dropped out): the pose stays, and the roll of these frames never enters the odometry.
  kEmptyGrasp,
};

[[nodiscard]] const char* toString(FrameUse use);

struct FrameRecord {
  double time = 0.0;
  FrameUse use = FrameUse::kNoContact;
  int keyframe = -1;            // index into keyframePoses(), -1 when not a keyframe
  double icp_rms = 0.0;         // m, point-to-plane residual of the keyframe's ICP
  double icp_inliers = 0.0;     // share of source points with a correspondence
  const char* icp_reason = "";  // why ICP was rejected
};

struct LoopClosureRecord {
  int earlier = 0;  // keyframe indices
  int later = 0;
  RegistrationStatus status = RegistrationStatus::kRejected;
  double correction_angle = 0.0;  // rad the ICP moved the later keyframe from the estimate
  double rms = 0.0;
  // Found by the contact signature (ContactSignature): in the graph even when ICP rejected it,
  // if its revolution could cross-check it (LoopCandidate::cross_checked).
  bool full_turn = false;
  bool in_graph = false;  // the closure joined the pose graph
  // What the closure measured: the later keyframe's hand frame to the earlier one's, for the
  // same object points (the registration's result; its seed when ICP rejected it).
  Eigen::Isometry3d earlier_from_later = Eigen::Isometry3d::Identity();
};

struct RevolutionSummary {
  int loop_candidates = 0;
  int loop_closures = 0;  // in the graph: accepted by ICP, or full turns
  int graph_iterations = 0;
  double graph_initial_cost = 0.0;
  double graph_final_cost = 0.0;
  Eigen::Vector3d rotation_centre = Eigen::Vector3d::Zero();  // hand frame, when estimated
  // Object turn per odometric turn while rolling (median over this revolution's full turns);
  // the tracker scales the roll by it from now on. 1 when no full turn closed.
  double transmission = 1.0;
};

class TactileReconstructor {
 public:
  // Throws std::invalid_argument when the gripper model does not validate, and
  // robot::InvalidParameter (an std::invalid_argument) naming the first option out of its range
  // (ReconstructorOptions::parameters()).
  explicit TactileReconstructor(const robot::GripperModel& model,
                                const ReconstructorOptions& options = {});
  ~TactileReconstructor();
  TactileReconstructor(TactileReconstructor&&) noexcept;
  TactileReconstructor& operator=(TactileReconstructor&&) noexcept;

  // Validates the frame (robot::validateSensorFrame) and tracks it. A frame that throws
  // (NaN, wrong size, time going backwards, crossed contacts) changes nothing.
  void addFrame(const robot::SensorFrame& frame);

  // Detects loop closures over all keyframes so far, registers them, optimizes the pose graph
  // and moves the tracker onto the optimized poses. Call after each revolution (more frames
  // may follow, e.g. the next section).
  RevolutionSummary closeRevolution();

  void setPitchDragsObject(bool drags) { options_.pitch_drags_object = drags; }

  // Merged cloud in the object frame (m), voxel-downsampled; empty before the first contact.
  [[nodiscard]] Eigen::Matrix3Xd cloud() const;

  [[nodiscard]] bool tracking() const;
  // Hand <- object now (after the newest frame); identity before tracking starts.
  [[nodiscard]] Eigen::Isometry3d currentPose() const;
  // Hand <- object at the same instant from odometry alone (never corrected), for comparison.
  [[nodiscard]] Eigen::Isometry3d odometryPose() const;
  [[nodiscard]] std::vector<Eigen::Isometry3d> keyframePoses() const;
  [[nodiscard]] std::vector<double> keyframeTimes() const;
  [[nodiscard]] const std::vector<FrameRecord>& frameRecords() const;
  [[nodiscard]] const std::vector<LoopClosureRecord>& loopClosures() const;
  // Rotation the object has turned since tracking started (sum of step angles), rad.
  [[nodiscard]] double turnedAngle() const;
  // Whether the current revolution (keyframes since the last closeRevolution()) has closed:
  // a keyframe's contacts repeat those of one full turn before (see ContactSignature). The
  // paper's scan rolls until this happens, then moves to the next section.
  [[nodiscard]] bool fullTurnDetected() const;

 private:
  robot::GripperModel model_;
  ReconstructorOptions options_;
  std::unique_ptr<detail::ReconstructorState> state_;
};

// The whole chain for recorded frames (what `tactex reconstruct --frames DIR` runs): every
// frame in order, then closeRevolution().
struct FrameReconstruction {
  Eigen::Matrix3Xd cloud;  // object frame, m
  std::vector<Eigen::Isometry3d> keyframe_poses;
  std::vector<FrameRecord> frames;
  std::vector<LoopClosureRecord> loops;
  RevolutionSummary summary;
};

[[nodiscard]] FrameReconstruction reconstructFromFrames(
    const std::vector<robot::SensorFrame>& frames, const robot::GripperModel& model,
    const ReconstructorOptions& options = {});

}  // namespace tactex::estimation
