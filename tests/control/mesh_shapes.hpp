// Closed test meshes with known geometry.
#pragma once

#include <cmath>

#include "tactex/robot/triangle_mesh.hpp"

namespace tactex::control::testing {

// A closed cylinder about z, centred at the origin, with `segments` vertices on each rim
// (the rims lie on the true circle; the sides' chords lie inside it).
inline robot::TriangleMesh cylinderMesh(double radius, double height, int segments) {
  robot::TriangleMesh mesh;
  mesh.vertices.resize(3, 2 * segments + 2);
  for (int i = 0; i < segments; ++i) {
    const double angle = 2.0 * M_PI * i / segments;
    mesh.vertices.col(i) << radius * std::cos(angle), radius * std::sin(angle), 0.5 * height;
    mesh.vertices.col(segments + i) << radius * std::cos(angle), radius * std::sin(angle),
        -0.5 * height;
  }
  const int top = 2 * segments;
  const int bottom = top + 1;
  mesh.vertices.col(top) << 0, 0, 0.5 * height;
  mesh.vertices.col(bottom) << 0, 0, -0.5 * height;
  mesh.faces.resize(3, 4 * segments);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    mesh.faces.col(4 * i + 0) << top, i, j;
    mesh.faces.col(4 * i + 1) << bottom, segments + j, segments + i;
    mesh.faces.col(4 * i + 2) << i, segments + i, segments + j;
    mesh.faces.col(4 * i + 3) << i, segments + j, j;
  }
  return mesh;
}

// An axis-aligned closed box centred at `centre`.
inline robot::TriangleMesh boxMesh(const Eigen::Vector3d& size,
                                   const Eigen::Vector3d& centre = Eigen::Vector3d::Zero()) {
  robot::TriangleMesh mesh;
  mesh.vertices.resize(3, 8);
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.col(i) << (i & 1 ? 0.5 : -0.5) * size.x(), (i & 2 ? 0.5 : -0.5) * size.y(),
        (i & 4 ? 0.5 : -0.5) * size.z();
    mesh.vertices.col(i) += centre;
  }
  mesh.faces.resize(3, 12);
  // Outward counter-clockwise, two triangles per side: -z, +z, -y, +y, -x, +x.
  mesh.faces << 0, 0, 4, 4, 0, 0, 2, 2, 0, 0, 1, 1,  //
      2, 3, 5, 7, 1, 5, 6, 7, 4, 6, 3, 7,            //
      3, 1, 7, 6, 5, 4, 7, 3, 6, 2, 7, 5;
  return mesh;
}

}  // namespace tactex::control::testing
