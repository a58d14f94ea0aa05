// How the reconstruction's measurements become pose-graph edges: the odometry between
// neighbouring keyframes, an accepted registration (sequential ICP or a loop closure), and the
// hypothesis of a full-turn closure. Poses are hand <- object; twists are (rotation, translation).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tactex/estimation/reconstruction/patch_registration.hpp"
#include "tactex/estimation/reconstruction/pose_graph.hpp"
#include "tactex/estimation/reconstruction/tactile_reconstructor.hpp"
#include "tactex/geometry/se3.hpp"

namespace tactex::estimation::detail {

// Odometry edge from keyframe `from` (pose from_pose) to the next one (pose to_pose). The turned
// angle is uncertain in proportion to itself (slip), about an axis through the contact midpoint
// `pivot_in_hand` (hand frame at the later keyframe); the rest gets the floors of `options`.
[[nodiscard]] PoseGraphEdge odometryEdge(int from, const Eigen::Isometry3d& from_pose,
                                         const Eigen::Isometry3d& to_pose,
                                         const Eigen::Vector3d& pivot_in_hand,
                                         const ReconstructorOptions& options);

// Information of the right twist on an odometry edge `step` (object frame of the later
// keyframe), with the contact midpoint `pivot` in object coordinates.
[[nodiscard]] geometry::Matrix6d odometryInformation(const Eigen::Isometry3d& step,
                                                     const Eigen::Vector3d& pivot,
                                                     const ReconstructorOptions& options);

// Edge from an accepted registration A = X_from * X_to^-1 (target = hand at `from`):
// Z = X_from^-1 A^-1 X_from, and its information moved from A's left twist to Z's right twist.
[[nodiscard]] PoseGraphEdge registrationEdge(int from, int to, const Eigen::Isometry3d& from_pose,
                                             const RegistrationResult& result);

// Information of a full-turn closure's hypothesis (the object back in the same pose in the hand)
// as a left twist in the earlier keyframe's hand frame: a rotation about the contact midpoint
// `pivot` and a translation, each as uncertain as the signature match resolves.
[[nodiscard]] geometry::Matrix6d revolutionInformation(const Eigen::Vector3d& pivot,
                                                       const ReconstructorOptions& options);

}  // namespace tactex::estimation::detail
