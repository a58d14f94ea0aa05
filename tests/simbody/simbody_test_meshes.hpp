// Finely tessellated test solids for the Simbody world (elastic-foundation contact samples
// face centroids, so faces must be small next to a contact patch).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "tactex/geometry/triangle_mesh.hpp"

namespace tactex::sim::testing {

// A box of the given full size centred on the origin, each face an n-by-n grid of quads with
// shared vertices along the edges, outward counter-clockwise faces.
inline geometry::TriangleMesh makeBox(const Eigen::Vector3d& size, int n) {
  std::map<std::array<int, 3>, int> index_of;  // lattice point -> vertex index
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> faces;
  auto vertex = [&](const std::array<int, 3>& p) {
    auto found = index_of.find(p);
    if (found != index_of.end()) return found->second;
    const Eigen::Vector3d unit(p[0], p[1], p[2]);
    vertices.push_back((unit / n - Eigen::Vector3d::Constant(0.5)).cwiseProduct(size));
    return index_of[p] = static_cast<int>(vertices.size()) - 1;
  };
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    for (int high = 0; high <= 1; ++high) {
      for (int a = 0; a < n; ++a) {
        for (int b = 0; b < n; ++b) {
          auto corner = [&](int da, int db) {
            std::array<int, 3> p{};
            p[axis] = high * n;
            p[u] = a + da;
            p[v] = b + db;
            return vertex(p);
          };
          const int c00 = corner(0, 0), c10 = corner(1, 0), c11 = corner(1, 1), c01 = corner(0, 1);
          // (u, v, axis) is right-handed, so u-then-v turns counter-clockwise seen from +axis.
          if (high) {
            faces.emplace_back(c00, c10, c11);
            faces.emplace_back(c00, c11, c01);
          } else {
            faces.emplace_back(c00, c11, c10);
            faces.emplace_back(c00, c01, c11);
          }
        }
      }
    }
  }
  geometry::TriangleMesh mesh;
  mesh.vertices.resize(3, static_cast<int>(vertices.size()));
  for (size_t i = 0; i < vertices.size(); ++i)
    mesh.vertices.col(static_cast<int>(i)) = vertices[i];
  mesh.faces.resize(3, static_cast<int>(faces.size()));
  for (size_t i = 0; i < faces.size(); ++i)
    mesh.faces.col(static_cast<int>(i)) = faces[i];
  return mesh;
}

// An icosphere: the icosahedron with each face split `levels` times into four, vertices pushed
// onto the sphere. 20 * 4^levels faces.
inline geometry::TriangleMesh makeSphere(double radius, int levels) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> vertices = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                           {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                           {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Eigen::Vector3i> faces = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (auto& v : vertices)
    v.normalize();
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> midpoint;
    auto middle = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto found = midpoint.find(key);
      if (found != midpoint.end()) return found->second;
      vertices.push_back((vertices[a] + vertices[b]).normalized());
      return midpoint[key] = static_cast<int>(vertices.size()) - 1;
    };
    std::vector<Eigen::Vector3i> finer;
    for (const auto& f : faces) {
      const int ab = middle(f[0], f[1]), bc = middle(f[1], f[2]), ca = middle(f[2], f[0]);
      finer.emplace_back(f[0], ab, ca);
      finer.emplace_back(f[1], bc, ab);
      finer.emplace_back(f[2], ca, bc);
      finer.emplace_back(ab, bc, ca);
    }
    faces.swap(finer);
  }
  geometry::TriangleMesh mesh;
  mesh.vertices.resize(3, static_cast<int>(vertices.size()));
  for (size_t i = 0; i < vertices.size(); ++i)
    mesh.vertices.col(static_cast<int>(i)) = radius * vertices[i];
  mesh.faces.resize(3, static_cast<int>(faces.size()));
  for (size_t i = 0; i < faces.size(); ++i)
    mesh.faces.col(static_cast<int>(i)) = faces[i];
  return mesh;
}

}  // namespace tactex::sim::testing
