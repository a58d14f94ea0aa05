// The primitives' signed distances and the random draw of an object spec.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "tactex/sim/object_generator.hpp"

namespace tactex::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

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

double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

double uniformIn(std::mt19937_64& rng, double low, double high) {
  return low + (high - low) * uniform01(rng);
}

Eigen::Quaterniond uniformRotation(std::mt19937_64& rng) {
  // Shoemake's subgroup algorithm: uniform on SO(3).
  const double u1 = uniform01(rng);
  const double u2 = uniform01(rng) * 2.0 * kPi;
  const double u3 = uniform01(rng) * 2.0 * kPi;
  const double a = std::sqrt(1.0 - u1);
  const double b = std::sqrt(u1);
  return Eigen::Quaterniond(a * std::cos(u3), a * std::sin(u2), a * std::cos(u2), b * std::sin(u3))
      .normalized();
}

namespace {

int uniformIndex(std::mt19937_64& rng, int count) {
  return static_cast<int>(uniform01(rng) * count) % count;
}

// Bars, rods, slabs and knobs: one long half extent (primitive z) and two short ones, so that
// unions have arms; a lump of round parts looks alike from too many sides to need a unique
// insertion orientation.
Primitive drawShape(std::mt19937_64& rng, const ObjectGeneratorOptions& options) {
  const double lo = options.min_half_extent;
  const double hi = options.max_half_extent;
  const double short_hi = lo + 0.375 * (hi - lo);
  Primitive primitive;
  primitive.kind = static_cast<PrimitiveKind>(uniformIndex(rng, 6));
  const double length = uniformIn(rng, 0.4 * hi, hi);
  switch (primitive.kind) {
    case PrimitiveKind::kBox:
    case PrimitiveKind::kEllipsoid:
      primitive.size << uniformIn(rng, lo, short_hi), uniformIn(rng, lo, short_hi), length;
      break;
    case PrimitiveKind::kRoundedBox:
      primitive.size << uniformIn(rng, lo, short_hi), uniformIn(rng, lo, short_hi), length;
      primitive.rounding = uniformIn(rng, 0.2, 0.6) * primitive.size.minCoeff();
      break;
    case PrimitiveKind::kSphere:
      primitive.size.setConstant(uniformIn(rng, 1.5 * lo, short_hi + lo));
      break;
    case PrimitiveKind::kCylinder:
    case PrimitiveKind::kCapsule: {
      const double radius = uniformIn(rng, lo, short_hi);
      primitive.size << radius, radius,
          primitive.kind == PrimitiveKind::kCapsule ? std::max(0.5 * lo, length - radius) : length;
      break;
    }
  }
  return primitive;
}

// The outward direction of the union's surface near `point` (normalized distance gradient).
Eigen::Vector3d outwardDirection(const ObjectSpec& spec, const Eigen::Vector3d& point) {
  constexpr double kStep = 1e-4;
  Eigen::Vector3d gradient;
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d offset = kStep * Eigen::Vector3d::Unit(axis);
    gradient[axis] = spec.signedDistance(point + offset) - spec.signedDistance(point - offset);
  }
  return gradient.norm() > 0.0 ? gradient.normalized() : Eigen::Vector3d::UnitZ();
}

// A point between `shallowest` and `deepest` below the surface of the union so far, by
// rejection from its bounding box. Near the surface rather than anywhere inside, so the new
// primitive sticks out and the union is not a round lump, yet it overlaps what is there.
Eigen::Vector3d drawPointUnderSurface(std::mt19937_64& rng, const ObjectSpec& spec,
                                      double shallowest, double deepest) {
  const Eigen::AlignedBox3d box = spec.bounds();
  for (int attempt = 0; attempt < 100000; ++attempt) {
    const Eigen::Vector3d point(uniformIn(rng, box.min().x(), box.max().x()),
                                uniformIn(rng, box.min().y(), box.max().y()),
                                uniformIn(rng, box.min().z(), box.max().z()));
    const double distance = spec.signedDistance(point);
    if (distance <= -shallowest && distance >= -deepest) return point;
  }
  // Every primitive is at least 2 min_half_extent thick, so a band this shallow exists and
  // this is not reached in practice; the first centre is a safe answer regardless.
  return spec.primitives.front().pose.translation();
}

}  // namespace

ObjectSpec drawObjectSpec(std::mt19937_64& rng, const ObjectGeneratorOptions& options) {
  if (!(options.min_half_extent > 0.0) || !(options.max_half_extent > options.min_half_extent)) {
    throw std::invalid_argument(
        "object generator: half extents [" + std::to_string(options.min_half_extent) + ", " +
        std::to_string(options.max_half_extent) + "] m, expected 0 < min < max");
  }
  ObjectSpec spec;
  const int count = 1 + uniformIndex(rng, 3);
  for (int i = 0; i < count; ++i) {
    Primitive primitive = drawShape(rng, options);
    Eigen::Matrix3d rotation = uniformRotation(rng).toRotationMatrix();
    if (!spec.primitives.empty()) {
      // An arm: one end anchored just under the surface of what is there (a solid overlap),
      // the long axis turned to point outwards.
      const Eigen::Vector3d anchor =
          drawPointUnderSurface(rng, spec, 0.5 * options.min_half_extent, options.min_half_extent);
      if (rotation.col(2).dot(outwardDirection(spec, anchor)) < 0.0) {
        rotation.col(2) *= -1.0;
        rotation.col(1) *= -1.0;
      }
      primitive.pose.translation() = anchor + 0.6 * primitive.size.z() * rotation.col(2);
    }
    primitive.pose.linear() = rotation;
    spec.primitives.push_back(primitive);
  }
  return spec;
}

}  // namespace tactex::sim
