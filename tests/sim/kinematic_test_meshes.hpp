// Small closed test meshes (boxes, spheres, a torus) for the tactile renderer and the
// kinematic world tests, built here so those tests do not depend on the object generator.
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

// Axis-aligned box centred at the origin, each face split into n x n squares.
inline geometry::TriangleMesh makeBox(const Eigen::Vector3d& half_extents, int n = 1) {
  std::vector<std::array<Eigen::Vector3d, 3>> triangles;
  for (int axis = 0; axis < 3; ++axis) {
    const int u_axis = (axis + 1) % 3;
    const int v_axis = (axis + 2) % 3;
    for (double side : {-1.0, 1.0}) {
      auto corner = [&](int i, int j) {
        Eigen::Vector3d p;
        p[axis] = side * half_extents[axis];
        p[u_axis] = (2.0 * i / n - 1.0) * half_extents[u_axis];
        p[v_axis] = (2.0 * j / n - 1.0) * half_extents[v_axis];
        return p;
      };
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          triangles.push_back({corner(i, j), corner(i + 1, j), corner(i + 1, j + 1)});
          triangles.push_back({corner(i, j), corner(i + 1, j + 1), corner(i, j + 1)});
        }
      }
    }
  }
  orientOutwardFromOrigin(triangles);
  return weld(triangles);
}

// Icosphere: an icosahedron subdivided `levels` times, vertices projected to the sphere
// (20 * 4^levels faces, all vertices exactly on the sphere).
inline geometry::TriangleMesh makeSphere(double radius, int levels) {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  const std::array<Eigen::Vector3d, 12> ico{
      Eigen::Vector3d(-1, g, 0),  Eigen::Vector3d(1, g, 0),   Eigen::Vector3d(-1, -g, 0),
      Eigen::Vector3d(1, -g, 0),  Eigen::Vector3d(0, -1, g),  Eigen::Vector3d(0, 1, g),
      Eigen::Vector3d(0, -1, -g), Eigen::Vector3d(0, 1, -g),  Eigen::Vector3d(g, 0, -1),
      Eigen::Vector3d(g, 0, 1),   Eigen::Vector3d(-g, 0, -1), Eigen::Vector3d(-g, 0, 1)};
  const int faces[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                            {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                            {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                            {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  std::vector<std::array<Eigen::Vector3d, 3>> triangles;
  for (const auto& f : faces) {
    triangles.push_back({ico[f[0]].normalized(), ico[f[1]].normalized(), ico[f[2]].normalized()});
  }
  for (int level = 0; level < levels; ++level) {
    std::vector<std::array<Eigen::Vector3d, 3>> finer;
    for (const auto& t : triangles) {
      const Eigen::Vector3d ab = (t[0] + t[1]).normalized();
      const Eigen::Vector3d bc = (t[1] + t[2]).normalized();
      const Eigen::Vector3d ca = (t[2] + t[0]).normalized();
      finer.push_back({t[0], ab, ca});
      finer.push_back({ab, t[1], bc});
      finer.push_back({ca, bc, t[2]});
      finer.push_back({ab, bc, ca});
    }
    triangles.swap(finer);
  }
  for (auto& t : triangles) {
    for (auto& p : t)
      p *= radius;
  }
  orientOutwardFromOrigin(triangles);
  return weld(triangles);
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
