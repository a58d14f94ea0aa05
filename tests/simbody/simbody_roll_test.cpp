// Rolling: with slip off, a full revolution of both rollers turns the object by what no-slip
// rolling kinematics predicts (GripperModel::objectAngularVelocity with the true contact
// half-separation), about the roller axis and in its sign.
#include <gtest/gtest.h>

#include <cstdio>

#include "simbody/simbody_test_support.hpp"
#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/sim/simbody_world.hpp"

namespace tactex::sim {
namespace {

using testing::kDegPerRad;

constexpr double kPi = 3.141592653589793;

// One revolution of both rollers at the same rate in world terms (the way that turns the
// object rather than pushing it out).
testing::TurnRecord rollOneRevolution(const geometry::TriangleMesh& mesh) {
  WorldConfig config;
  config.encoder_noise_sigma = 0.0;
  SimbodyWorld world(config, mesh, Eigen::Quaterniond::Identity());
  robot::JointRates rates;
  rates.roll = {kPi, kPi};
  const testing::TurnRecord record =
      testing::holdRates(world.grasper(), world.oracle(), rates, 2.0, 0.01, true);
  EXPECT_NEAR(world.grasper().latest().joints[robot::kLeftRoll], 2.0 * kPi, 1e-6);
  return record;
}

void expectTurnMatchesKinematics(const testing::TurnRecord& turn, const char* name) {
  std::printf(
      "%s: turned %.2f deg about the roller axis, kinematics predicts %.2f deg "
      "(off-axis %.2f, %.2f deg)\n",
      name, turn.actual.y() * kDegPerRad, turn.predicted.y() * kDegPerRad,
      turn.actual.x() * kDegPerRad, turn.actual.z() * kDegPerRad);
  // A revolution of 20 mm rollers on a 20-28 mm half-width turns the object by 0.7-1 turn.
  EXPECT_GT(std::abs(turn.predicted.y()) * kDegPerRad, 250.0);
  EXPECT_NEAR(turn.actual.y() * kDegPerRad, turn.predicted.y() * kDegPerRad, 5.0);
  EXPECT_LT(std::abs(turn.actual.x()) * kDegPerRad, 5.0);
  EXPECT_LT(std::abs(turn.actual.z()) * kDegPerRad, 5.0);
}

TEST(SimbodyRoll, SphereTurnsAsRollingKinematicsPredicts) {
  expectTurnMatchesKinematics(rollOneRevolution(geometry::sphereMesh(0.02, 4)), "sphere");
}

TEST(SimbodyRoll, BoxTurnsAsRollingKinematicsPredicts) {
  expectTurnMatchesKinematics(rollOneRevolution(geometry::boxMesh({0.04, 0.04, 0.04}, 16)), "box");
}

}  // namespace
}  // namespace tactex::sim
