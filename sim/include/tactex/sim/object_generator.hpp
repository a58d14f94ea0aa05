// Random test objects: unions of 1 to 3 randomly sized and posed primitives (box, rounded
// box, cylinder, sphere, ellipsoid, capsule). The union's signed distance is sampled on a grid
// and meshed with VTK (flying edges, then decimation) into one closed, outward-oriented,
// genus-0 triangle mesh, scaled to a widest extent of at most 50 mm and shifted so its origin
// is the volume centroid.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "tactex/geometry/triangle_mesh.hpp"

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

struct ObjectGeneratorOptions {
  double max_extent = 0.05;        // m, largest distance between two points of the object
  double min_half_extent = 0.004;  // m, no primitive thinner than twice this
  double max_half_extent = 0.025;  // m
  double grid_spacing = 0.0006;    // m, signed-distance sampling step for meshing
  int target_faces = 1800;         // faces after decimation (the mesh keeps 0.7x - 1.3x this)
  int max_draws = 50;              // spec draws before giving up (each must mesh to genus 0)
};

// Draws 1-3 primitives, each with one long half extent (primitive z) in [0.4, 1] max_half_extent
// and short ones in [min, min + 0.375 (max - min)]. The first is centred at the origin; each
// later one is an arm: the point 0.6 half lengths back from its centre along its long axis lies
// between half and one min_half_extent under the surface of the union so far, and the axis
// points outwards there, so the union is connected and has a distinct outline. Deterministic given
// the generator state.
[[nodiscard]] ObjectSpec drawObjectSpec(std::mt19937_64& rng,
                                        const ObjectGeneratorOptions& options = {});

// Meshes the union. Throws std::runtime_error when the result is not a closed genus-0
// manifold (which drawObject then treats as a rejected draw).
[[nodiscard]] geometry::TriangleMesh meshObjectSpec(const ObjectSpec& spec,
                                                    const ObjectGeneratorOptions& options = {});

struct GeneratedObject {
  ObjectSpec spec;              // primitives in the frame before recentring and scaling
  double scale = 1.0;           // applied to reach max_extent (1 when already small enough)
  geometry::TriangleMesh mesh;  // origin at the volume centroid
};

// Draws specs until one meshes into a closed genus-0 manifold. Throws std::runtime_error after
// max_draws failures.
[[nodiscard]] GeneratedObject drawObject(std::mt19937_64& rng,
                                         const ObjectGeneratorOptions& options = {});

// drawObject with a generator seeded by `seed`: the same seed gives the same mesh.
[[nodiscard]] geometry::TriangleMesh generateObject(std::uint64_t seed,
                                                    const ObjectGeneratorOptions& options = {});

// Largest distance between two vertices (the object's width in its widest direction).
[[nodiscard]] double widestExtent(const geometry::TriangleMesh& mesh);

// Uniform draws from raw generator output, so a seed means the same object with every
// standard library (std::uniform_real_distribution is implementation-defined).
[[nodiscard]] double uniform01(std::mt19937_64& rng);
[[nodiscard]] double uniformIn(std::mt19937_64& rng, double low, double high);
[[nodiscard]] Eigen::Quaterniond uniformRotation(std::mt19937_64& rng);

}  // namespace tactex::sim
