#include "tactex/estimation/reconstruction/cloud_merge.hpp"

#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace tactex::estimation {

namespace {

void checkLeaf(double leaf_size, const char* what) {
  if (!(leaf_size > 0.0) || !std::isfinite(leaf_size)) {
    std::ostringstream message;
    message << what << ": leaf_size = " << leaf_size << " m, expected a finite value > 0";
    throw std::invalid_argument(message.str());
  }
}

// The grid indexes cells with 32-bit integers; PCL only warns and returns the input when they
// overflow, so refuse here instead.
void checkExtent(const Eigen::Vector3d& extent, double leaf_size, const char* what) {
  const Eigen::Array3d cells = (extent.array() / leaf_size).floor() + 1.0;
  if (cells.prod() > static_cast<double>(std::numeric_limits<std::int32_t>::max())) {
    std::ostringstream message;
    message << what << ": extent " << extent.transpose() << " m at leaf " << leaf_size
            << " m needs more cells than the grid can index";
    throw std::invalid_argument(message.str());
  }
}

// The checks both functions make before PCL sees the cloud.
void checkVoxelInput(const Eigen::Matrix3Xd& points, double leaf_size, const char* what) {
  checkLeaf(leaf_size, what);
  if (points.cols() == 0) return;
  if (!points.allFinite()) throw std::invalid_argument(std::string(what) + ": non-finite point");
  checkExtent(points.rowwise().maxCoeff() - points.rowwise().minCoeff(), leaf_size, what);
}

// Grids up to this many cells are counted in a bitmap (2 MB); larger ones by sorting.
constexpr std::int64_t kBitmapCells = std::int64_t{1} << 24;

}  // namespace

Eigen::Matrix3Xd voxelDownsample(const Eigen::Matrix3Xd& points, double leaf_size) {
  checkVoxelInput(points, leaf_size, "voxelDownsample");
  if (points.cols() == 0) return points;
  // Recentred so float coordinates keep their resolution for clouds far from the origin.
  const Eigen::Vector3d centre = points.rowwise().mean();
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(points.cols());
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Eigen::Vector3f p = (points.col(i) - centre).cast<float>();
    cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(cloud);
  const auto leaf = static_cast<float>(leaf_size);
  grid.setLeafSize(leaf, leaf, leaf);
  pcl::PointCloud<pcl::PointXYZ> filtered;
  grid.filter(filtered);
  Eigen::Matrix3Xd out(3, filtered.size());
  for (std::size_t i = 0; i < filtered.size(); ++i) {
    out.col(static_cast<Eigen::Index>(i)) = filtered[i].getVector3fMap().cast<double>() + centre;
  }
  return out;
}

Eigen::Index occupiedVoxelCount(const Eigen::Matrix3Xd& points, double leaf_size) {
  const char* const what = "occupiedVoxelCount";
  checkLeaf(leaf_size, what);
  const Eigen::Index n = points.cols();
  if (n == 0) return 0;
  // The float points voxelDownsample hands PCL, and PCL's cell of each: floor(x / leaf) in
  // float, with the reciprocal taken in float as VoxelGrid::setLeafSize does.
  const Eigen::Vector3d centre = points.rowwise().mean();
  // A non-finite point makes the mean non-finite; the full checks then say what is wrong.
  if (!centre.allFinite()) checkVoxelInput(points, leaf_size, what);
  const float inverse = 1.0f / static_cast<float>(leaf_size);
  Eigen::Matrix<std::int32_t, 3, Eigen::Dynamic> cells(3, n);
  // One pass: voxelDownsample's extent check (in double), PCL's float bounds and the cells'.
  Eigen::Vector3d lowest = points.col(0);
  Eigen::Vector3d highest = lowest;
  Eigen::Vector3f low = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
  Eigen::Vector3f high = -low;
  Eigen::Vector3i first = Eigen::Vector3i::Constant(std::numeric_limits<std::int32_t>::max());
  Eigen::Vector3i last = Eigen::Vector3i::Constant(std::numeric_limits<std::int32_t>::min());
  for (Eigen::Index i = 0; i < n; ++i) {
    lowest = lowest.cwiseMin(points.col(i));
    highest = highest.cwiseMax(points.col(i));
    const Eigen::Vector3f p = (points.col(i) - centre).cast<float>();
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
    for (int a = 0; a < 3; ++a)
      cells(a, i) = static_cast<std::int32_t>(std::floor(p[a] * inverse));
    first = first.cwiseMin(cells.col(i));
    last = last.cwiseMax(cells.col(i));
  }
  checkExtent(highest - lowest, leaf_size, what);
  // PCL's own overflow test, on its float bounds: past it PCL returns the input unfiltered.
  std::int64_t product = 1;
  for (int a = 0; a < 3; ++a)
    product *= static_cast<std::int64_t>((high[a] - low[a]) * inverse) + 1;
  if (product > static_cast<std::int64_t>(std::numeric_limits<std::int32_t>::max())) return n;
  // Cell indices relative to the lowest cell, as PCL numbers them.
  const std::int64_t span_x = std::int64_t{last.x()} - first.x() + 1;
  const std::int64_t span_y = std::int64_t{last.y()} - first.y() + 1;
  const std::int64_t span_z = std::int64_t{last.z()} - first.z() + 1;
  const auto index = [&](Eigen::Index i) {
    return (std::int64_t{cells(0, i)} - first.x()) +
           span_x * ((std::int64_t{cells(1, i)} - first.y()) +
                     span_y * (std::int64_t{cells(2, i)} - first.z()));
  };
  if (span_x * span_y * span_z <= kBitmapCells) {
    std::vector<std::uint64_t> bits(static_cast<std::size_t>((span_x * span_y * span_z + 63) / 64));
    Eigen::Index occupied = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto cell = static_cast<std::uint64_t>(index(i));
      std::uint64_t& word = bits[cell / 64];
      const std::uint64_t bit = std::uint64_t{1} << (cell % 64);
      occupied += (word & bit) == 0 ? 1 : 0;
      word |= bit;
    }
    return occupied;
  }
  std::vector<std::int64_t> keys(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i)
    keys[static_cast<std::size_t>(i)] = index(i);
  std::sort(keys.begin(), keys.end());
  return static_cast<Eigen::Index>(std::unique(keys.begin(), keys.end()) - keys.begin());
}

}  // namespace tactex::estimation
