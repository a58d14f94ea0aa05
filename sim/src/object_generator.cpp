// Drawing an object spec, and meshing it: signed distance on a grid -> zero level set ->
// decimation -> checked closed genus-0 manifold, scaled and recentred.
#include "tactex/sim/object_generator.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "tactex/geometry/implicit_surface.hpp"

namespace tactex::sim {

namespace {

// The grid never gets more samples than this per axis, so a large spec costs no more than
// about 2 million distance evaluations (the mesh is scaled down afterwards anyway).
constexpr int kMaxSamplesPerAxis = 128;

geometry::SampledField sampleDistance(const ObjectSpec& spec, double spacing) {
  Eigen::AlignedBox3d box = spec.bounds();
  const double longest = box.sizes().maxCoeff();
  geometry::SampledField field;
  field.spacing = std::max(spacing, longest / (kMaxSamplesPerAxis - 6));
  // Two empty cells of margin on every side keep the zero set away from the grid border, so
  // the contour closes.
  field.origin = box.min().array() - 2.5 * field.spacing;
  field.dimensions =
      ((box.sizes().array() + 5.0 * field.spacing) / field.spacing).ceil().cast<int>() + 1;
  const Eigen::Vector3i& n = field.dimensions;
  field.values.reserve(static_cast<std::size_t>(n.x()) * n.y() * n.z());
  for (int k = 0; k < n.z(); ++k) {
    for (int j = 0; j < n.y(); ++j) {
      for (int i = 0; i < n.x(); ++i) {
        field.values.push_back(
            static_cast<float>(spec.signedDistance(field.samplePosition(i, j, k))));
      }
    }
  }
  return field;
}

int connectedComponents(const geometry::TriangleMesh& mesh) {
  std::vector<int> parent(static_cast<std::size_t>(mesh.vertexCount()));
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int v) {
    while (parent[v] != v)
      v = parent[v] = parent[parent[v]];
    return v;
  };
  for (int f = 0; f < mesh.faceCount(); ++f) {
    for (int k = 1; k < 3; ++k)
      parent[root(mesh.faces(k, f))] = root(mesh.faces(0, f));
  }
  int components = 0;
  for (int v = 0; v < mesh.vertexCount(); ++v)
    components += root(v) == v ? 1 : 0;
  return components;
}

// Closed, oriented, one component, genus 0; returns why not, or an empty string.
std::string genusZeroDefect(const geometry::TriangleMesh& mesh) {
  const geometry::MeshTopology topology = geometry::analyzeTopology(mesh);
  if (!topology.closedOrientedManifold()) return "not a closed oriented manifold";
  if (connectedComponents(mesh) != 1) return "more than one connected component";
  if (topology.euler_characteristic != 2) {
    return "Euler characteristic " + std::to_string(topology.euler_characteristic) + ", expected 2";
  }
  return "";
}

}  // namespace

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
    Eigen::Vector3d point(uniformIn(rng, box.min().x(), box.max().x()),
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

geometry::TriangleMesh meshObjectSpec(const ObjectSpec& spec,
                                      const ObjectGeneratorOptions& options) {
  if (spec.primitives.empty()) throw std::invalid_argument("meshObjectSpec: no primitives");
  if (!(options.grid_spacing > 0.0) || options.target_faces < 100) {
    throw std::invalid_argument("meshObjectSpec: grid spacing " +
                                std::to_string(options.grid_spacing) + " m and target " +
                                std::to_string(options.target_faces) +
                                " faces, expected spacing > 0 and at least 100 faces");
  }
  // A few deterministic variants of grid and target; the first genus-0 result wins.
  std::string defect;
  for (const double grid_factor : {1.0, 1.13}) {
    const geometry::TriangleMesh dense =
        geometry::contourZeroLevel(sampleDistance(spec, grid_factor * options.grid_spacing));
    if (dense.faceCount() == 0) {
      throw std::runtime_error("meshObjectSpec: the signed distance has no zero set on the grid");
    }
    for (const double target_factor : {1.0, 1.12, 0.89}) {
      // Quadric decimation can fold an edge onto three faces near a pinch of the dense
      // surface; another target (or grid) is tried then.
      geometry::TriangleMesh mesh = geometry::orientOutwards(
          geometry::decimate(dense, static_cast<int>(target_factor * options.target_faces)));
      defect = genusZeroDefect(mesh);
      if (defect.empty()) return mesh;
    }
  }
  throw std::runtime_error("meshObjectSpec: the meshed union is " + defect);
}

double windingNumber(const geometry::TriangleMesh& mesh, const Eigen::Vector3d& point) {
  // Each face's signed solid angle seen from `point` (Van Oosterom and Strackee's formula).
  double solid_angle = 0.0;
  for (int f = 0; f < mesh.faceCount(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f)) - point;
    const Eigen::Vector3d b = mesh.vertices.col(mesh.faces(1, f)) - point;
    const Eigen::Vector3d c = mesh.vertices.col(mesh.faces(2, f)) - point;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double numerator = a.dot(b.cross(c));
    const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    solid_angle += 2.0 * std::atan2(numerator, denominator);
  }
  return solid_angle / (4.0 * M_PI);
}

double widestExtent(const geometry::TriangleMesh& mesh) {
  double widest_squared = 0.0;
  const Eigen::Index n = mesh.vertices.cols();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d p = mesh.vertices.col(i);
    for (Eigen::Index j = i + 1; j < n; ++j) {
      widest_squared = std::max(widest_squared, (mesh.vertices.col(j) - p).squaredNorm());
    }
  }
  return std::sqrt(widest_squared);
}

GeneratedObject drawObject(std::mt19937_64& rng, const ObjectGeneratorOptions& options) {
  std::string last_defect;
  for (int draw = 0; draw < options.max_draws; ++draw) {
    GeneratedObject object;
    object.spec = drawObjectSpec(rng, options);
    try {
      object.mesh = meshObjectSpec(object.spec, options);
    } catch (const std::runtime_error& error) {
      last_defect = error.what();
      continue;  // e.g. three primitives closing a loop (genus 1): draw again
    }
    const Eigen::Vector3d centroid = object.mesh.volumeCentroid();
    if (windingNumber(object.mesh, centroid) < 0.5) {
      last_defect = "volume centroid outside the solid";
      continue;
    }
    const double widest = widestExtent(object.mesh);
    object.scale = std::min(1.0, options.max_extent / widest);
    object.mesh.vertices = (object.mesh.vertices.colwise() - centroid) * object.scale;
    return object;
  }
  throw std::runtime_error("drawObject: no valid object in " + std::to_string(options.max_draws) +
                           " draws; last: " + last_defect);
}

geometry::TriangleMesh generateObject(std::uint64_t seed, const ObjectGeneratorOptions& options) {
  std::mt19937_64 rng(seed);
  return drawObject(rng, options).mesh;
}

}  // namespace tactex::sim
