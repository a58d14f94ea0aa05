// Test mesh helpers for the tactile renderer and the kinematic world tests: a torus (the one
// non-convex, genus-one solid they need) and the inscribed radius of a faceted sphere. Boxes
// and spheres come from tactex/geometry/mesh_primitives.hpp.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "tactex/geometry/triangle_mesh.hpp"

namespace tactex::sim::test {

// Triangle soup -> indexed mesh, merging vertices that coincide to 1e-9 m.
inline geometry::TriangleMesh weld(const std::vector<std::array<Eigen::Vector3d, 3>>& triangles) {
  std::map<std::array<long long, 3>, int> index_of;
  std::vector<Eigen::Vector3d> vertices;
  geometry::TriangleMesh mesh;
  mesh.faces.resize(3, static_cast<int>(triangles.size()));
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& p = triangles[f][k];
      const std::array<long long, 3> key{std::llround(p.x() * 1e9), std::llround(p.y() * 1e9),
                                         std::llround(p.z() * 1e9)};
      auto [it, inserted] = index_of.emplace(key, static_cast<int>(vertices.size()));
      if (inserted) vertices.push_back(p);
      mesh.faces(k, static_cast<int>(f)) = it->second;
    }
  }
  mesh.vertices.resize(3, static_cast<int>(vertices.size()));
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    mesh.vertices.col(static_cast<int>(i)) = vertices[i];
  }
  return mesh;
}

// Orients every face of a mesh that is star-shaped about the origin outward.
inline void orientOutwardFromOrigin(std::vector<std::array<Eigen::Vector3d, 3>>& triangles) {
  for (auto& t : triangles) {
    const Eigen::Vector3d normal = (t[1] - t[0]).cross(t[2] - t[0]);
    if (normal.dot(t[0] + t[1] + t[2]) < 0.0) std::swap(t[1], t[2]);
  }
}

// Distance from the centre to the nearest face plane of a mesh inscribed in a sphere: the
// faceted surface lies between this radius and the sphere's.
inline double inscribedRadius(const geometry::TriangleMesh& mesh) {
  double nearest = INFINITY;
  for (int f = 0; f < mesh.faceCount(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f));
    const Eigen::Vector3d n =
        (mesh.vertices.col(mesh.faces(1, f)) - a).cross(mesh.vertices.col(mesh.faces(2, f)) - a);
    nearest = std::min(nearest, std::abs(n.normalized().dot(a)));
  }
  return nearest;
}

// Torus about the z axis (genus one, non-convex): rays can cross it four times.
inline geometry::TriangleMesh makeTorus(double ring_radius, double tube_radius, int ring_segments,
                                        int tube_segments) {
  auto point = [&](int i, int j) {
    const double u = 2.0 * M_PI * i / ring_segments;
    const double v = 2.0 * M_PI * j / tube_segments;
    const double rho = ring_radius + tube_radius * std::cos(v);
    return Eigen::Vector3d(rho * std::cos(u), rho * std::sin(u), tube_radius * std::sin(v));
  };
  std::vector<std::array<Eigen::Vector3d, 3>> triangles;
  for (int i = 0; i < ring_segments; ++i) {
    for (int j = 0; j < tube_segments; ++j) {
      const Eigen::Vector3d p00 = point(i, j), p10 = point(i + 1, j);
      const Eigen::Vector3d p11 = point(i + 1, j + 1), p01 = point(i, j + 1);
      // Outward: d/du x d/dv points away from the tube's centre line.
      triangles.push_back({p00, p10, p11});
      triangles.push_back({p00, p11, p01});
    }
  }
  geometry::TriangleMesh mesh = weld(triangles);
  if (mesh.volume() < 0.0) mesh.faces.row(1).swap(mesh.faces.row(2));
  return mesh;
}

}  // namespace tactex::sim::test
