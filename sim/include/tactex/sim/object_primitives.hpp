// The solids random test objects are made of: boxes, rounded boxes, cylinders, spheres,
// ellipsoids and capsules as signed distances in the object frame (m), and their unions.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace tactex::sim {

enum class PrimitiveKind { kBox, kRoundedBox, kCylinder, kSphere, kEllipsoid, kCapsule };

[[nodiscard]] std::string primitiveName(PrimitiveKind kind);

struct Primitive {
  PrimitiveKind kind = PrimitiveKind::kBox;
  // Box, rounded box, ellipsoid: half extents along the primitive's x, y, z. Sphere: radius in
  // x. Cylinder, capsule: radius in x, half length of the axis (primitive z) in z; the capsule's
  // hemispherical caps come on top of the half length.
  Eigen::Vector3d size = Eigen::Vector3d::Constant(0.01);
  double rounding = 0.0;  // rounded box: edge radius (< smallest half extent)
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // object <- primitive

  // Signed distance (negative inside) of a point in the object frame. Exact for all but the
  // ellipsoid, whose value is a first-order estimate with the exact zero set.
  [[nodiscard]] double signedDistance(const Eigen::Vector3d& point) const;
  // An axis-aligned box in the object frame that contains the primitive.
  [[nodiscard]] Eigen::AlignedBox3d bounds() const;
};

struct ObjectSpec {
  std::vector<Primitive> primitives;
  [[nodiscard]] double signedDistance(const Eigen::Vector3d& point) const;  // of the union
  [[nodiscard]] Eigen::AlignedBox3d bounds() const;
};

}  // namespace tactex::sim
