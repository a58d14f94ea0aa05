// Meshes with exactly known geometry for the geometry tests: a box and a faceted cylinder
// whose vertices lie on the true surface.
#pragma once

#include <cmath>

#include "tactex/geometry/triangle_mesh.hpp"

namespace tactex::sim::testing {

// Axis-aligned box centred at the origin with the given half extents, outward oriented.
inline geometry::TriangleMesh centredBox(double hx, double hy, double hz) {
  geometry::TriangleMesh mesh;
  mesh.vertices.resize(3, 8);
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.col(i) << (i & 1 ? hx : -hx), (i & 2 ? hy : -hy), (i & 4 ? hz : -hz);
  }
  mesh.faces.resize(3, 12);
  mesh.faces << 0, 0, 4, 4, 0, 0, 2, 2, 0, 0, 1, 1,  //
      2, 3, 5, 7, 1, 5, 6, 7, 4, 6, 3, 7,            //
      3, 1, 7, 6, 5, 4, 7, 3, 6, 2, 7, 5;
  return mesh;
}

// Cylinder about z, radius r, z in [-h, h], `sides` vertices per rim (vertex 0 at angle 0),
// plus one centre vertex per cap.
inline geometry::TriangleMesh centredCylinder(double r, double h, int sides) {
  geometry::TriangleMesh mesh;
  mesh.vertices.resize(3, 2 * sides + 2);
  for (int i = 0; i < sides; ++i) {
    const double angle = 2.0 * M_PI * i / sides;
    mesh.vertices.col(i) << r * std::cos(angle), r * std::sin(angle), -h;
    mesh.vertices.col(sides + i) << r * std::cos(angle), r * std::sin(angle), h;
  }
  const int bottom = 2 * sides;
  const int top = 2 * sides + 1;
  mesh.vertices.col(bottom) << 0.0, 0.0, -h;
  mesh.vertices.col(top) << 0.0, 0.0, h;
  mesh.faces.resize(3, 4 * sides);
  for (int i = 0; i < sides; ++i) {
    const int j = (i + 1) % sides;
    mesh.faces.col(4 * i) << i, j, sides + j;
    mesh.faces.col(4 * i + 1) << i, sides + j, sides + i;
    mesh.faces.col(4 * i + 2) << bottom, j, i;
    mesh.faces.col(4 * i + 3) << top, sides + i, sides + j;
  }
  return mesh;
}

}  // namespace tactex::sim::testing
