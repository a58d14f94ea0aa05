#include "tactex/control/grasp_width.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tactex::control {

double predictedHalfSeparation(const geometry::TriangleMesh& object_mesh,
                               const Eigen::Isometry3d& hand_from_object) {
  if (object_mesh.vertexCount() == 0) {
    throw std::invalid_argument("predictedHalfSeparation: the object mesh has no vertices");
  }
  if (!object_mesh.vertices.allFinite() || !hand_from_object.matrix().allFinite()) {
    throw std::invalid_argument("predictedHalfSeparation: the mesh or the pose is not finite");
  }
  // Only the grasp-axis coordinate matters: x_hand = row 0 of the rotation applied to each
  // vertex (the translation shifts both extremes alike).
  const Eigen::Vector3d along_grasp = hand_from_object.linear().row(0).transpose();
  double lowest = along_grasp.dot(object_mesh.vertices.col(0));
  double highest = lowest;
  for (int i = 1; i < object_mesh.vertexCount(); ++i) {
    const double x = along_grasp.dot(object_mesh.vertices.col(i));
    lowest = std::min(lowest, x);
    highest = std::max(highest, x);
  }
  return 0.5 * (highest - lowest);
}

MeasuredLever measureLever(const robot::GripperModel& model, const robot::SensorFrame& frame) {
  MeasuredLever measured;
  double lever_sum = 0.0;
  double cosine_sum = 0.0;
  for (robot::Side side : robot::kBothSides) {
    const robot::TactileMap& map = frame.tactile[robot::index(side)];
    if (map.depth.size() == 0 || map.contactPixelCount() == 0) return {};
    Eigen::Index row = 0;
    Eigen::Index column = 0;
    const double depth = static_cast<double>(map.depth.maxCoeff(&row, &column));
    if (row == 0 || row == map.depth.rows() - 1) measured.on_rim = true;
    const double arc = model.sensor.arcAngle(static_cast<int>(row));
    lever_sum += model.finger_offset + frame.joints[robot::fingerJoint(side)] -
                 (model.roller_radius - depth) * std::cos(arc);
    cosine_sum += std::cos(arc);
  }
  const double lever = lever_sum / cosine_sum;
  if (!std::isfinite(lever) || lever <= 0.0) return {};
  measured.lever = lever;
  return measured;
}

std::optional<double> measuredHalfSeparation(const robot::GripperModel& model,
                                             const robot::SensorFrame& frame) {
  return measureLever(model, frame).lever;
}

}  // namespace tactex::control
