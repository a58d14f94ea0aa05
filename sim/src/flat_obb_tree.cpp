#include "flat_obb_tree.hpp"

#include <simmath/internal/OrientedBoundingBox.h>

namespace tactex::sim::detail {
namespace {

using TriMesh = SimTK::ContactGeometry::TriangleMesh;

int appendNode(const TriMesh::OBBTreeNode& node, FlatObbTree& tree) {
  const int index = static_cast<int>(tree.nodes.size());
  tree.nodes.emplace_back();
  const SimTK::OrientedBoundingBox& box = node.getBounds();
  const SimTK::Transform& frame = box.getTransform();
  FlatObbNode flat;
  for (int i = 0; i < 3; ++i) {
    flat.half[i] = 0.5 * box.getSize()[i];
    for (int j = 0; j < 3; ++j)
      flat.axes(i, j) = frame.R().asMat33()(i, j);
  }
  // Simbody places the box by a corner; the traversals want its centre.
  const Eigen::Vector3d corner(frame.p()[0], frame.p()[1], frame.p()[2]);
  flat.centre = corner + flat.axes * flat.half;
  flat.bounding_radius = flat.half.norm();
  if (node.isLeafNode()) {
    flat.begin = static_cast<int>(tree.triangles.size());
    for (int face : node.getTriangles())
      tree.triangles.push_back(face);
    flat.end = static_cast<int>(tree.triangles.size());
  } else {
    flat.first = appendNode(node.getFirstChildNode(), tree);
    flat.second = appendNode(node.getSecondChildNode(), tree);
  }
  tree.nodes[index] = flat;
  return index;
}

}  // namespace

FlatObbTree flattenObbTree(const TriMesh& mesh) {
  FlatObbTree tree;
  appendNode(mesh.getOBBTreeNode(), tree);
  return tree;
}

}  // namespace tactex::sim::detail
