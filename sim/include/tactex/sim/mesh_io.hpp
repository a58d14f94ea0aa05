// Reading and writing triangle meshes (STL, OBJ, PLY) through VTK's readers and writers, so a
// user can hand in their own object and the generator's objects can be looked at elsewhere.
#pragma once

#include <string>

#include "tactex/geometry/triangle_mesh.hpp"

namespace tactex::sim {

// Reads an STL (ASCII or binary), OBJ or PLY file, chosen by the extension (any case). Polygons
// are triangulated and coincident vertices merged, so a per-face STL comes back as an indexed
// mesh. `unit_scale` multiplies every coordinate (0.001 for a file in millimetres). Throws
// std::invalid_argument naming the file when it is missing, unreadable, of an unknown type or
// holds no triangles. The mesh is not checked for closure here.
[[nodiscard]] geometry::TriangleMesh readMesh(const std::string& path, double unit_scale = 1.0);

// readMesh, then requireClosedManifold (the error names the file), then shifted so that the
// origin is the volume centroid, as every simulated object's own frame is.
[[nodiscard]] geometry::TriangleMesh loadObjectMesh(const std::string& path,
                                                    double unit_scale = 1.0);

// Binary STL / binary PLY. Throw std::invalid_argument naming the file when it cannot be written.
void writeStl(const std::string& path, const geometry::TriangleMesh& mesh);
void writePly(const std::string& path, const geometry::TriangleMesh& mesh);

}  // namespace tactex::sim
