// The zero level set of a sampled signed distance and its decimation.
#include "tactex/geometry/implicit_surface.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tactex::geometry {
namespace {

// A ball of `radius` about the origin sampled with two cells of margin around it.
SampledField sampledBall(double radius, double spacing) {
  SampledField field;
  field.spacing = spacing;
  const int half = static_cast<int>(std::ceil(radius / spacing)) + 2;
  field.origin = Eigen::Vector3d::Constant(-half * spacing);
  field.dimensions = Eigen::Vector3i::Constant(2 * half + 1);
  for (int k = 0; k < field.dimensions.z(); ++k) {
    for (int j = 0; j < field.dimensions.y(); ++j) {
      for (int i = 0; i < field.dimensions.x(); ++i) {
        field.values.push_back(static_cast<float>(field.samplePosition(i, j, k).norm() - radius));
      }
    }
  }
  return field;
}

TEST(ImplicitSurface, ZeroLevelOfABallIsAClosedSphereOfItsVolume) {
  const double radius = 0.02;
  const double spacing = 0.001;
  const TriangleMesh sphere = orientOutwards(contourZeroLevel(sampledBall(radius, spacing)));
  const MeshTopology topology = analyzeTopology(sphere);
  EXPECT_TRUE(topology.closedOrientedManifold());
  EXPECT_EQ(topology.euler_characteristic, 2);
  // Vertices interpolate the distance linearly along grid edges: the chord error of a sphere
  // of radius R over an edge h is at most h^2 / (8 R).
  const double chord = spacing * spacing / (8.0 * radius);
  const Eigen::RowVectorXd distance = sphere.vertices.colwise().norm();
  const auto [nearest, farthest] = std::minmax_element(distance.begin(), distance.end());
  EXPECT_NEAR(*nearest, radius, chord + 1e-7);
  EXPECT_NEAR(*farthest, radius, chord + 1e-7);
  // Each face lies in one grid cell, within a cap of chord sqrt(3) h of the sphere, so at most
  // 3 h^2 / (8 R) (plus the vertex error) inside it; a shell of that depth holds
  // 3 depth / R of the ball's volume.
  const double depth = 3.0 * spacing * spacing / (8.0 * radius) + chord;
  const double ball = 4.0 / 3.0 * M_PI * radius * radius * radius;
  EXPECT_LT(sphere.volume(), ball);
  EXPECT_NEAR(sphere.volume(), ball, 3.0 * depth / radius * ball);
}

TEST(ImplicitSurface, DecimationReachesTheTargetAndKeepsTheShape) {
  const double radius = 0.02;
  const TriangleMesh dense = orientOutwards(contourZeroLevel(sampledBall(radius, 0.001)));
  const TriangleMesh coarse = orientOutwards(decimate(dense, 800));
  EXPECT_LT(coarse.faceCount(), dense.faceCount());
  EXPECT_NEAR(coarse.faceCount(), 800, 0.1 * 800);
  EXPECT_TRUE(analyzeTopology(coarse).closedOrientedManifold());
  // Volume preservation keeps the enclosed volume; the surface stays within a grid cell.
  EXPECT_NEAR(coarse.volume(), dense.volume(), 0.01 * dense.volume());
  const Eigen::RowVectorXd distance = coarse.vertices.colwise().norm();
  const auto [nearest, farthest] = std::minmax_element(distance.begin(), distance.end());
  EXPECT_NEAR(*nearest, radius, 0.001);
  EXPECT_NEAR(*farthest, radius, 0.001);
}

TEST(ImplicitSurface, FieldWithoutAZeroCrossingHasNoSurface) {
  SampledField field = sampledBall(0.02, 0.002);
  for (float& value : field.values)
    value = 1.0F;
  EXPECT_EQ(contourZeroLevel(field).faceCount(), 0);
  field.values.pop_back();
  EXPECT_THROW((void)contourZeroLevel(field), std::invalid_argument);
}

TEST(ImplicitSurface, OrientOutwardsReversesAnInsideOutMesh) {
  TriangleMesh sphere = orientOutwards(contourZeroLevel(sampledBall(0.01, 0.001)));
  const double volume = sphere.volume();
  sphere.faces.row(1).swap(sphere.faces.row(2));
  EXPECT_LT(sphere.volume(), 0.0);
  EXPECT_NEAR(orientOutwards(sphere).volume(), volume, 1e-15);
}

}  // namespace
}  // namespace tactex::geometry
