// The object mesh as the kinematic world's per-frame queries want it: Simbody's triangle mesh
// (its OBB tree and exact ray cast), the tree flattened, and the mesh in the tree's own face
// numbering. The renderer and the support finder of a world share one, and so do the worlds of
// one process that hold the same mesh: a campaign runs hundreds of missions per object, and
// building the tree was a few percent of each ideal mission. Private to sim/.
#pragma once

#include <simmath/internal/ContactGeometry.h>

#include <Eigen/Core>
#include <memory>

#include "flat_obb_tree.hpp"
#include "tactex/geometry/triangle_mesh.hpp"

namespace tactex::sim::detail {

struct ObjectTree {
  std::unique_ptr<SimTK::ContactGeometry::TriangleMesh> mesh;
  FlatObbTree flat;
  Eigen::Matrix3Xd vertices;  // object frame, in the tree's numbering
  Eigen::Matrix3Xi faces;
};

// The tree of `mesh`, built on first use and kept for the few meshes used last (the same
// vertices and faces, bit for bit, give the same tree). Immutable once built; safe to call
// from several threads. Throws std::invalid_argument, naming `what`, when a face indexes past
// the vertices or Simbody refuses the mesh as not closed.
[[nodiscard]] std::shared_ptr<const ObjectTree> sharedObjectTree(const geometry::TriangleMesh& mesh,
                                                                 const char* what);

}  // namespace tactex::sim::detail
