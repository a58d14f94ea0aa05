#include "tactex/estimation/point_cloud_io.hpp"

#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace tactex::estimation {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

}  // namespace

Eigen::Matrix3Xd readPointCloud(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw std::invalid_argument(path + ": no such point-cloud file");
  }
  const std::string extension = lowerExtension(path);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  int status = -1;
  if (extension == ".ply") {
    status = pcl::io::loadPLYFile(path, cloud);
  } else if (extension == ".pcd") {
    status = pcl::io::loadPCDFile(path, cloud);
  } else {
    throw std::invalid_argument(path + ": unknown point-cloud type '" + extension +
                                "', expected .ply or .pcd");
  }
  if (status < 0) throw std::invalid_argument(path + ": PCL could not read the file");
  if (cloud.empty()) throw std::invalid_argument(path + ": the cloud holds no points");
  Eigen::Matrix3Xd points(3, static_cast<Eigen::Index>(cloud.size()));
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const pcl::PointXYZ& p = cloud[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      throw std::invalid_argument(path + ": point " + std::to_string(i) +
                                  " has a non-finite coordinate");
    }
    points.col(static_cast<Eigen::Index>(i)) << p.x, p.y, p.z;
  }
  return points;
}

}  // namespace tactex::estimation
