// Private to tactex::control: FCL views of the project's triangle meshes.
#pragma once

#include <fcl/fcl.h>

#include <memory>

#include "tactex/geometry/triangle_mesh.hpp"

namespace tactex::control::detail {

using FclMesh = fcl::BVHModel<fcl::OBBRSSd>;

// Throws std::invalid_argument when the mesh is empty or indexes past its vertices.
std::shared_ptr<FclMesh> toFclMesh(const geometry::TriangleMesh& mesh, const char* what);

inline fcl::Transform3d toFcl(const Eigen::Isometry3d& pose) {
  fcl::Transform3d transform = fcl::Transform3d::Identity();
  transform.linear() = pose.linear();
  transform.translation() = pose.translation();
  return transform;
}

}  // namespace tactex::control::detail
