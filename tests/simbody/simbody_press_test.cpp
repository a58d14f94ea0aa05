// Extrinsic dexterity: pitching the rollers drags a free object along (torsional friction at
// the roller contacts), but barely turns it while it is pressed on the support surface, whose
// friction holds it and whose press uses up the rollers' friction.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "simbody/simbody_test_support.hpp"
#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/sim/simbody_world.hpp"

namespace tactex::sim {
namespace {

using testing::kDegPerRad;

constexpr double kPitchRate = 0.5;  // rad/s on both rollers
constexpr double kPitchTime = 1.0;  // s: 28.6 degrees of pitch
// While pitching, the hand keeps pressing down at this speed, so the object slides up between
// the rollers and their friction points along the press instead of twisting the object.
// Measured: 2 mm/s leaves 5 degrees of turn, 3 mm/s 3.3, 4 mm/s 1.1, 5 mm/s none.
constexpr double kPressSpeed = 0.005;  // m/s

double lowestPoint(const Oracle& oracle) {
  return (oracle.objectPose() * oracle.objectMesh().vertices).row(2).minCoeff();
}

// Lowers the hand until the object touches the table, presses `press` further, and keeps
// pressing at `creep_speed`: the regularized friction of the grasp lets a press at rest relax
// to the object's weight, so the press is held the way a force-controlled arm would hold it.
void pressOnTable(SimbodyWorld& world, double table_height, double press, double creep_speed) {
  robot::RollerGrasper& grasper = world.grasper();
  constexpr double kSpeed = 0.03;  // m/s
  grasper.commandFlangeTwist({0, 0, -kSpeed}, Eigen::Vector3d::Zero());
  while (lowestPoint(world.oracle()) > table_height)
    grasper.step(0.002);
  grasper.step(press / kSpeed);
  grasper.commandFlangeTwist({0, 0, -creep_speed}, Eigen::Vector3d::Zero());
}

double pitchTurn(SimbodyWorld& world) {
  robot::JointRates rates;
  rates.pitch = {kPitchRate, kPitchRate};
  return testing::holdRates(world.grasper(), world.oracle(), rates, kPitchTime, 0.01, true)
      .actual.x();
}

TEST(SimbodyPress, PitchTurnsAFreeObjectButNotAPressedOne) {
  WorldConfig config;
  SimbodyWorldOptions options;
  options.initial_hand_height = 0.03;  // object 15 mm above the table
  const geometry::TriangleMesh box = geometry::boxMesh({0.03, 0.03, 0.03}, 10);

  SimbodyWorld free_world(config, box, Eigen::Quaterniond::Identity(), options);
  const double free_turn = pitchTurn(free_world);

  SimbodyWorld pressed_world(config, box, Eigen::Quaterniond::Identity(), options);
  pressOnTable(pressed_world, config.cell.support->height(), 0.002, kPressSpeed);
  const double pressed_turn = pitchTurn(pressed_world);

  const double commanded = kPitchRate * kPitchTime;
  std::printf("pitch %.1f deg: free object turned %.2f deg, pressed object %.2f deg\n",
              commanded * kDegPerRad, free_turn * kDegPerRad, pressed_turn * kDegPerRad);
  // Free: the roller contacts span the roller length, so the torsional friction is large and
  // the object follows the pitch (some slip allowed).
  EXPECT_GT(free_turn, 0.8 * commanded);
  EXPECT_LT(free_turn, 1.05 * commanded);
  // Pressed: the table holds it and the press uses up the rollers' friction; "far less" is
  // taken as under a fifth of the free turn.
  EXPECT_LT(std::abs(pressed_turn), 0.2 * std::abs(free_turn));
}

}  // namespace
}  // namespace tactex::sim
