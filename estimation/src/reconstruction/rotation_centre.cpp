// Compactness search for the hand-frame rotation centre, and the centring between the contacts
// along the grasp axis (see rotation_centre.hpp).
#include "tactex/estimation/reconstruction/rotation_centre.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <vector>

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

// The candidate from + i * step * unit (|i| step <= half_range) whose cloud `cells` counts
// fewest, the first of equals.
template <typename Cells>
Eigen::Vector3d fewestCellsOnLine(const Cells& cells, const Eigen::Vector3d& from,
                                  const Eigen::Vector3d& unit, double half_range, double step) {
  const int steps = static_cast<int>(std::floor(half_range / step));
  Eigen::Vector3d best = from;
  Eigen::Index fewest = -1;
  for (int i = -steps; i <= steps; ++i) {
    const Eigen::Vector3d centre = from + i * step * unit;
    const Eigen::Index count = cells(centre);
    if (fewest < 0 || count < fewest) {
      fewest = count;
      best = centre;
    }
  }
  return best;
}

// From `start`, a search along each of `axes` in turn within `half_range` counting cells of
// `cells_at(options.voxel_leaf)`, then again within refine_half_range counting cells of
// `cells_at(options.refine_leaf)` (RotationCentreOptions).
template <typename CellsAt>
Eigen::Vector3d coarseThenRefined(const CellsAt& cells_at, const Eigen::Vector3d& start,
                                  const std::vector<Eigen::Vector3d>& axes, double half_range,
                                  const RotationCentreOptions& options) {
  Eigen::Vector3d centre = start;
  for (const Eigen::Vector3d& axis : axes)
    centre =
        fewestCellsOnLine(cells_at(options.voxel_leaf), centre, axis, half_range, options.step);
  if (options.refine_half_range <= 0.0) return centre;
  for (const Eigen::Vector3d& axis : axes) {
    centre = fewestCellsOnLine(cells_at(options.refine_leaf), centre, axis,
                               options.refine_half_range, options.step);
  }
  return centre;
}

void requireSearchable(const char* caller, std::size_t poses, std::size_t point_sets,
                       const RotationCentreOptions& options) {
  if (poses != point_sets || !(options.half_range > 0.0) || !(options.step > 0.0) ||
      !(options.voxel_leaf > 0.0) || !(options.refine_leaf > 0.0) ||
      !(options.refine_half_range >= 0.0) || !(options.shifted_half_range >= 0.0)) {
    std::ostringstream message;
    message << caller << ": " << poses << " poses and " << point_sets
            << " point sets (expected equal), half_range " << options.half_range << ", step "
            << options.step << ", voxel_leaf " << options.voxel_leaf << ", refine_leaf "
            << options.refine_leaf << " (expected > 0), refine_half_range "
            << options.refine_half_range << ", shifted_half_range " << options.shifted_half_range
            << " (expected >= 0)";
    throw std::invalid_argument(message.str());
  }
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
  requireSearchable("estimateRotationCentre", poses.size(), hand_points.size(), options);
  if (!(direction.norm() > 0.0)) {
    throw std::invalid_argument("estimateRotationCentre: the search direction is zero");
  }
  const auto cells_at = [&](double leaf) {
    return [&poses, &hand_points, leaf](const Eigen::Vector3d& centre) {
      return occupiedVoxels(aboutFixedCentre(poses, centre), hand_points, leaf);
    };
  };
  return coarseThenRefined(cells_at, guess, {direction.normalized()}, options.half_range, options);
}

Eigen::Vector3d estimateShiftedRotationCentre(const std::vector<Eigen::Isometry3d>& poses,
                                              const std::vector<Eigen::Matrix3Xd>& hand_points,
                                              const std::vector<double>& shifts_along_x,
                                              const Eigen::Vector3d& guess,
                                              const RotationCentreOptions& options) {
  requireSearchable("estimateShiftedRotationCentre", poses.size(), hand_points.size(), options);
  if (shifts_along_x.size() != poses.size()) {
    throw std::invalid_argument(
        "estimateShiftedRotationCentre: " + std::to_string(shifts_along_x.size()) + " shifts for " +
        std::to_string(poses.size()) + " poses");
  }
  const auto cells_at = [&](double leaf) {
    return [&poses, &hand_points, &shifts_along_x, leaf](const Eigen::Vector3d& centre) {
      std::vector<Eigen::Isometry3d> shifted = aboutFixedCentre(poses, centre);
      for (std::size_t k = 0; k < shifted.size(); ++k)
        shifted[k].translation().x() += shifts_along_x[k];
      return occupiedVoxels(shifted, hand_points, leaf);
    };
  };
  return coarseThenRefined(cells_at, guess, {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()},
                           options.shifted_half_range, options);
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
  VoxelOccupancy::Scratch scratch;
  const auto added_cells = [&](const Eigen::Vector3d& centre) {
    return settled.countAdded(objectCloud(aboutFixedCentre(reference, poses, centre), hand_points),
                              scratch);
  };
  return fewestCellsOnLine(added_cells, guess, direction.normalized(), options.half_range,
                           options.step);
}

}  // namespace tactex::estimation
