// Compactness search for the hand-frame rotation centre, and the centring between the contacts
// along the grasp axis (see rotation_centre.hpp).
#include "tactex/estimation/reconstruction/rotation_centre.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>

#include "tactex/estimation/reconstruction/cloud_merge.hpp"
#include "tactex/geometry/se3.hpp"

namespace tactex::estimation {
namespace {

// Every keyframe's hand-frame points, taken into the object frame by its pose.
Eigen::Matrix3Xd objectCloud(const std::vector<Eigen::Isometry3d>& poses,
                             const std::vector<Eigen::Matrix3Xd>& hand_points) {
  Eigen::Index total = 0;
  for (const Eigen::Matrix3Xd& points : hand_points)
    total += points.cols();
  Eigen::Matrix3Xd object(3, total);
  Eigen::Index column = 0;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const Eigen::Index n = hand_points[k].cols();
    object.middleCols(column, n) = poses[k].inverse() * hand_points[k];
    column += n;
  }
  return object;
}

Eigen::Index occupiedVoxels(const std::vector<Eigen::Isometry3d>& poses,
                            const std::vector<Eigen::Matrix3Xd>& hand_points, double leaf) {
  return occupiedVoxelCount(objectCloud(poses, hand_points), leaf);
}

}  // namespace

std::vector<Eigen::Isometry3d> centredBetweenContacts(
    const std::vector<Eigen::Isometry3d>& poses, const std::vector<Eigen::Matrix3Xd>& hand_points,
    const std::vector<double>& contact_midpoint_x, int iterations, double voxel_leaf) {
  return centredBetweenContacts(poses, hand_points, contact_midpoint_x, iterations, voxel_leaf,
                                Eigen::Matrix3Xd(3, 0));
}

std::vector<Eigen::Isometry3d> centredBetweenContacts(
    const std::vector<Eigen::Isometry3d>& poses, const std::vector<Eigen::Matrix3Xd>& hand_points,
    const std::vector<double>& contact_midpoint_x, int iterations, double voxel_leaf,
    const Eigen::Matrix3Xd& settled_cloud) {
  if (poses.size() != hand_points.size() || poses.size() != contact_midpoint_x.size() ||
      !(voxel_leaf > 0.0)) {
    std::ostringstream message;
    message << "centredBetweenContacts: " << poses.size() << " poses, " << hand_points.size()
            << " point sets and " << contact_midpoint_x.size()
            << " contact midpoints (expected equal counts), voxel_leaf " << voxel_leaf
            << " (expected > 0)";
    throw std::invalid_argument(message.str());
  }
  std::vector<Eigen::Isometry3d> centred = poses;
  for (int iteration = 0; iteration < iterations; ++iteration) {
    const Eigen::Matrix3Xd cloud = voxelDownsample(objectCloud(centred, hand_points), voxel_leaf);
    if (cloud.cols() == 0 && settled_cloud.cols() == 0) break;
    for (std::size_t k = 0; k < centred.size(); ++k) {
      // The moving part first, in the same arithmetic as without a settled part.
      double high = -INFINITY, low = INFINITY;
      if (cloud.cols() > 0) {
        const Eigen::RowVectorXd along = centred[k].linear().row(0) * cloud;
        high = along.maxCoeff();
        low = along.minCoeff();
      }
      if (settled_cloud.cols() > 0) {
        const Eigen::RowVectorXd along = centred[k].linear().row(0) * settled_cloud;
        high = std::max(high, along.maxCoeff());
        low = std::min(low, along.minCoeff());
      }
      centred[k].translation().x() = contact_midpoint_x[k] - 0.5 * (high + low);
    }
  }
  return centred;
}

std::vector<Eigen::Isometry3d> aboutFixedCentre(const std::vector<Eigen::Isometry3d>& poses,
                                                const Eigen::Vector3d& centre) {
  std::vector<Eigen::Isometry3d> moved = poses;
  if (poses.empty()) return moved;
  const Eigen::Matrix3d first = poses[0].linear();
  for (std::size_t k = 1; k < poses.size(); ++k) {
    // Hand-frame motion since the first pose: rotation Q about the centre.
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    motion.linear() = poses[k].linear() * first.transpose();
    motion.translation() = centre - motion.linear() * centre;
    moved[k] = geometry::nearestRigid(motion * poses[0]);
  }
  return moved;
}

