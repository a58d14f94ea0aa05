// A triangle mesh in plain Eigen arrays: the shape of a fixture, of a simulated object, or of
// the shape belief's mean surface. Geometry only; file formats live with the code that reads
// them.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace tactex::geometry {

struct TriangleMesh {
  Eigen::Matrix3Xd vertices;  // m
  Eigen::Matrix3Xi faces;     // vertex indices, counter-clockwise seen from outside

  [[nodiscard]] int vertexCount() const { return static_cast<int>(vertices.cols()); }
  [[nodiscard]] int faceCount() const { return static_cast<int>(faces.cols()); }

  [[nodiscard]] Eigen::AlignedBox3d bounds() const;
  // Signed volume (positive for an outward-oriented closed mesh) and its centroid.
  [[nodiscard]] double volume() const;
  [[nodiscard]] Eigen::Vector3d volumeCentroid() const;
  [[nodiscard]] TriangleMesh transformed(const Eigen::Isometry3d& pose) const;
};

// Topology of a mesh: counts that decide whether it bounds a solid.
struct MeshTopology {
  int boundary_edges = 0;        // edges used by one face
  int non_manifold_edges = 0;    // edges used by three or more faces
  int inconsistent_edges = 0;    // edges two faces traverse in the same direction
  int euler_characteristic = 0;  // V - E + F; 2 per closed genus-0 component
  int degenerate_faces = 0;      // faces with a repeated vertex or zero area
  [[nodiscard]] bool closedOrientedManifold() const {
    return boundary_edges == 0 && non_manifold_edges == 0 && inconsistent_edges == 0 &&
           degenerate_faces == 0;
  }
};

[[nodiscard]] MeshTopology analyzeTopology(const TriangleMesh& mesh);

// Throws std::invalid_argument, naming `what`, the face and the index, when a face refers to a
// vertex the mesh does not have.
void requireValidIndices(const TriangleMesh& mesh, const std::string& what);

// Throws std::invalid_argument, naming `what` (a file name, say) and the first defect found,
// unless the mesh is a closed, consistently oriented 2-manifold with positive volume.
void requireClosedManifold(const TriangleMesh& mesh, const std::string& what);

// requireClosedManifold, then the mesh shifted so that the origin is its volume centroid (the
// frame a rigid body's mesh is given in).
[[nodiscard]] TriangleMesh centredSolid(TriangleMesh mesh, const std::string& what);

}  // namespace tactex::geometry
