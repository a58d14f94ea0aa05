// Point clouds from files: PLY or PCD (any point fields; x, y, z are read), through PCL's
// readers, so clouds from other tools can be fitted.
#pragma once

#include <Eigen/Core>
#include <string>

namespace tactex::estimation {

// Chooses the reader by extension (.ply or .pcd, any case). Throws std::invalid_argument
// naming the file when it is missing, unreadable, of another type, empty, or holds a
// non-finite coordinate (the point's index is named).
[[nodiscard]] Eigen::Matrix3Xd readPointCloud(const std::string& path);

}  // namespace tactex::estimation
