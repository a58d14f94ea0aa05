// Random test objects: unions of 1 to 3 randomly sized and posed primitives (box, rounded
// box, cylinder, sphere, ellipsoid, capsule). The union's signed distance is sampled on a grid
// and meshed (zero level set, then decimation; geometry/implicit_surface.hpp) into one closed,
// outward-oriented, genus-0 triangle mesh, scaled to a widest extent of at most 50 mm and shifted
// so its origin is the volume centroid. A union whose volume centroid lies outside the solid
// (a bent arm, say) is drawn again: the shape belief is a radius about that centroid, and from
// a point outside the solid some rays never meet the surface, so no such belief can describe
// it.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <random>

#include "tactex/geometry/triangle_mesh.hpp"
#include "tactex/sim/object_primitives.hpp"
#include "tactex/sim/uniform_draws.hpp"

namespace tactex::sim {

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

// Draws specs until one meshes into a closed genus-0 manifold whose volume centroid lies inside
// the solid (winding number above 1/2). Throws std::runtime_error after max_draws failures,
// naming the last draw's defect.
[[nodiscard]] GeneratedObject drawObject(std::mt19937_64& rng,
                                         const ObjectGeneratorOptions& options = {});

// drawObject with a generator seeded by `seed`: the same seed gives the same mesh.
[[nodiscard]] geometry::TriangleMesh generateObject(std::uint64_t seed,
                                                    const ObjectGeneratorOptions& options = {});

// The generalized winding number of a closed, outward-oriented mesh about `point`: the solid
// angle its faces subtend there over 4 pi, 1 inside the solid and 0 outside (up to rounding),
// away from the surface.
[[nodiscard]] double windingNumber(const geometry::TriangleMesh& mesh,
                                   const Eigen::Vector3d& point);

// Largest distance between two vertices (the object's width in its widest direction).
[[nodiscard]] double widestExtent(const geometry::TriangleMesh& mesh);

}  // namespace tactex::sim
