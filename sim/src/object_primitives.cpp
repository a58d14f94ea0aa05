// Signed distances and bounds of the primitives and of their unions.
#include "tactex/sim/object_primitives.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tactex::sim {

namespace {

double boxDistance(const Eigen::Vector3d& q, const Eigen::Vector3d& half) {
  const Eigen::Vector3d d = q.cwiseAbs() - half;
  return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
}

double cylinderDistance(const Eigen::Vector3d& q, double radius, double half_length) {
  const Eigen::Vector2d d(q.head<2>().norm() - radius, std::abs(q.z()) - half_length);
  return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
}

double ellipsoidDistance(const Eigen::Vector3d& q, const Eigen::Vector3d& radii) {
  // k0 (k0 - 1) / k1 with k0 = |q / r|, k1 = |q / r^2|: zero exactly on the surface, the
  // right sign everywhere, and close to the true distance near the surface.
  const double k0 = q.cwiseQuotient(radii).norm();
  const double k1 = q.cwiseQuotient(radii.cwiseProduct(radii)).norm();
  if (k1 == 0.0) return -radii.minCoeff();
  return k0 * (k0 - 1.0) / k1;
}

Eigen::Vector3d localHalfExtent(const Primitive& primitive) {
  const Eigen::Vector3d& s = primitive.size;
  switch (primitive.kind) {
    case PrimitiveKind::kSphere:
      return Eigen::Vector3d::Constant(s.x());
    case PrimitiveKind::kCylinder:
      return {s.x(), s.x(), s.z()};
    case PrimitiveKind::kCapsule:
      return {s.x(), s.x(), s.z() + s.x()};
    default:
      return s;
  }
}

}  // namespace

std::string primitiveName(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::kBox:
      return "box";
    case PrimitiveKind::kRoundedBox:
      return "rounded box";
    case PrimitiveKind::kCylinder:
      return "cylinder";
    case PrimitiveKind::kSphere:
      return "sphere";
    case PrimitiveKind::kEllipsoid:
      return "ellipsoid";
    case PrimitiveKind::kCapsule:
      return "capsule";
  }
  return "unknown";
}

double Primitive::signedDistance(const Eigen::Vector3d& point) const {
  const Eigen::Vector3d q = pose.linear().transpose() * (point - pose.translation());
  switch (kind) {
    case PrimitiveKind::kBox:
      return boxDistance(q, size);
    case PrimitiveKind::kRoundedBox:
      return boxDistance(q, size - Eigen::Vector3d::Constant(rounding)) - rounding;
    case PrimitiveKind::kCylinder:
      return cylinderDistance(q, size.x(), size.z());
    case PrimitiveKind::kSphere:
      return q.norm() - size.x();
    case PrimitiveKind::kEllipsoid:
      return ellipsoidDistance(q, size);
    case PrimitiveKind::kCapsule: {
      const double along = std::clamp(q.z(), -size.z(), size.z());
      return (q - Eigen::Vector3d(0.0, 0.0, along)).norm() - size.x();
    }
  }
  throw std::logic_error("signedDistance: unknown primitive kind");
}

Eigen::AlignedBox3d Primitive::bounds() const {
  const Eigen::Vector3d half = localHalfExtent(*this);
  // The rotated box's half extent along each world axis is |R| * half.
  const Eigen::Vector3d reach = pose.linear().cwiseAbs() * half;
  return {pose.translation() - reach, pose.translation() + reach};
}

double ObjectSpec::signedDistance(const Eigen::Vector3d& point) const {
  double distance = std::numeric_limits<double>::infinity();
  for (const Primitive& primitive : primitives) {
    distance = std::min(distance, primitive.signedDistance(point));
  }
  return distance;
}

Eigen::AlignedBox3d ObjectSpec::bounds() const {
  Eigen::AlignedBox3d box;
  for (const Primitive& primitive : primitives)
    box.extend(primitive.bounds());
  return box;
}

}  // namespace tactex::sim
