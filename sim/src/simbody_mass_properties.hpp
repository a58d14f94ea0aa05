// Rigid-body mass properties of a closed triangle mesh of uniform density (private).
#pragma once

#include <Eigen/Core>

#include "tactex/geometry/triangle_mesh.hpp"

namespace tactex::sim {

struct MeshMassProperties {
  double mass = 0.0;                                                 // kg
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();                // m, in the mesh frame
  Eigen::Matrix3d inertia_about_centroid = Eigen::Matrix3d::Zero();  // kg m^2, mesh axes
};

// Exact for a closed, outward-oriented mesh (sums signed tetrahedra from the origin). Throws
// std::invalid_argument when the enclosed volume is not positive or density is not > 0.
[[nodiscard]] MeshMassProperties meshMassProperties(const geometry::TriangleMesh& mesh,
                                                    double density);

}  // namespace tactex::sim
