#include "simbody_roller_contact.hpp"

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

namespace tactex::sim {
namespace {

using MeshGeometry = SimTK::ContactGeometry::TriangleMesh;

struct Roller {
  SimTK::Transform roller_from_mesh;
  double radius = 0.0;
  double half_length = 0.0;

  // Whether a point of the mesh frame lies inside the finite cylinder.
  bool contains(const SimTK::Vec3& point_in_mesh) const {
    const SimTK::Vec3 p = roller_from_mesh * point_in_mesh;
    return std::abs(p[2]) <= half_length && p[0] * p[0] + p[1] * p[1] < radius * radius;
  }

  // Whether a box, by the sphere around it, can reach into the cylinder.
  bool mayReach(const SimTK::OrientedBoundingBox& box) const {
    const SimTK::Vec3 half_size = box.getSize() / 2;
    const SimTK::Vec3 centre = roller_from_mesh * (box.getTransform() * half_size);
    const double reach = half_size.norm();
    if (std::abs(centre[2]) > half_length + reach) return false;
    return std::hypot(centre[0], centre[1]) < radius + reach;
  }
};

void collectFaces(const MeshGeometry& mesh, const MeshGeometry::OBBTreeNode& node,
                  const Roller& roller, std::set<int>& inside) {
  if (!roller.mayReach(node.getBounds())) return;
  if (!node.isLeafNode()) {
    collectFaces(mesh, node.getFirstChildNode(), roller, inside);
    collectFaces(mesh, node.getSecondChildNode(), roller, inside);
    return;
  }
  // The elastic foundation springs sit at face centroids, so a face counts when its centroid is
  // inside; a face whose centroid is outside would get no force anyway.
  for (const int face : node.getTriangles()) {
    if (roller.contains(mesh.findCentroid(face))) inside.insert(face);
  }
}

}  // namespace

RollerMeshTracker::RollerMeshTracker(double roller_length)
    : SimTK::ContactTracker(SimTK::ContactGeometry::Cylinder::classTypeId(),
                            MeshGeometry::classTypeId()),
      half_length_(0.5 * roller_length) {
  if (!(roller_length > 0.0)) {
    throw std::invalid_argument("RollerMeshTracker: roller length " +
                                std::to_string(roller_length) + " m, expected > 0");
  }
}

bool RollerMeshTracker::trackContact(const SimTK::Contact& prior, const SimTK::Transform& X_GR,
                                     const SimTK::ContactGeometry& roller_geometry,
                                     const SimTK::Transform& X_GM,
                                     const SimTK::ContactGeometry& mesh_geometry,
                                     SimTK::Real cutoff, SimTK::Contact& current) const {
  if (cutoff != 0 || !SimTK::ContactGeometry::Cylinder::isInstance(roller_geometry) ||
      !MeshGeometry::isInstance(mesh_geometry)) {
    throw std::logic_error("RollerMeshTracker: expected a cylinder and a mesh at cutoff 0");
  }
  const MeshGeometry& mesh = MeshGeometry::getAs(mesh_geometry);
  const SimTK::Transform X_RM = ~X_GR * X_GM;
  Roller roller;
  roller.roller_from_mesh = X_RM;
  roller.radius = SimTK::ContactGeometry::Cylinder::getAs(roller_geometry).getRadius();
  roller.half_length = half_length_;
  std::set<int> inside;
  collectFaces(mesh, mesh.getOBBTreeNode(), roller, inside);
  if (inside.empty()) {
    current.clear();
    return true;
  }
  current = SimTK::TriangleMeshContact(prior.getSurface1(), prior.getSurface2(), X_RM,
                                       std::set<int>(), inside);
  return true;
}

}  // namespace tactex::sim
