// occupiedVoxelCount must count exactly the cells voxelDownsample (PCL's VoxelGrid) keeps: the
// rotation-centre search compares these counts between candidates, so one cell more or less
// can move the centre it picks.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <utility>

#include "tactex/estimation/reconstruction/cloud_merge.hpp"

namespace tactex::estimation {
namespace {

Eigen::Matrix3Xd uniformCloud(int count, double half_extent, const Eigen::Vector3d& offset,
                              std::mt19937_64& rng) {
  std::uniform_real_distribution<double> coordinate(-half_extent, half_extent);
  Eigen::Matrix3Xd points(3, count);
  for (int i = 0; i < count; ++i)
    points.col(i) = offset + Eigen::Vector3d(coordinate(rng), coordinate(rng), coordinate(rng));
  return points;
}

TEST(OccupiedVoxelCount, CountsTheCellsVoxelDownsampleKeeps) {
  std::mt19937_64 rng(11);
  for (const double leaf : {1e-3, 5e-4, 2.5e-3}) {
    for (const int count : {1, 7, 500, 20000}) {
      // Near the origin, far from it (float resolution), and spread wide enough for the sort.
      for (const auto& [half, offset] : {std::pair{0.03, Eigen::Vector3d(0.0, 0.0, 0.0)},
                                         std::pair{0.02, Eigen::Vector3d(0.7, -0.4, 1.3)},
                                         std::pair{0.25, Eigen::Vector3d(0.1, 0.0, 0.0)}}) {
        const Eigen::Matrix3Xd points = uniformCloud(count, half, offset, rng);
        EXPECT_EQ(occupiedVoxelCount(points, leaf), voxelDownsample(points, leaf).cols())
            << count << " points, half extent " << half << " m, leaf " << leaf << " m";
      }
    }
  }
}

// Points on cell boundaries are where a different rounding puts a point into the neighbouring
// cell. The cloud is symmetric about the origin with float coordinates, so its mean is exactly
// zero and the points PCL sees are exactly k * leaf in float, which float and double floors of
// x / leaf put on different sides (0.005f / 0.001 is below 5, 0.005f * (1 / 0.001f) rounds to 5).
TEST(OccupiedVoxelCount, AgreesOnCellBoundariesAndRepeatedPoints) {
  std::mt19937_64 rng(12);
  std::uniform_int_distribution<int> cell(-25, 25);
  for (const double leaf : {1e-3, 3e-3, 7e-4}) {
    Eigen::Matrix3Xd points(3, 4000);
    for (int i = 0; i < 1000; ++i) {
      for (int a = 0; a < 3; ++a)
        points(a, i) = static_cast<float>(cell(rng) * leaf);
    }
    points.middleCols(1000, 1000) = -points.leftCols(1000);
    points.rightCols(2000) = points.leftCols(2000);  // repeated points
    ASSERT_EQ(points.rowwise().mean(), Eigen::Vector3d::Zero());
    EXPECT_EQ(occupiedVoxelCount(points, leaf), voxelDownsample(points, leaf).cols()) << leaf;
  }
}

TEST(OccupiedVoxelCount, RefusesWhatVoxelDownsampleRefuses) {
  EXPECT_EQ(occupiedVoxelCount(Eigen::Matrix3Xd(3, 0), 1e-3), 0);
  const Eigen::Matrix3Xd one = Eigen::Vector3d(0.1, 0.2, 0.3);
  EXPECT_EQ(occupiedVoxelCount(one, 1e-3), 1);
  EXPECT_THROW((void)occupiedVoxelCount(one, 0.0), std::invalid_argument);
  Eigen::Matrix3Xd bad = one;
  bad(1, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)occupiedVoxelCount(bad, 1e-3), std::invalid_argument);
  Eigen::Matrix3Xd wide(3, 2);
  wide << 0.0, 1000.0, 0.0, 1000.0, 0.0, 1000.0;
  EXPECT_THROW((void)occupiedVoxelCount(wide, 1e-3), std::invalid_argument);
  EXPECT_THROW((void)voxelDownsample(wide, 1e-3), std::invalid_argument);
}

}  // namespace
}  // namespace tactex::estimation
