#include "reconstructor_state.hpp"

namespace tactex::estimation::detail {

void stackPatches(const std::array<TactilePatch, 2>& patches, const std::array<bool, 2>& touching,
                  const Eigen::Isometry3d& motion, Eigen::Matrix3Xd& points,
                  Eigen::Matrix3Xd& normals) {
  Eigen::Index total = points.cols();
  Eigen::Index added = 0;
  for (int s = 0; s < 2; ++s)
    if (touching[s]) added += patches[s].count;
  points.conservativeResize(3, total + added);
  normals.conservativeResize(3, total + added);
  for (int s = 0; s < 2; ++s) {
    if (!touching[s]) continue;
    const Eigen::Index n = patches[s].count;
    points.middleCols(total, n) = motion * patches[s].pointView();
    normals.middleCols(total, n) = motion.linear() * patches[s].normalView();
    total += n;
  }
}

}  // namespace tactex::estimation::detail
