// The candidate orientations: coverage of SO(3), mirror twins, and the documented angles.
#include "tactex/estimation/scoring/orientation_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tactex/geometry/so3.hpp"

namespace tactex::estimation {
namespace {

// Largest distance from a random rotation to the nearest grid orientation.
double coverageRadius(const OrientationGrid& grid, int probes, std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  double worst = 0.0;
  for (int p = 0; p < probes; ++p) {
    const Eigen::Matrix3d r = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng))
                                  .normalized()
                                  .toRotationMatrix();
    double nearest = M_PI;
    for (int o = 0; o < grid.size(); ++o)
      nearest = std::min(nearest, geometry::angularDistance(r, grid.rotation(o)));
    worst = std::max(worst, nearest);
  }
  return worst;
}

void expectTwinsAndRotations(const OrientationGrid& grid) {
  const Eigen::Matrix3d flip = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (int t = 0; t < grid.tiltCount(); ++t) {
    const Eigen::Matrix3d& m = grid.tilt(t);
    EXPECT_LT((m.transpose() * m - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_NEAR(m.determinant(), 1.0, 1e-12);
    const int twin = grid.mirrorTilt(t);
    ASSERT_GE(twin, 0) << "tilt " << t << " has no upside-down twin";
    EXPECT_EQ(grid.mirrorTilt(twin), t);
    EXPECT_LT((grid.tilt(twin) - flip * m).norm(), 1e-9);
  }
}

TEST(OrientationGrid, DefaultTiltGridIsNineByFiveDegrees) {
  const OrientationGrid grid = OrientationGrid::tiltGrid();
  EXPECT_EQ(grid.axialCount(), 72);
  // Rings every 9 degrees with about 40 sin(polar) azimuths each: about 4 pi / (9 deg)^2.
  EXPECT_NEAR(grid.tiltCount(), 4.0 * M_PI / std::pow(9.0 * M_PI / 180.0, 2), 20.0);
  EXPECT_TRUE(grid.tilt(0).isIdentity(1e-15));
  expectTwinsAndRotations(grid);
  // Neighbouring tilt directions are 9 degrees apart, axial steps 5 degrees: any rotation is
  // within about one tilt step.
  std::mt19937_64 rng(3);
  EXPECT_LT(coverageRadius(grid, 200, rng), 9.0 * M_PI / 180.0);
}

TEST(OrientationGrid, NearUniformGridCoversSo3AtItsResolution) {
  const OrientationGrid grid = OrientationGrid::nearUniform(20.0, 20.0);
  expectTwinsAndRotations(grid);
  std::mt19937_64 rng(4);
  const double covered = coverageRadius(grid, 300, rng);
  EXPECT_LT(covered, 20.0 * M_PI / 180.0);
  EXPECT_GT(covered, 5.0 * M_PI / 180.0);  // not absurdly dense either
}

TEST(OrientationGrid, AnglesNameTheRotation) {
  const OrientationGrid grid = OrientationGrid::tiltGrid(30.0, 45.0);
  for (int o = 0; o < grid.size(); ++o) {
    const OrientationAngles a = grid.angles(o);
    const Eigen::Matrix3d r = grid.rotation(o);
    const Eigen::Vector3d axis(std::sin(a.tilt_polar) * std::cos(a.tilt_azimuth),
                               std::sin(a.tilt_polar) * std::sin(a.tilt_azimuth),
                               std::cos(a.tilt_polar));
    // The named object direction is carried onto the insertion axis.
    EXPECT_LT((r * axis - Eigen::Vector3d::UnitZ()).norm(), 1e-9) << o;
    EXPECT_NEAR(a.axial, grid.axialAngle(grid.axialOf(o)), 1e-15);
    EXPECT_LT((grid.quaternion(o).toRotationMatrix() - r).norm(), 1e-12);
    // Axial steps turn about world z only.
    if (grid.axialOf(o) > 0) {
      const Eigen::Matrix3d first = grid.rotation(grid.index(grid.tiltOf(o), 0));
      const Eigen::Matrix3d turn = r * first.transpose();
      EXPECT_LT((turn.col(2) - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
    }
  }
  EXPECT_THROW((void)grid.rotation(grid.size()), std::out_of_range);
  EXPECT_THROW((void)grid.rotation(-1), std::out_of_range);
}

TEST(OrientationGrid, TiltForAxisBringsTheAxisUp) {
  std::mt19937_64 rng(8);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector3d u = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    EXPECT_LT((tiltForAxis(u) * u - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  }
  EXPECT_LT((tiltForAxis(-Eigen::Vector3d::UnitZ()) * -Eigen::Vector3d::UnitZ() -
             Eigen::Vector3d::UnitZ())
                .norm(),
            1e-12);
  EXPECT_THROW((void)tiltForAxis(Eigen::Vector3d::Zero()), std::invalid_argument);
}

}  // namespace
}  // namespace tactex::estimation
