#include "tactex/geometry/mesh_primitives.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace tactex::geometry {
namespace {

TriangleMesh fromLists(const std::vector<Eigen::Vector3d>& vertices,
                       const std::vector<Eigen::Vector3i>& faces) {
  TriangleMesh mesh;
  mesh.vertices.resize(3, static_cast<Eigen::Index>(vertices.size()));
  for (std::size_t i = 0; i < vertices.size(); ++i)
    mesh.vertices.col(static_cast<Eigen::Index>(i)) = vertices[i];
  mesh.faces.resize(3, static_cast<Eigen::Index>(faces.size()));
  for (std::size_t f = 0; f < faces.size(); ++f)
    mesh.faces.col(static_cast<Eigen::Index>(f)) = faces[f];
  return mesh;
}

void requireAtLeast(int value, int minimum, const char* what) {
  if (value < minimum) {
    throw std::invalid_argument(std::string(what) + " = " + std::to_string(value) +
                                ", expected at least " + std::to_string(minimum));
  }
}

}  // namespace

TriangleMesh boxMesh(const Eigen::Vector3d& size, int subdivisions) {
  requireAtLeast(subdivisions, 1, "boxMesh: subdivisions");
  const int n = subdivisions;
  std::map<std::array<int, 3>, int> index_of;  // lattice point -> vertex index
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> faces;
  auto vertex = [&](const std::array<int, 3>& p) {
    const auto found = index_of.find(p);
    if (found != index_of.end()) return found->second;
    const Eigen::Vector3d unit(p[0], p[1], p[2]);
    vertices.emplace_back((unit / n - Eigen::Vector3d::Constant(0.5)).cwiseProduct(size));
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
          if (high != 0) {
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
  return fromLists(vertices, faces);
}

TriangleMesh sphereMesh(double radius, int levels) {
  requireAtLeast(levels, 0, "sphereMesh: levels");
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> vertices = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                           {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                           {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Eigen::Vector3i> faces = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (Eigen::Vector3d& v : vertices)
    v.normalize();
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> midpoint;  // edge -> its new vertex
    auto middle = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto found = midpoint.find(key);
      if (found != midpoint.end()) return found->second;
      vertices.push_back((vertices[a] + vertices[b]).normalized());
      return midpoint[key] = static_cast<int>(vertices.size()) - 1;
    };
    std::vector<Eigen::Vector3i> finer;
    finer.reserve(4 * faces.size());
    for (const Eigen::Vector3i& f : faces) {
      const int ab = middle(f[0], f[1]), bc = middle(f[1], f[2]), ca = middle(f[2], f[0]);
      finer.emplace_back(f[0], ab, ca);
      finer.emplace_back(f[1], bc, ab);
      finer.emplace_back(f[2], ca, bc);
      finer.emplace_back(ab, bc, ca);
    }
    faces.swap(finer);
  }
  for (Eigen::Vector3d& v : vertices)
    v = radius * v;
  return fromLists(vertices, faces);
}

TriangleMesh cylinderMesh(double radius, double height, int segments) {
  requireAtLeast(segments, 3, "cylinderMesh: segments");
  TriangleMesh mesh;
  mesh.vertices.resize(3, 2 * segments + 2);
  for (int i = 0; i < segments; ++i) {
    const double angle = 2.0 * M_PI * i / segments;
    const double x = radius * std::cos(angle);
    const double y = radius * std::sin(angle);
    mesh.vertices.col(i) << x, y, 0.5 * height;
    mesh.vertices.col(segments + i) << x, y, -0.5 * height;
  }
  const int top = 2 * segments;
  const int bottom = top + 1;
  mesh.vertices.col(top) << 0.0, 0.0, 0.5 * height;
  mesh.vertices.col(bottom) << 0.0, 0.0, -0.5 * height;
  mesh.faces.resize(3, 4 * static_cast<Eigen::Index>(segments));
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    mesh.faces.col(4 * i + 0) << top, i, j;
    mesh.faces.col(4 * i + 1) << bottom, segments + j, segments + i;
    mesh.faces.col(4 * i + 2) << i, segments + i, segments + j;
    mesh.faces.col(4 * i + 3) << i, segments + j, j;
  }
  return mesh;
}

}  // namespace tactex::geometry
