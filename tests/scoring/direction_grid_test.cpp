// The direction grids must be closed, consistently outward-oriented triangulations of the
// sphere: the scorer treats every sample as the star-shaped mesh over them.
#include "tactex/estimation/belief/direction_grid.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace tactex::estimation {
namespace {

// Each directed edge once and its reverse once means closed and consistently oriented.
void expectClosedOutwardSphere(const DirectionGrid& grid, double min_area_fraction) {
  const Eigen::Matrix3Xd& d = grid.directions();
  const Eigen::Matrix3Xi& t = grid.triangles();
  std::map<std::pair<int, int>, int> directed;
  double area = 0.0;
  for (int f = 0; f < t.cols(); ++f) {
    for (int e = 0; e < 3; ++e) {
      const int a = t(e, f);
      const int b = t((e + 1) % 3, f);
      ASSERT_NE(a, b) << "degenerate triangle " << f;
      ++directed[{a, b}];
    }
    const Eigen::Vector3d a = d.col(t(0, f));
    const Eigen::Vector3d b = d.col(t(1, f));
    const Eigen::Vector3d c = d.col(t(2, f));
    const Eigen::Vector3d normal = (b - a).cross(c - a);
    EXPECT_GT(normal.dot(a + b + c), 0.0) << "triangle " << f << " faces inward";
    area += 0.5 * normal.norm();
  }
  for (const auto& [edge, uses] : directed) {
    EXPECT_EQ(uses, 1) << "edge " << edge.first << "-" << edge.second;
    EXPECT_EQ(directed.count({edge.second, edge.first}), 1u)
        << "edge " << edge.first << "-" << edge.second << " has no opposite";
  }
  const int edges = static_cast<int>(directed.size()) / 2;
  EXPECT_EQ(grid.size() - edges + static_cast<int>(t.cols()), 2);  // Euler: genus 0
  // The inscribed polyhedron's area is below the sphere's and approaches it.
  EXPECT_LT(area, 4.0 * M_PI);
  EXPECT_GT(area, min_area_fraction * 4.0 * M_PI);
  for (int i = 0; i < d.cols(); ++i)
    EXPECT_NEAR(d.col(i).norm(), 1.0, 1e-12);
}

TEST(DirectionGrid, LatLongLayoutMatchesTheDocumentation) {
  const int azimuths = 8;
  const int rings = 5;
  const DirectionGrid grid = DirectionGrid::latLong(azimuths, rings);
  ASSERT_EQ(grid.size(), azimuths * rings + 2);
  for (int j = 0; j < rings; ++j) {
    const double phi = M_PI * (j + 1) / (rings + 1);
    for (int k = 0; k < azimuths; ++k) {
      const double theta = 2.0 * M_PI * (k + (j % 2 == 1 ? 0.5 : 0.0)) / azimuths;
      const Eigen::Vector3d expected(std::sin(phi) * std::cos(theta),
                                     std::sin(phi) * std::sin(theta), std::cos(phi));
      EXPECT_LT((grid.directions().col(j * azimuths + k) - expected).norm(), 1e-12);
    }
  }
  EXPECT_DOUBLE_EQ(grid.directions()(2, azimuths * rings), 1.0);
  EXPECT_DOUBLE_EQ(grid.directions()(2, azimuths * rings + 1), -1.0);
  EXPECT_EQ(grid.triangles().cols(), 2 * azimuths * rings);
}

TEST(DirectionGrid, LatLongIsAClosedOutwardTriangulation) {
  expectClosedOutwardSphere(DirectionGrid::latLong(8, 5), 0.85);
  expectClosedOutwardSphere(DirectionGrid::latLong(64, 32), 0.99);
  expectClosedOutwardSphere(DirectionGrid::latLong(5, 2), 0.6);
}

TEST(DirectionGrid, RejectsTooCoarseGrids) {
  EXPECT_THROW(DirectionGrid::latLong(3, 5), std::invalid_argument);
  EXPECT_THROW(DirectionGrid::latLong(8, 1), std::invalid_argument);
}

}  // namespace
}  // namespace tactex::estimation
