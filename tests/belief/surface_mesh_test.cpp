// The belief's surface meshes: the mean and the k-sigma shells around it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "belief/belief_test_support.hpp"
#include "tactex/estimation/belief/direction_grid.hpp"
#include "tactex/estimation/belief/shape_belief.hpp"

namespace tactex::estimation {
namespace {

ShapeBelief scannedSphere(std::mt19937_64& rng) {
  const Eigen::Matrix3Xd cloud =
      testing::sphereBands(Eigen::Vector3d(0.001, 0.002, -0.001), 0.02, 200, 0.003, 0.0005, rng);
  ShapeBelief belief;
  belief.fit(cloud, rng);
  return belief;
}

TEST(BeliefSurfaceMesh, VerticesLieKStandardDeviationsOutsideTheMean) {
  std::mt19937_64 rng(3);
  const ShapeBelief belief = scannedSphere(rng);
  const DirectionGrid grid = DirectionGrid::latLong(24, 12);
  Eigen::VectorXd mean, variance;
  belief.predict(grid.directions(), mean, variance);
  const geometry::TriangleMesh shell = belief.surfaceMesh(grid, 2.0);
  const geometry::TriangleMesh mean_mesh = belief.meanMesh(grid);
  ASSERT_EQ(shell.vertexCount(), grid.size());
  EXPECT_EQ(shell.faces, grid.triangles());
  for (int i = 0; i < grid.size(); ++i) {
    const double expected = mean(i) + 2.0 * std::sqrt(variance(i));
    EXPECT_NEAR((shell.vertices.col(i) - belief.centre()).norm(), expected, 1e-12) << i;
    EXPECT_NEAR((mean_mesh.vertices.col(i) - belief.centre()).norm(), mean(i), 1e-12) << i;
    EXPECT_GE((shell.vertices.col(i) - belief.centre()).dot(grid.directions().col(i)), 0.0);
  }
}

TEST(BeliefSurfaceMesh, AShellFarInsideCollapsesToTheCentreAndNanIsRefused) {
  std::mt19937_64 rng(4);
  const ShapeBelief belief = scannedSphere(rng);
  const DirectionGrid grid = DirectionGrid::latLong(12, 6);
  const geometry::TriangleMesh collapsed = belief.surfaceMesh(grid, -1e6);
  EXPECT_LT((collapsed.vertices.colwise() - belief.centre()).colwise().norm().maxCoeff(), 1e-15);
  EXPECT_THROW((void)belief.surfaceMesh(grid, std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
}

}  // namespace
}  // namespace tactex::estimation
