// What TactileReconstructor keeps between calls: the keyframes with their patches, contacts and
// poses, the pose-graph chain built so far, the full-turn closures found, and the tracker's
// state after the newest frame. Internal to the reconstruction (frame_tracking.hpp and
// revolution_closing.hpp work on it).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "tactex/estimation/reconstruction/loop_closure.hpp"
#include "tactex/estimation/reconstruction/patch_registration.hpp"
#include "tactex/estimation/reconstruction/pose_graph.hpp"
#include "tactex/estimation/reconstruction/rolling_odometry.hpp"
#include "tactex/estimation/reconstruction/tactile_patch.hpp"
#include "tactex/estimation/reconstruction/tactile_reconstructor.hpp"
#include "tactex/estimation/reconstruction/voxel_occupancy.hpp"
#include "tactex/robot/joints.hpp"

namespace tactex::estimation::detail {

struct Keyframe {
  double time = 0.0;                    // s
  double turned = 0.0;                  // rad, odometric, since tracking started
  std::array<TactilePatch, 2> patches;  // hand frame at this keyframe, compacted
  std::array<bool, 2> touching{false, false};
  ContactEstimate contacts;                                // hand frame, at this keyframe
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // hand <- object
};

// Appends the touching patches to `points` and `normals`, moved by `motion`.
void stackPatches(const std::array<TactilePatch, 2>& patches, const std::array<bool, 2>& touching,
                  const Eigen::Isometry3d& motion, Eigen::Matrix3Xd& points,
                  Eigen::Matrix3Xd& normals);

struct ReconstructorState {
  explicit ReconstructorState(const ReconstructorOptions& options)
      : sequential(options.sequential),
        loop(options.loop),
        revisit(options.revisit),
        settled_cells(options.rotation_centre.voxel_leaf) {}

  bool started = false;
  int revolution_first = 0;  // first keyframe after the previous closeRevolution()
  // The first keyframe of each revolution, closed or not (revolution_first is the last).
  std::vector<int> revolution_starts{0};
  int settled_until = 0;  // keyframes before it are in settled_cells and settled_cloud
  bool full_turn_detected = false;
  int full_turn_keyframe = -1;  // the keyframe whose match set full_turn_detected
  // The keyframe whose contacts the newest frames repeat (still_object.hpp), -1: none; and
  // whether the object has been found standing still since it.
  int still_reference = -1;
  bool still = false;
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
  Eigen::Isometry3d tracked = Eigen::Isometry3d::Identity();   // hand <- object, newest frame
  Eigen::Isometry3d odometry = Eigen::Isometry3d::Identity();  // the same from odometry alone
  double turned = 0.0;                                         // rad, odometric
  double last_time = 0.0;                                      // s
  robot::JointVector last_joints = robot::JointVector::Zero();
  ContactEstimate last_contacts;        // completed (both sides), hand frame
  std::array<TactilePatch, 2> scratch;  // the newest frame's patches (reused buffers)
  PatchRegistration sequential;         // target: the newest keyframe
  PatchRegistration loop;               // full-turn closures
  PatchRegistration revisit;            // footprint closures
  // The keyframes that no longer move (ReconstructorOptions::moving_revolutions) at their final
  // poses (object frame): their cells for the rotation-centre search, and the cloud voxelized
  // per revolution for the centring between the contacts.
  VoxelOccupancy settled_cells;
  Eigen::Matrix3Xd settled_cloud = Eigen::Matrix3Xd(3, 0);
};

}  // namespace tactex::estimation::detail