std::vector<Eigen::Isometry3d> aboutFixedCentre(const Eigen::Isometry3d& reference,
                                                const std::vector<Eigen::Isometry3d>& poses,
                                                const Eigen::Vector3d& centre) {
  std::vector<Eigen::Isometry3d> moved(poses.size());
  const Eigen::Matrix3d first = reference.linear();
  for (std::size_t k = 0; k < poses.size(); ++k) {
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    motion.linear() = poses[k].linear() * first.transpose();
    motion.translation() = centre - motion.linear() * centre;
    moved[k] = geometry::nearestRigid(motion * reference);
  }
  return moved;
}

Eigen::Vector3d estimateRotationCentre(const std::vector<Eigen::Isometry3d>& poses,
                                       const std::vector<Eigen::Matrix3Xd>& hand_points,
                                       const Eigen::Vector3d& guess,
                                       const Eigen::Vector3d& direction,
                                       const RotationCentreOptions& options) {
  if (poses.size() != hand_points.size() || !(options.half_range > 0.0) || !(options.step > 0.0) ||
      !(options.voxel_leaf > 0.0) || !(options.refine_leaf > 0.0) ||
      !(options.refine_half_range >= 0.0) || !(direction.norm() > 0.0)) {
    std::ostringstream message;
    message << "estimateRotationCentre: " << poses.size() << " poses and " << hand_points.size()
            << " point sets (expected equal), half_range, step, voxel_leaf, refine_leaf and the "
               "direction must be positive, refine_half_range not negative";
    throw std::invalid_argument(message.str());
  }
  const Eigen::Vector3d unit = direction.normalized();
  const auto search = [&](const Eigen::Vector3d& from, double half_range, double leaf) {
    const int steps = static_cast<int>(std::floor(half_range / options.step));
    Eigen::Vector3d best = from;
    Eigen::Index fewest = -1;
    for (int i = -steps; i <= steps; ++i) {
      const Eigen::Vector3d centre = from + i * options.step * unit;
      const Eigen::Index voxels =
          occupiedVoxels(aboutFixedCentre(poses, centre), hand_points, leaf);
      if (fewest < 0 || voxels < fewest) {
        fewest = voxels;
        best = centre;
      }
    }
    return best;
  };
  const Eigen::Vector3d coarse = search(guess, options.half_range, options.voxel_leaf);
  if (options.refine_half_range <= 0.0) return coarse;
  return search(coarse, options.refine_half_range, options.refine_leaf);
}

Eigen::Vector3d estimateRotationCentre(const Eigen::Isometry3d& reference,
                                       const std::vector<Eigen::Isometry3d>& poses,
                                       const std::vector<Eigen::Matrix3Xd>& hand_points,
                                       const VoxelOccupancy& settled, const Eigen::Vector3d& guess,
                                       const Eigen::Vector3d& direction,
                                       const RotationCentreOptions& options) {
  if (poses.size() != hand_points.size() || !(options.half_range > 0.0) || !(options.step > 0.0) ||
      !(options.voxel_leaf > 0.0) || !(direction.norm() > 0.0) ||
      options.voxel_leaf != settled.leaf()) {
    std::ostringstream message;
    message << "estimateRotationCentre: " << poses.size() << " poses and " << hand_points.size()
            << " point sets (expected equal), half_range, step, voxel_leaf and the direction "
               "must be positive, voxel_leaf "
            << options.voxel_leaf << " m must be the settled cells' " << settled.leaf() << " m";
    throw std::invalid_argument(message.str());
  }
  const Eigen::Vector3d unit = direction.normalized();
  const int steps = static_cast<int>(std::floor(options.half_range / options.step));
  VoxelOccupancy::Scratch scratch;
  Eigen::Vector3d best = guess;
  Eigen::Index fewest = -1;
  for (int i = -steps; i <= steps; ++i) {
    const Eigen::Vector3d centre = guess + i * options.step * unit;
    const Eigen::Index added = settled.countAdded(
        objectCloud(aboutFixedCentre(reference, poses, centre), hand_points), scratch);
    if (fewest < 0 || added < fewest) {
      fewest = added;
      best = centre;
    }
  }
  return best;
}

}  // namespace tactex::estimation
