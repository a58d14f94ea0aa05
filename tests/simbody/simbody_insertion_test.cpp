// Insertion against the hole plate: a box goes down through a hole cut from its own outline
// plus 1 mm in the right orientation, and jams on the plate when turned a quarter turn.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "robot/rectangle_radii.hpp"
#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/sim/simbody_world.hpp"

namespace tactex::sim {
namespace {

constexpr double kPi = 3.141592653589793;
const Eigen::Vector3d kBoxSize(0.016, 0.030, 0.050);  // grasp axis, roller axis, approach axis
constexpr double kClearance = 0.001;
constexpr double kHangBelow = 0.015;    // m the box centroid hangs below the grasp centre
constexpr double kStartGap = 0.005;     // m between the box bottom and the plate before lowering
constexpr double kInsertDepth = 0.012;  // m the hand goes down from there

// The box's outline along z, dilated by the clearance: a rectangle in polar form about the
// hole's centre, its x along world x.
robot::HoleContour boxOutlineHole() {
  const double hx = 0.5 * kBoxSize.x() + kClearance;
  const double hy = 0.5 * kBoxSize.y() + kClearance;
  return robot::HoleContour::fromUniformRadii(test::rectangleRadii(hx, hy, 720), kClearance);
}

struct InsertionOutcome {
  double bottom_below_plate_top = 0.0;  // m, positive once the box is inside the hole
  double pushed_up_in_hand = 0.0;       // m the plate pushed the box up between the rollers
};

// Carries the box from its start over the hole, then lowers the hand by kInsertDepth.
InsertionOutcome insert(const Eigen::Quaterniond& object_in_hand) {
  WorldConfig config;
  config.cell.plate->hole = boxOutlineHole();
  const robot::SupportSurface& table = *config.cell.support;
  const robot::HolePlate& plate = *config.cell.plate;
  SimbodyWorldOptions options;
  options.object_offset_in_hand = {0.0, 0.0, -kHangBelow};
  const double bottom_below_hand = 0.5 * kBoxSize.z() + kHangBelow;
  options.initial_hand_height =
      plate.pose.translation().z() + kStartGap + bottom_below_hand - table.height();
  SimbodyWorld world(config, geometry::boxMesh(kBoxSize, 8), object_in_hand, options);
  robot::RollerGrasper& grasper = world.grasper();
  const double start_in_hand = world.oracle().objectInHand().translation().z();

  // Across to the plate at 0.15 m/s, exactly: whole frames, then the remainder.
  const Eigen::Vector2d across = plate.pose.translation().head<2>() - table.top_centre.head<2>();
  constexpr double kTravelSpeed = 0.15;
  const double travel_time = across.norm() / kTravelSpeed;
  grasper.commandFlangeTwist(
      {kTravelSpeed * across.x() / across.norm(), kTravelSpeed * across.y() / across.norm(), 0.0},
      Eigen::Vector3d::Zero());
  const int frames = static_cast<int>(travel_time / 0.01);
  for (int k = 0; k < frames; ++k)
    grasper.step(0.01);
  if (travel_time - 0.01 * frames > 1e-9) grasper.step(travel_time - 0.01 * frames);

  constexpr double kLowerSpeed = 0.04;
  grasper.commandFlangeTwist({0, 0, -kLowerSpeed}, Eigen::Vector3d::Zero());
  for (int k = 0; k < static_cast<int>(kInsertDepth / kLowerSpeed / 0.01 + 0.5); ++k) {
    grasper.step(0.01);
  }
  grasper.commandFlangeTwist(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  grasper.step(0.05);

  const Oracle& oracle = world.oracle();
  InsertionOutcome outcome;
  const double bottom = (oracle.objectPose() * oracle.objectMesh().vertices).row(2).minCoeff();
  outcome.bottom_below_plate_top = plate.pose.translation().z() - bottom;
  outcome.pushed_up_in_hand = oracle.objectInHand().translation().z() - start_in_hand;
  return outcome;
}

TEST(SimbodyInsertion, BoxGoesThroughItsHoleInTheRightOrientation) {
  const InsertionOutcome right = insert(Eigen::Quaterniond::Identity());
  std::printf("right orientation: bottom %.2f mm below the plate top, pushed up %.2f mm\n",
              right.bottom_below_plate_top * 1e3, right.pushed_up_in_hand * 1e3);
  // The hand went kInsertDepth down from kStartGap above: the bottom is that much lower,
  // less a little gel give, and the box did not move in the grasp.
  EXPECT_GT(right.bottom_below_plate_top, kInsertDepth - kStartGap - 0.001);
  EXPECT_LT(std::abs(right.pushed_up_in_hand), 0.001);
}

TEST(SimbodyInsertion, BoxJamsWhenTurnedAQuarterTurn) {
  const Eigen::Quaterniond quarter(Eigen::AngleAxisd(0.5 * kPi, Eigen::Vector3d::UnitZ()));
  const InsertionOutcome wrong = insert(quarter);
  std::printf("quarter turn: bottom %.2f mm below the plate top, pushed up %.2f mm\n",
              wrong.bottom_below_plate_top * 1e3, wrong.pushed_up_in_hand * 1e3);
  // The 30 mm side meets an 18 mm hole: the box stands on the plate (within the fixture
  // contact's indentation) and the rollers slide down along it.
  EXPECT_LT(wrong.bottom_below_plate_top, 0.0005);
  EXPECT_GT(wrong.pushed_up_in_hand, kInsertDepth - kStartGap - 0.002);
}

}  // namespace
}  // namespace tactex::sim
