// Triangle mesh files: STL (ASCII or binary), OBJ and PLY read through VTK; binary STL and
// ASCII PLY written. Coordinates are stored as they are (no unit conversion on writing).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "tactex/geometry/triangle_mesh.hpp"

namespace tactex::geometry {

// Reads an STL, OBJ or PLY file, chosen by the extension (any case). Polygons are triangulated
// and coincident vertices merged, so a per-face STL comes back as an indexed mesh.
// `unit_scale` multiplies every coordinate (0.001 for a file in millimetres). Throws
// std::invalid_argument naming the file when it is missing, empty, unreadable, of an unknown
// type or holds no triangles. The mesh is not checked for closure here.
[[nodiscard]] TriangleMesh readMesh(const std::string& path, double unit_scale = 1.0);

// readMesh, then centredSolid (a closed manifold, the error naming the file, with its origin at
// the volume centroid).
[[nodiscard]] TriangleMesh loadObjectMesh(const std::string& path, double unit_scale = 1.0);

// Binary STL. Throws std::invalid_argument naming the file when it cannot be written.
void writeStl(const std::string& path, const TriangleMesh& mesh);

// A named scalar per vertex, written as a `property double NAME` of the PLY vertex element.
struct VertexProperty {
  std::string name;
  Eigen::VectorXd values;  // one per vertex
};

// ASCII PLY with full double precision: vertices x y z, then each property in order; faces
// (vertex_indices) when `faces` has any. Throws std::invalid_argument naming the file when it
// cannot be written, and naming the property when its count differs from the vertex count.
void writePly(const std::string& path, const Eigen::Matrix3Xd& vertices,
              const Eigen::Matrix3Xi& faces = Eigen::Matrix3Xi(),
              const std::vector<VertexProperty>& properties = {});

}  // namespace tactex::geometry
