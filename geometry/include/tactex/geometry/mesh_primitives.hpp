// Closed, outward-oriented triangle meshes of simple solids, centred at the origin, for
// fixtures, robot links and tests.
#pragma once

#include <Eigen/Core>

#include "tactex/geometry/triangle_mesh.hpp"

namespace tactex::geometry {

// A box of full extents `size` (m) along x, y and z, each face an n-by-n grid of squares
// split into two triangles along the same diagonal, vertices shared along the edges
// (6 n^2 + 2 vertices, 12 n^2 faces). n = 1 gives the 8-corner box; a larger n keeps faces
// small next to a contact patch (elastic-foundation contact samples face centroids).
[[nodiscard]] TriangleMesh boxMesh(const Eigen::Vector3d& size, int subdivisions = 1);

// An icosphere: the icosahedron with every face split `levels` times into four, new vertices
// pushed onto the sphere of `radius` (m). 20 * 4^levels faces, every vertex on the sphere, so
// the solid lies inside it.
[[nodiscard]] TriangleMesh sphereMesh(double radius, int levels);

// A cylinder about z of `radius` and full `height` (m): `segments` vertices on each rim (on
// the true circle, vertex i at angle 2 pi i / segments, top rim first) and one centre vertex
// per cap, so the side's chords lie inside the circle.
[[nodiscard]] TriangleMesh cylinderMesh(double radius, double height, int segments);

}  // namespace tactex::geometry
