// Simbody's OBB tree of a triangle mesh copied into flat arrays, so the per-frame traversals
// of the renderer and the support finder touch plain contiguous memory instead of Simbody's
// node handles. Private to sim/.
#pragma once

#include <simmath/internal/ContactGeometry.h>

#include <Eigen/Core>
#include <vector>

namespace tactex::sim::detail {

struct FlatObbNode {
  Eigen::Matrix3d axes;          // columns: the box's axes, mesh frame
  Eigen::Vector3d centre;        // mesh frame
  Eigen::Vector3d half;          // half extents along the axes
  double bounding_radius = 0.0;  // of the sphere about the centre through the corners
  int first = -1;                // children; -1 for a leaf
  int second = -1;
  int begin = 0;  // leaf: its faces are triangles[begin, end)
  int end = 0;
  [[nodiscard]] bool isLeaf() const { return first < 0; }
};

struct FlatObbTree {
  std::vector<FlatObbNode> nodes;  // nodes[0] is the root
  std::vector<int> triangles;      // face indices of the mesh, grouped by leaf
};

[[nodiscard]] FlatObbTree flattenObbTree(const SimTK::ContactGeometry::TriangleMesh& mesh);

}  // namespace tactex::sim::detail
