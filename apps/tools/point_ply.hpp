// Point clouds as ASCII PLY (x y z in metres), the format every viewer opens.
#pragma once

#include <Eigen/Core>
#include <string>

namespace tactex::cli {

void writePointPly(const std::string& path, const Eigen::Matrix3Xd& points);

}  // namespace tactex::cli
