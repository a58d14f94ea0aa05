// Merging keyframe patches into one cloud: a voxel grid keeps one point (the centroid) per
// occupied cell, so revisited surface does not weigh more in the shape belief.
#pragma once

#include <Eigen/Core>

namespace tactex::estimation {

// PCL VoxelGrid on a 3 x N cloud. Throws std::invalid_argument when leaf_size is not > 0 or
// when the cloud's extent over leaf_size would overflow the grid's index range.
[[nodiscard]] Eigen::Matrix3Xd voxelDownsample(const Eigen::Matrix3Xd& points, double leaf_size);

// voxelDownsample(points, leaf_size).cols(), the number of occupied cells, without building
// the cloud: the same cells (PCL's float arithmetic), counted in a bitmap or by sorting. Throws
// like voxelDownsample.
[[nodiscard]] Eigen::Index occupiedVoxelCount(const Eigen::Matrix3Xd& points, double leaf_size);

}  // namespace tactex::estimation
