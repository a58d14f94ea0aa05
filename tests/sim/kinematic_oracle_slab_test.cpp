// ORACLE slab sensing (the paper's idealised input): the explored slab follows the true grasp,
// and its samples lie on the true surface, inside the slab, uniform by area.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "sim/kinematic_test_meshes.hpp"
#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/sim/kinematic_world.hpp"
#include "tactex/sim/oracle_slab_sensing.hpp"

namespace tactex::sim {
namespace {

TEST(KinematicOracleSlabTest, OracleSamplesLieOnTheTrueSurfaceInsideTheExploredSlab) {
  WorldConfig config;
  config.encoder_noise_sigma = 0.0;
  const double radius = 0.024;  // wider than the 40 mm slab, so the slab cuts it
  const geometry::TriangleMesh sphere = geometry::sphereMesh(radius, 4);
  KinematicWorld world(config, sphere, Eigen::Quaterniond::Identity());
  const robot::JointVector& joints = world.grasper().latest().joints;
  const OracleSlab slab = oracleExploredSlab(world.oracle(), config.gripper, joints);
  // Unturned object, level rollers: the slab is |y| <= 20 mm of the object frame.
  EXPECT_NEAR(std::abs(slab.normal.y()), 1.0, 1e-9);
  EXPECT_NEAR(slab.centre, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(slab.half_width, 0.5 * config.gripper.sensor.axial_length);

  std::mt19937_64 rng(4);
  const int count = 4000;
  const Eigen::Matrix3Xd points = oracleSlabSurfacePoints(world.oracle(), slab, count, rng);
  const double inscribed = test::inscribedRadius(sphere);
  int inner_band = 0;
  for (int i = 0; i < count; ++i) {
    const double along = slab.normal.dot(points.col(i)) - slab.centre;
    ASSERT_LE(std::abs(along), slab.half_width + 1e-12);
    ASSERT_GE(points.col(i).norm(), inscribed - 1e-12);
    ASSERT_LE(points.col(i).norm(), radius + 1e-12);
    inner_band += std::abs(along) <= 0.5 * slab.half_width;
  }
  // Archimedes: a sphere's zone area is proportional to its height, so the inner half of the
  // slab holds half of the slab's area. Binomial spread: sqrt(n / 4).
  EXPECT_NEAR(inner_band, count / 2, 4.0 * std::sqrt(count / 4.0));

  // Re-grasped turned 90 degrees about the grasp axis: the slab is now across object z.
  world.setObjectInHand(Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX())));
  const OracleSlab turned = oracleExploredSlab(world.oracle(), config.gripper, joints);
  EXPECT_NEAR(std::abs(turned.normal.z()), 1.0, 1e-9);
}

TEST(KinematicOracleSlabTest, RejectsBadRequests) {
  WorldConfig config;
  KinematicWorld world(config, geometry::sphereMesh(0.015, 2), Eigen::Quaterniond::Identity());
  std::mt19937_64 rng(1);
  OracleSlab slab;
  slab.half_width = 0.01;
  EXPECT_THROW((void)oracleSlabSurfacePoints(world.oracle(), slab, 0, rng), std::invalid_argument);
  slab.centre = 1.0;  // a metre away from the object
  EXPECT_THROW((void)oracleSlabSurfacePoints(world.oracle(), slab, 10, rng), std::invalid_argument);
  slab.centre = 0.0;
  slab.normal = Eigen::Vector3d(1, 1, 0);  // not unit
  EXPECT_THROW((void)oracleSlabSurfacePoints(world.oracle(), slab, 10, rng), std::invalid_argument);
}

}  // namespace
}  // namespace tactex::sim
