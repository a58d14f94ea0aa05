// The primitive solids against their closed-form volumes, centroids and counts.
#include "tactex/geometry/mesh_primitives.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tactex::geometry {
namespace {

void expectClosedGenusZero(const TriangleMesh& mesh) {
  const MeshTopology topology = analyzeTopology(mesh);
  EXPECT_TRUE(topology.closedOrientedManifold());
  EXPECT_EQ(topology.euler_characteristic, 2);
  EXPECT_NO_THROW(requireClosedManifold(mesh, "primitive"));
}

TEST(MeshPrimitives, BoxHasTheVolumeOfItsExtentsAtEverySubdivision) {
  const Eigen::Vector3d size(0.02, 0.03, 0.05);
  for (int n : {1, 2, 5}) {
    const TriangleMesh box = boxMesh(size, n);
    EXPECT_EQ(box.vertexCount(), 6 * n * n + 2) << n;
    EXPECT_EQ(box.faceCount(), 12 * n * n) << n;
    EXPECT_NEAR(box.volume(), size.prod(), 1e-15) << n;
    EXPECT_LT(box.volumeCentroid().norm(), 1e-15) << n;
    EXPECT_TRUE(box.bounds().max().isApprox(0.5 * size, 1e-15)) << n;
    expectClosedGenusZero(box);
  }
}

TEST(MeshPrimitives, IcosahedronHasItsClosedFormVolume) {
  const double radius = 0.02;
  const TriangleMesh icosahedron = sphereMesh(radius, 0);
  EXPECT_EQ(icosahedron.vertexCount(), 12);
  EXPECT_EQ(icosahedron.faceCount(), 20);
  // Edge of the icosahedron inscribed in a sphere of radius R: R / sin(2 pi / 5).
  const double edge = radius / std::sin(2.0 * M_PI / 5.0);
  const double volume = 5.0 / 12.0 * (3.0 + std::sqrt(5.0)) * edge * edge * edge;
  EXPECT_NEAR(icosahedron.volume(), volume, 1e-12 * volume);
  EXPECT_LT(icosahedron.volumeCentroid().norm(), 1e-15);
  expectClosedGenusZero(icosahedron);
}

TEST(MeshPrimitives, IcosphereVerticesLieOnTheSphereAndItsVolumeApproachesTheBall) {
  const double radius = 0.03;
  const double ball = 4.0 / 3.0 * M_PI * radius * radius * radius;
  double previous = 0.0;
  for (int levels = 1; levels <= 3; ++levels) {
    const TriangleMesh sphere = sphereMesh(radius, levels);
    const int faces = 20 * (1 << (2 * levels));
    EXPECT_EQ(sphere.faceCount(), faces);
    EXPECT_EQ(sphere.vertexCount(), faces / 2 + 2);
    const Eigen::RowVectorXd distance = sphere.vertices.colwise().norm();
    const auto [nearest, farthest] = std::minmax_element(distance.begin(), distance.end());
    EXPECT_NEAR(*nearest, radius, 1e-15);
    EXPECT_NEAR(*farthest, radius, 1e-15);
    // Inscribed in the ball, and closer to it with every level.
    EXPECT_LT(sphere.volume(), ball);
    EXPECT_GT(sphere.volume(), previous);
    previous = sphere.volume();
    EXPECT_LT(sphere.volumeCentroid().norm(), 1e-15);
    expectClosedGenusZero(sphere);
  }
}

TEST(MeshPrimitives, CylinderHasTheVolumeOfItsInscribedPrism) {
  const double radius = 0.01;
  const double height = 0.04;
  for (int segments : {3, 8, 48}) {
    const TriangleMesh cylinder = cylinderMesh(radius, height, segments);
    EXPECT_EQ(cylinder.vertexCount(), 2 * segments + 2);
    EXPECT_EQ(cylinder.faceCount(), 4 * segments);
    // A regular n-gon of circumradius R has area (n / 2) R^2 sin(2 pi / n).
    const double prism =
        0.5 * segments * radius * radius * std::sin(2.0 * M_PI / segments) * height;
    EXPECT_NEAR(cylinder.volume(), prism, 1e-12 * prism) << segments;
    EXPECT_LT(cylinder.volumeCentroid().norm(), 1e-15) << segments;
    EXPECT_NEAR(cylinder.bounds().max().z(), 0.5 * height, 1e-15);
    expectClosedGenusZero(cylinder);
  }
}

TEST(MeshPrimitives, BoxMeshIsClosedAndOutward) {
  const TriangleMesh box = boxMesh(Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(analyzeTopology(box).closedOrientedManifold());
  EXPECT_NEAR(box.volume(), 6.0, 1e-12);
  EXPECT_NEAR(boxMesh(Eigen::Vector3d(1, 2, 3))
                  .transformed(Eigen::Isometry3d(Eigen::Translation3d(1, 0, 0)))
                  .volumeCentroid()
                  .x(),
              1.0, 1e-12);
}

TEST(MeshPrimitives, RejectsTooFewSubdivisions) {
  EXPECT_THROW((void)boxMesh(Eigen::Vector3d::Ones(), 0), std::invalid_argument);
  EXPECT_THROW((void)sphereMesh(1.0, -1), std::invalid_argument);
  EXPECT_THROW((void)cylinderMesh(1.0, 1.0, 2), std::invalid_argument);
}

}  // namespace
}  // namespace tactex::geometry
