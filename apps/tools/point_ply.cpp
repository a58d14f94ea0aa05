#include "point_ply.hpp"

#include <fstream>
#include <iomanip>
#include <stdexcept>

namespace tactex::cli {

void writePointPly(const std::string& path, const Eigen::Matrix3Xd& points) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot create the PLY file");
  out << "ply\nformat ascii 1.0\nelement vertex " << points.cols()
      << "\nproperty double x\nproperty double y\nproperty double z\nend_header\n"
      << std::setprecision(9);
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    out << points(0, i) << ' ' << points(1, i) << ' ' << points(2, i) << '\n';
  }
  if (!out) throw std::runtime_error(path + ": writing the PLY file failed");
}

}  // namespace tactex::cli
