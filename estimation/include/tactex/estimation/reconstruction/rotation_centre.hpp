// The point the object turns about in the hand. The fingers keep the object centred between the
// rollers, so it turns about a point fixed in the hand; the rolling odometry turns it about the
// contact midpoint instead, which wanders with the shape (a lumpy object's contacts sit above
// or below its centre), so the poses drift in translation far more than their rotations
// would explain. The height of that point is not
// known to the robot: it is the one that makes the tactile cloud most compact (the two rollers'
// tracks, and each track one turn later, land on the same surface).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "tactex/estimation/reconstruction/voxel_occupancy.hpp"

namespace tactex::estimation {

struct RotationCentreOptions {
  double half_range = 0.02;  // m searched on each side of the guess
  double step = 5e-4;        // m between candidates
  // m, cells counted for compactness. Coarse on purpose: what a wrong centre does to the cloud
  // is smear each revolution's surface by millimetres (twice the centre's error at the far
  // side of a turn), and the cells of a few millimetres count that; finer cells also count the
  // tangential misplacement of patches whose odometry ran fast or slow over part of a turn
  // (a contact leaving its map), which the centre cannot remove and which pulled it off the
  // true one. Over the kinematic world's 15 canonical objects x 12 grasps, 4 mm instead of 1 mm
  // held 161 instead of 154 pairs (seed 1; 0.5-6 mm tried), 159 instead of 154 on seed 2, 154
  // instead of 146 with the realistic mismatch (docs/results/reconstruction_current.md).
  double voxel_leaf = 4e-3;
  // Then the search again within refine_half_range of the coarse centre, counting cells of
  // refine_leaf: the coarse cells choose the basin, the fine ones its bottom (on a smooth
  // ellipsoid the 4 mm cells alone leave the cloud 0.40 mm rms off the surface, these 0.03 mm).
  // 0 skips it. The search against a settled past counts its cells at voxel_leaf only.
  double refine_leaf = 1e-3;        // m
  double refine_half_range = 1e-3;  // m
  // m searched along hand x, then z, by estimateShiftedRotationCentre from the first search's
  // centre (coarse cells, then refined as above): set once above the 3-5 mm offsets
  // the keyframe checks showed, not tuned.
  double shifted_half_range = 0.008;
};

// Poses whose hand-frame motion from the first pose is a pure rotation about `centre`: each
// keeps its rotation, its translation follows. poses[0] is unchanged.
[[nodiscard]] std::vector<Eigen::Isometry3d> aboutFixedCentre(
    const std::vector<Eigen::Isometry3d>& poses, const Eigen::Vector3d& centre);

// The same model from a settled `reference` pose (the first keyframe of a mission whose earlier
// revolutions are closed): each returned pose is poses[k]'s rotation turned about `centre` from
// the reference, i.e. the reference moved by the hand-frame rotation poses[k] R_ref^T about it.
[[nodiscard]] std::vector<Eigen::Isometry3d> aboutFixedCentre(
    const Eigen::Isometry3d& reference, const std::vector<Eigen::Isometry3d>& poses,
    const Eigen::Vector3d& centre);

// The centre on the line guess + s * direction (|s| <= half_range) whose aboutFixedCentre poses
// put the keyframes' hand-frame points (hand_points[k] at poses[k]) into the fewest occupied
// voxels of the object frame, refined as RotationCentreOptions says. Throws std::invalid_argument
// when the counts differ or the options are not positive.
[[nodiscard]] Eigen::Vector3d estimateRotationCentre(
    const std::vector<Eigen::Isometry3d>& poses, const std::vector<Eigen::Matrix3Xd>& hand_points,
    const Eigen::Vector3d& guess, const Eigen::Vector3d& direction,
    const RotationCentreOptions& options = {});

// The centre once the centring between the contacts (centredBetweenContacts) has shifted each
// pose along the grasp axis by shifts_along_x[k] (hand x, m, from its aboutFixedCentre pose):
// those shifts held, the centre from `guess` that makes the cloud most compact, searched along
// hand x and then z. Before the shifts are known, the hand's own shifting of a lumpy object
// along the grasp axis smears the cloud along x whatever the centre, which is why the first
// search moves along z only; a centre off along x then turns every patch about the wrong point,
// misplacing it along the hand's z by up to that offset, and the centring along x cannot undo
// it. Throws std::invalid_argument when the counts differ or the options are out of range.
[[nodiscard]] Eigen::Vector3d estimateShiftedRotationCentre(
    const std::vector<Eigen::Isometry3d>& poses, const std::vector<Eigen::Matrix3Xd>& hand_points,
    const std::vector<double>& shifts_along_x, const Eigen::Vector3d& guess,
    const RotationCentreOptions& options = {});

// The search above for a revolution closed against a settled past: the candidate centre places
// the new keyframes by aboutFixedCentre(reference, poses, centre), and the count is of the cells
// their points add to `settled` (the earlier revolutions' cells), so the new points are drawn
// both together and onto the surface scanned before; the cost is that of the new points alone.
// Throws std::invalid_argument like the searches above, and when options.voxel_leaf differs from
// settled.leaf().
[[nodiscard]] Eigen::Vector3d estimateRotationCentre(
    const Eigen::Isometry3d& reference, const std::vector<Eigen::Isometry3d>& poses,
    const std::vector<Eigen::Matrix3Xd>& hand_points, const VoxelOccupancy& settled,
    const Eigen::Vector3d& guess, const Eigen::Vector3d& direction,
    const RotationCentreOptions& options = {});

// The fingers close on the object's extremes along the grasp axis (hand x), and a lumpy
// object's extremes are not symmetric about the point it turns about, so the hand shifts it
// along that axis as it turns. Each returned pose keeps its rotation and y, z translation and
// moves along hand x so that the whole cloud (hand_points[k] at poses[k], voxelized at
// voxel_leaf), turned by that pose, spans an interval centred on contact_midpoint_x[k], the
// midpoint of the keyframe's two contacts. Repeated `iterations` times, as the cloud follows
// the poses. Throws std::invalid_argument when the counts differ or voxel_leaf <= 0.
[[nodiscard]] std::vector<Eigen::Isometry3d> centredBetweenContacts(
    const std::vector<Eigen::Isometry3d>& poses, const std::vector<Eigen::Matrix3Xd>& hand_points,
    const std::vector<double>& contact_midpoint_x, int iterations, double voxel_leaf);

// The same when part of the cloud is settled: `settled_cloud` (object frame, already voxelized,
// the earlier revolutions) counts in every extent and does not move; only `poses` do.
[[nodiscard]] std::vector<Eigen::Isometry3d> centredBetweenContacts(
    const std::vector<Eigen::Isometry3d>& poses, const std::vector<Eigen::Matrix3Xd>& hand_points,
    const std::vector<double>& contact_midpoint_x, int iterations, double voxel_leaf,
    const Eigen::Matrix3Xd& settled_cloud);

}  // namespace tactex::estimation
