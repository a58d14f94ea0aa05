// Closed test meshes with known geometry.
#pragma once

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "tactex/geometry/triangle_mesh.hpp"

namespace tactex::control::testing {

// A closed cylinder about z, centred at the origin, with `segments` vertices on each rim
// (the rims lie on the true circle; the sides' chords lie inside it).
inline geometry::TriangleMesh cylinderMesh(double radius, double height, int segments) {
  geometry::TriangleMesh mesh;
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
inline geometry::TriangleMesh boxMesh(const Eigen::Vector3d& size,
                                      const Eigen::Vector3d& centre = Eigen::Vector3d::Zero()) {
  geometry::TriangleMesh mesh;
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

// A closed sphere: an icosahedron subdivided `levels` times, vertices pushed onto the sphere.
inline geometry::TriangleMesh sphereMesh(double radius, int levels) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> points{{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                      {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                      {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Eigen::Vector3i> faces{{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                     {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                     {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                     {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& p : points)
    p.normalize();
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto found = midpoints.find(key);
      if (found != midpoints.end()) return found->second;
      points.push_back((points[a] + points[b]).normalized());
      return midpoints[key] = static_cast<int>(points.size()) - 1;
    };
    std::vector<Eigen::Vector3i> finer;
    for (const auto& f : faces) {
      const int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      finer.push_back({f[0], ab, ca});
      finer.push_back({f[1], bc, ab});
      finer.push_back({f[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    faces = std::move(finer);
  }
  geometry::TriangleMesh mesh;
  mesh.vertices.resize(3, static_cast<int>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i)
    mesh.vertices.col(static_cast<int>(i)) = radius * points[i];
  mesh.faces.resize(3, static_cast<int>(faces.size()));
  for (std::size_t f = 0; f < faces.size(); ++f)
    mesh.faces.col(static_cast<int>(f)) = faces[f];
  return mesh;
}

}  // namespace tactex::control::testing
