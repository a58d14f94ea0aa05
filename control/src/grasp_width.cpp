#include "tactex/control/grasp_width.hpp"

#include <algorithm>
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

}  // namespace tactex::control
