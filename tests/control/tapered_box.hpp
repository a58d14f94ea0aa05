// A box narrowing toward its top (a frustum of a rectangular pyramid) for the Simbody tests of
// the control procedures: gripped on its sloping sides, it opens the compliant fingers when a
// surface pushes it up between the rollers, which is how those procedures feel contact.
#pragma once

#include <Eigen/Core>

#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/geometry/triangle_mesh.hpp"

namespace tactex::control::testing {

// Bottom face `bottom` (x, y full size), top face `top`, `height` along z; each face an n-by-n
// grid (the elastic-foundation contact samples face centroids, so faces must be small). The
// origin is moved to the volume centroid, as the simulator and the scorers expect.
inline geometry::TriangleMesh taperedBox(const Eigen::Vector2d& bottom, const Eigen::Vector2d& top,
                                         double height, int n) {
  geometry::TriangleMesh mesh =
      geometry::boxMesh(Eigen::Vector3d(bottom.x(), bottom.y(), height), n);
  for (int i = 0; i < mesh.vertexCount(); ++i) {
    // Scaling x and y linearly in z keeps every face of the lattice planar.
    const double t = mesh.vertices(2, i) / height + 0.5;  // 0 at the bottom, 1 at the top
    mesh.vertices(0, i) *= 1.0 + t * (top.x() / bottom.x() - 1.0);
    mesh.vertices(1, i) *= 1.0 + t * (top.y() / bottom.y() - 1.0);
  }
  const Eigen::Vector3d centroid = mesh.volumeCentroid();
  mesh.vertices.colwise() -= centroid;
  return mesh;
}

// Finger opening per metre the object slides up between the rollers, gripped on faces that
// narrow from `bottom_width` to `top_width` over `height`: both sides move out by the slope.
inline double wideningPerPushUp(double bottom_width, double top_width, double height) {
  return (bottom_width - top_width) / height;
}

}  // namespace tactex::control::testing
