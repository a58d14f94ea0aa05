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

#include "tactex/estimation/reconstruction/loop_closure.hpp"
#include "tactex/estimation/reconstruction/patch_registration.hpp"
#include "tactex/estimation/reconstruction/rotation_centre.hpp"
#include "tactex/robot/gripper_model.hpp"
#include "tactex/robot/sensor_frame.hpp"

namespace tactex::estimation {

namespace detail {
struct ReconstructorState;
}  // namespace detail

struct ReconstructorOptions {
  int min_contact_pixels = 20;          // fewer on a roller: that roller is not touching
  double keyframe_angle = 0.05;         // rad of odometric rotation between keyframes (~3 deg)
  double keyframe_translation = 0.002;  // m
  // Whether pitching the rollers turns the object (free in the grasp) or not (pressed on a
  // support surface). The caller knows which phase it is in; see setPitchDragsObject().
  bool pitch_drags_object = true;

  // Odometry edge uncertainty: slip makes the turned angle uncertain in proportion to it.
  double odometry_relative_sigma = 0.2;      // share of the keyframe-to-keyframe rotation
  double odometry_rotation_sigma = 0.003;    // rad, floor and off-axis components
  double odometry_translation_sigma = 5e-4;  // m

  // ICP between neighbouring keyframes, seeded by odometry. Off by default: on the kinematic
  // world's contacts (15-60 pixels at 0.8 mm gel indentation) it measures the slide along the
  // track with a bias that the chain accumulates while its information claims a fraction of a
  // degree per keyframe; the pose graph then trusts the biased chain against the loop
  // closures. Measured on canonical objects 0-2 over three sections (final rotation drift
  // after loop closure, before the slip and rotation-centre estimates): 10/7/22 deg with it,
  // 4.6/2.7/3.5 deg without; accepting only fully constrained results, 10/4/13 deg. The
  // full-turn closures (contact signatures) are what removes the slip drift. Large patches
  // (the synthetic ellipsoid at 1.2 mm, ~500 pixels) register well; turn it on for such
  // sensors.
  bool sequential_icp = false;
  // Neighbouring keyframes: odometry is off by the slip share of a few degrees at most, so a
  // larger correction is a false minimum.
  RegistrationOptions sequential = [] {
    RegistrationOptions options;
    options.max_correction_angle = 0.06;
    options.max_correction_translation = 0.001;
    return options;
  }();
  // Full-turn closures start from their hypothesis (the same pose in the hand), right to about
  // the keyframe spacing (~3 degrees): a larger correction is a false minimum of the small
  // patches (seen: 10-27 degrees where the truth was 0.3-0.9).
  RegistrationOptions loop = [] {
    RegistrationOptions options;
    options.capture_distance = 0.003;
    options.max_iterations = 40;
    options.max_correction_angle = 0.08;
    options.max_correction_translation = 0.002;
    return options;
  }();
  // Footprint revisits are registered after the full turns have been closed, when the poses are
  // within a few degrees: a larger correction is a false minimum of the small patches.
  RegistrationOptions revisit = [] {
    RegistrationOptions options;
    options.capture_distance = 0.003;
    options.max_iterations = 40;
    options.max_correction_angle = 0.1;
    options.max_correction_translation = 0.003;
    return options;
  }();
  LoopClosureOptions loop_search;
  // Full-turn closures found from the contacts in the hand (see ContactSignature). ICP pins
  // down what the patches' shape constrains; along the directions it cannot see (sliding along
  // the track) the closure keeps its hypothesis "same pose in the hand as one turn before",
  // as uncertain as the keyframe spacing the match resolves.
  RevolutionClosureOptions revolution_search;
  int signature_min_pixels = 5;  // a side's contact enters the signature from this many pixels
  double revolution_rotation_sigma = 0.03;      // rad, about the contact midpoint
  double revolution_translation_sigma = 0.001;  // m
  int loop_submap_half_width = 2;  // earlier keyframes on each side merged into the target
  // Pass 0 closes the full turns; later passes add footprint revisits and re-register all loops
  // from the optimized poses (better seeds).
  int loop_passes = 3;
  // The fingers keep the object centred, so it turns about a point fixed in the hand; after each
  // optimization the poses keep their rotations and take their translations from that point,
  // whose height is found by cloud compactness (rotation_centre.hpp). The odometry's own
  // centre, the contact midpoint, wanders with the shape.
  bool fixed_rotation_centre = true;
  RotationCentreOptions rotation_centre;
  // After the last pass, each pose also moves along the grasp axis until the cloud's extent is
  // centred on its keyframe's contacts (centredBetweenContacts, this many rounds; 0: off), and
  // the chain's odometry edges take their translations from the centred poses.
  int contact_centring_iterations = 3;
  double voxel_leaf = 0.001;  // m, merged cloud
};

// How a frame was used.
enum class FrameUse {
  kNoContact,         // neither roller touching before tracking started; ignored
  kOdometry,          // between keyframes: odometry only
  kFirstKeyframe,     // defines the object frame
  kIcp,               // keyframe registered by ICP in all directions
  kIcpPartial,        // ICP where the geometry constrains it, odometry elsewhere
  kOdometryFallback,  // keyframe where ICP was rejected: odometry only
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
  // Found by the contact signature (ContactSignature): in the graph even when ICP rejected it.
  bool full_turn = false;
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
  // Throws std::invalid_argument when the gripper model does not validate.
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
