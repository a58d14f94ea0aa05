#include "tactex/estimation/belief/point_cloud_io.hpp"

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "tactex/geometry/file_extension.hpp"

namespace tactex::estimation {
namespace {

// One coordinate field of a point record; PLY and PCD files store x, y, z as float or double
// (and sometimes as integers), and PCL's typed conversion silently skips the ones that do not
// match its own point type, so the field is decoded here by its declared type.
struct CoordinateField {
  std::size_t offset = 0;
  std::uint8_t datatype = 0;

  [[nodiscard]] double read(const std::uint8_t* record) const {
    const std::uint8_t* at = record + offset;
    auto as = [at](auto value) {
      std::memcpy(&value, at, sizeof(value));
      return static_cast<double>(value);
    };
    switch (datatype) {
      case pcl::PCLPointField::FLOAT32:
        return as(float{});
      case pcl::PCLPointField::FLOAT64:
        return as(double{});
      case pcl::PCLPointField::INT32:
        return as(std::int32_t{});
      case pcl::PCLPointField::UINT32:
        return as(std::uint32_t{});
      case pcl::PCLPointField::INT16:
        return as(std::int16_t{});
      case pcl::PCLPointField::UINT16:
        return as(std::uint16_t{});
      case pcl::PCLPointField::INT8:
        return as(std::int8_t{});
      default:
        return as(std::uint8_t{});
    }
  }
};

CoordinateField findField(const pcl::PCLPointCloud2& cloud, const std::string& name,
                          const std::string& path) {
  for (const pcl::PCLPointField& field : cloud.fields) {
    if (field.name == name) return {field.offset, field.datatype};
  }
  throw std::invalid_argument(path + ": the points have no '" + name + "' coordinate");
}

}  // namespace

Eigen::Matrix3Xd readPointCloud(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw std::invalid_argument(path + ": no such point-cloud file");
  }
  const std::string extension = geometry::lowerCaseExtension(path);
  pcl::PCLPointCloud2 cloud;
  int status = -1;
  if (extension == "ply") {
    status = pcl::io::loadPLYFile(path, cloud);
  } else if (extension == "pcd") {
    status = pcl::io::loadPCDFile(path, cloud);
  } else {
    throw std::invalid_argument(path + ": unknown point-cloud type '." + extension +
                                "', expected .ply or .pcd");
  }
  if (status < 0) throw std::invalid_argument(path + ": PCL could not read the file");
  const std::size_t count = static_cast<std::size_t>(cloud.width) * cloud.height;
  if (count == 0) throw std::invalid_argument(path + ": the cloud holds no points");
  const CoordinateField fields[3] = {findField(cloud, "x", path), findField(cloud, "y", path),
                                     findField(cloud, "z", path)};
  Eigen::Matrix3Xd points(3, static_cast<Eigen::Index>(count));
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* record = cloud.data.data() + i * cloud.point_step;
    for (int axis = 0; axis < 3; ++axis) {
      const double value = fields[axis].read(record);
      if (!std::isfinite(value)) {
        throw std::invalid_argument(path + ": point " + std::to_string(i) +
                                    " has a non-finite coordinate");
      }
      points(axis, static_cast<Eigen::Index>(i)) = value;
    }
  }
  return points;
}

}  // namespace tactex::estimation
