#include "tactex/geometry/triangle_mesh.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "tactex/geometry/mesh_primitives.hpp"

namespace tactex::geometry {
namespace {

// An axis-aligned box [0, sx] x [0, sy] x [0, sz], 12 outward-oriented triangles.
TriangleMesh box(double sx, double sy, double sz) {
  const Eigen::Vector3d size(sx, sy, sz);
  return boxMesh(size).transformed(Eigen::Isometry3d(Eigen::Translation3d(0.5 * size)));
}

TEST(TriangleMesh, BoxVolumeCentroidAndBounds) {
  const TriangleMesh mesh = box(0.02, 0.03, 0.04);
  EXPECT_NEAR(mesh.volume(), 0.02 * 0.03 * 0.04, 1e-15);
  EXPECT_TRUE(mesh.volumeCentroid().isApprox(Eigen::Vector3d(0.01, 0.015, 0.02), 1e-12));
  const Eigen::AlignedBox3d bounds = mesh.bounds();
  EXPECT_TRUE(bounds.min().isZero());
  EXPECT_TRUE(bounds.max().isApprox(Eigen::Vector3d(0.02, 0.03, 0.04)));
}

TEST(TriangleMesh, BoxIsClosedGenusZero) {
  const MeshTopology topology = analyzeTopology(box(1, 2, 3));
  EXPECT_EQ(topology.boundary_edges, 0);
  EXPECT_EQ(topology.non_manifold_edges, 0);
  EXPECT_EQ(topology.inconsistent_edges, 0);
  EXPECT_EQ(topology.degenerate_faces, 0);
  EXPECT_EQ(topology.euler_characteristic, 2);
  EXPECT_TRUE(topology.closedOrientedManifold());
  EXPECT_NO_THROW(requireClosedManifold(box(1, 2, 3), "box"));
}

TEST(TriangleMesh, TransformMovesCentroidAndKeepsVolume) {
  const TriangleMesh mesh = box(0.02, 0.03, 0.04);
  Eigen::Isometry3d pose = Eigen::Translation3d(0.1, -0.2, 0.3) *
                           Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  const TriangleMesh moved = mesh.transformed(pose);
  EXPECT_NEAR(moved.volume(), mesh.volume(), 1e-15);
  EXPECT_TRUE(moved.volumeCentroid().isApprox(pose * mesh.volumeCentroid(), 1e-12));
}

TEST(TriangleMesh, OpenMeshHasBoundaryEdgesAndIsRejected) {
  TriangleMesh mesh = box(1, 1, 1);
  mesh.faces.conservativeResize(3, 11);  // drop one triangle: a hole with 3 boundary edges
  const MeshTopology topology = analyzeTopology(mesh);
  EXPECT_EQ(topology.boundary_edges, 3);
  EXPECT_EQ(topology.euler_characteristic, 1);
  EXPECT_FALSE(topology.closedOrientedManifold());
  try {
    requireClosedManifold(mesh, "open.stl");
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("open.stl"), std::string::npos) << message;
    EXPECT_NE(message.find("boundary"), std::string::npos) << message;
  }
}

TEST(TriangleMesh, FlippedFaceIsInconsistent) {
  TriangleMesh mesh = box(1, 1, 1);
  std::swap(mesh.faces(1, 4), mesh.faces(2, 4));
  const MeshTopology topology = analyzeTopology(mesh);
  EXPECT_EQ(topology.boundary_edges, 0);
  EXPECT_EQ(topology.inconsistent_edges, 3);
  EXPECT_THROW(requireClosedManifold(mesh, "flipped"), std::invalid_argument);
}

TEST(TriangleMesh, InwardOrientedMeshIsRejected) {
  TriangleMesh mesh = box(1, 1, 1);
  mesh.faces.row(1).swap(mesh.faces.row(2));
  EXPECT_TRUE(analyzeTopology(mesh).closedOrientedManifold());
  EXPECT_NEAR(mesh.volume(), -1.0, 1e-12);
  try {
    requireClosedManifold(mesh, "inward");
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("volume"), std::string::npos) << error.what();
  }
}

TEST(TriangleMesh, ThirdFaceOnAnEdgeIsNonManifold) {
  TriangleMesh mesh = box(1, 1, 1);
  // A fin: one extra vertex and a triangle on the box edge (0, 1).
  mesh.vertices.conservativeResize(3, 9);
  mesh.vertices.col(8) << 0.5, -1.0, -1.0;
  mesh.faces.conservativeResize(3, 13);
  mesh.faces.col(12) << 0, 1, 8;
  const MeshTopology topology = analyzeTopology(mesh);
  EXPECT_EQ(topology.non_manifold_edges, 1);
  EXPECT_EQ(topology.boundary_edges, 2);
  try {
    requireClosedManifold(mesh, "fin.obj");
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("fin.obj"), std::string::npos);
  }
}

TEST(TriangleMesh, TwoDisjointBoxesHaveEulerCharacteristicFour) {
  const TriangleMesh a = box(1, 1, 1);
  const TriangleMesh b = a.transformed(Eigen::Isometry3d(Eigen::Translation3d(5, 0, 0)));
  TriangleMesh both;
  both.vertices.resize(3, 16);
  both.vertices << a.vertices, b.vertices;
  both.faces.resize(3, 24);
  both.faces << a.faces, (b.faces.array() + 8).matrix();
  EXPECT_EQ(analyzeTopology(both).euler_characteristic, 4);
}

TEST(TriangleMesh, DegenerateFaceAndBadIndexAreReported) {
  TriangleMesh mesh = box(1, 1, 1);
  mesh.faces(2, 0) = mesh.faces(0, 0);
  EXPECT_GE(analyzeTopology(mesh).degenerate_faces, 1);
  mesh.faces(2, 0) = 42;
  try {
    (void)analyzeTopology(mesh);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("42"), std::string::npos) << error.what();
  }
}

TEST(TriangleMesh, CentredSolidMovesTheOriginToTheVolumeCentroid) {
  const TriangleMesh centred = centredSolid(box(0.02, 0.03, 0.04), "box");
  EXPECT_LT(centred.volumeCentroid().norm(), 1e-15);
  EXPECT_TRUE(centred.bounds().max().isApprox(Eigen::Vector3d(0.01, 0.015, 0.02), 1e-12));
  TriangleMesh open = box(1, 1, 1);
  open.faces.conservativeResize(3, 11);
  try {
    (void)centredSolid(open, "open.obj");
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("open.obj"), std::string::npos) << error.what();
  }
}

TEST(TriangleMesh, IndicesOutsideTheVerticesAreNamed) {
  TriangleMesh mesh = box(1, 1, 1);
  EXPECT_NO_THROW(requireValidIndices(mesh, "box"));
  mesh.faces(1, 3) = -1;
  try {
    requireValidIndices(mesh, "fixture");
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("fixture: face 3"), std::string::npos) << message;
    EXPECT_NE(message.find("-1"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace tactex::geometry
