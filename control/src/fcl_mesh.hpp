// Private to tactex::control: FCL views of the project's triangle meshes.
#pragma once

#include <fcl/fcl.h>

#include <memory>

#include "tactex/geometry/triangle_mesh.hpp"

namespace tactex::control::detail {

using FclMesh = fcl::BVHModel<fcl::OBBRSSd>;
// Oriented boxes alone: FCL's collision checks between OBBRSS models test only their boxes, so
// two OBB models answer them the same, with a tree that is cheaper to build (no swept spheres);
// FCL has no distance queries between them.
using FclObbMesh = fcl::BVHModel<fcl::OBBd>;

// Throws std::invalid_argument when the mesh is empty or indexes past its vertices.
std::shared_ptr<FclMesh> toFclMesh(const geometry::TriangleMesh& mesh, const char* what);
std::shared_ptr<FclObbMesh> toFclObbMesh(const geometry::TriangleMesh& mesh, const char* what);

inline fcl::Transform3d toFcl(const Eigen::Isometry3d& pose) {
  fcl::Transform3d transform = fcl::Transform3d::Identity();
  transform.linear() = pose.linear();
  transform.translation() = pose.translation();
  return transform;
}

}  // namespace tactex::control::detail
