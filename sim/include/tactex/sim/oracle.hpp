// Ground truth of a simulated world. Only evaluation code (campaign scoring, tests) may hold
// an Oracle; the robot side (estimation, control, nodes) sees the RollerGrasper interface only
// and cannot reach this.
#pragma once

#include <Eigen/Geometry>

#include "tactex/geometry/triangle_mesh.hpp"

namespace tactex::sim {

class Oracle {
 public:
  virtual ~Oracle() = default;
  // The object's true mesh in its own frame (origin at its volume centroid).
  [[nodiscard]] virtual const geometry::TriangleMesh& objectMesh() const = 0;
  // World <- object and hand <- object, now.
  [[nodiscard]] virtual Eigen::Isometry3d objectPose() const = 0;
  [[nodiscard]] virtual Eigen::Isometry3d objectInHand() const = 0;
};

}  // namespace tactex::sim
