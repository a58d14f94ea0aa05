#include "tactex/estimation/reconstruction/cloud_merge.hpp"

#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace tactex::estimation {

Eigen::Matrix3Xd voxelDownsample(const Eigen::Matrix3Xd& points, double leaf_size) {
  if (!(leaf_size > 0.0) || !std::isfinite(leaf_size)) {
    std::ostringstream message;
    message << "voxelDownsample: leaf_size = " << leaf_size << " m, expected a finite value > 0";
    throw std::invalid_argument(message.str());
  }
  if (points.cols() == 0) return points;
  if (!points.allFinite()) throw std::invalid_argument("voxelDownsample: non-finite point");
  // The grid indexes cells with 32-bit integers; PCL only warns and returns the input when
  // they overflow, so refuse here instead.
  const Eigen::Vector3d extent = points.rowwise().maxCoeff() - points.rowwise().minCoeff();
  const Eigen::Array3d cells = (extent.array() / leaf_size).floor() + 1.0;
  if (cells.prod() > static_cast<double>(std::numeric_limits<std::int32_t>::max())) {
    std::ostringstream message;
    message << "voxelDownsample: extent " << extent.transpose() << " m at leaf " << leaf_size
            << " m needs more cells than the grid can index";
    throw std::invalid_argument(message.str());
  }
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

}  // namespace tactex::estimation
