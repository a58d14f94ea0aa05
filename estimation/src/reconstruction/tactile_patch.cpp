// Height map -> points: pixel (row, col) at depth d lies at radius r - d on the pixel's ray in
// the roller frame; the roller frame comes from the joints through the gripper's kinematics.
#include "tactex/estimation/reconstruction/tactile_patch.hpp"

#include <cmath>

namespace tactex::estimation {
namespace {

bool usable(const robot::TactileMap& map, int row, int col, float saturation) {
  return map.valid(row, col) != 0 && map.depth(row, col) < saturation;
}

// Difference of the grid points on either side of (row, col) along one grid direction. Two
// pixels out where both are usable (halves the normal's noise), else one, else the pixel
// itself on the side where no neighbour is usable; zero when no neighbour is usable at all.
Eigen::Vector3d gridTangent(const robot::GripperModel& model, const robot::TactileMap& map, int row,
                            int col, int d_row, int d_col, float saturation) {
  const auto pointAt = [&](int r, int c) {
    return model.pixelPoint(r, c, static_cast<double>(map.depth(r, c)));
  };
  const int rows = static_cast<int>(map.depth.rows());
  const int cols = static_cast<int>(map.depth.cols());
  const auto inside = [&](int step) {
    const int r = row + step * d_row;
    const int c = col + step * d_col;
    return r >= 0 && r < rows && c >= 0 && c < cols && usable(map, r, c, saturation);
  };
  for (int reach : {2, 1}) {
    if (inside(reach) && inside(-reach)) {
      return pointAt(row + reach * d_row, col + reach * d_col) -
             pointAt(row - reach * d_row, col - reach * d_col);
    }
  }
  if (inside(1)) return pointAt(row + d_row, col + d_col) - pointAt(row, col);
  if (inside(-1)) return pointAt(row, col) - pointAt(row - d_row, col - d_col);
  return Eigen::Vector3d::Zero();
}

}  // namespace

Eigen::Vector3d TactilePatch::contactPoint() const {
  const Eigen::VectorXd weights = depth.head(count);
  const double total = weights.sum();
  if (total <= 0.0) return pointView().rowwise().mean();
  return pointView() * weights / total;
}

TactilePatch TactilePatch::compacted() const {
  TactilePatch copy;
  copy.side = side;
  copy.count = count;
  copy.points = pointView();
  copy.normals = normalView();
  copy.depth = depth.head(count);
  return copy;
}

void backProjectMap(const robot::GripperModel& model, robot::Side side,
                    const robot::JointVector& joints, const robot::TactileMap& map,
                    TactilePatch& out) {
  const int capacity = model.sensor.pixelCount();
  if (out.points.cols() < capacity) {
    out.points.resize(3, capacity);
    out.normals.resize(3, capacity);
    out.depth.resize(capacity);
  }
  out.side = side;
  out.count = 0;
  const Eigen::Isometry3d hand_from_roller = model.rollerFrame(side, joints);
  // A pixel at the gel thickness may be pressed deeper than it reports.
  const auto saturation = static_cast<float>(model.sensor.gel_thickness * (1.0 - 1e-4));
  for (int row = 0; row < model.sensor.rows; ++row) {
    const Eigen::Vector3d ray = model.pixelRay(row);
    for (int col = 0; col < model.sensor.cols; ++col) {
      if (!usable(map, row, col, saturation)) continue;
      const double depth = map.depth(row, col);
      const Eigen::Vector3d along_row = gridTangent(model, map, row, col, 1, 0, saturation);
      const Eigen::Vector3d along_col = gridTangent(model, map, row, col, 0, 1, saturation);
      Eigen::Vector3d normal = along_row.cross(along_col);
      // An isolated pixel has no grid neighbours: its best guess is facing the roller.
      if (normal.norm() < 1e-12) normal = -ray;
      normal.normalize();
      if (normal.dot(ray) > 0.0) normal = -normal;
      out.points.col(out.count) = hand_from_roller * model.pixelPoint(row, col, depth);
      out.normals.col(out.count) = hand_from_roller.linear() * normal;
      out.depth[out.count] = depth;
      ++out.count;
    }
  }
}

}  // namespace tactex::estimation
