// The control library's insertion move against the Simbody world. A tapered bar hangs below
// the rollers over a hole cut from its own outline in the target orientation plus 1 mm
// (sim::makeHole). insertAlongAxis descends along the hole axis watching only the finger
// readings: in the target orientation the bar passes the plate by the set depth and the move
// reports success; turned a quarter turn about the insertion axis its 32 mm side meets a
// 22 mm wide hole, the plate pushes it up between the rollers, the sloping sides open the
// fingers and the move ends as a jam with the reason. The oracle checks where the bar really
// ended up.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "control/tapered_box.hpp"
#include "tactex/control/insertion_motion.hpp"
#include "tactex/sim/hole_generator.hpp"
#include "tactex/sim/simbody_world.hpp"

namespace tactex::control {
namespace {

constexpr double kPi = 3.141592653589793;
// 20 x 32 mm at the bottom, 14 x 26 mm at the top, 40 mm tall: either pair of sides opens the
// fingers by 6 / 40 = 0.15 mm per mm of push-up.
const Eigen::Vector2d kBottom(0.020, 0.032);
const Eigen::Vector2d kTop(0.014, 0.026);
constexpr double kHeight = 0.040;
constexpr double kHangBelow = 0.008;  // m the centroid hangs below the grasp centre
constexpr double kStartGap = 0.005;   // m from the bar's bottom down to the plate top
constexpr double kPassDepth = 0.003;  // m below the plate's bottom face that counts as through

geometry::TriangleMesh bar() {
  return testing::taperedBox(kBottom, kTop, kHeight, 8);
}

struct Attempt {
  InsertionOutcome outcome;
  double bottom_below_plate_top = 0.0;  // m, from the oracle
  double wall_seconds = 0.0;
};

// Holds the bar with `object_in_hand`, carries it over the hole (cut for the identity
// orientation) and runs the insertion move.
Attempt attempt(const Eigen::Quaterniond& object_in_hand, const InsertionOptions& options) {
  const auto clock_start = std::chrono::steady_clock::now();
  const geometry::TriangleMesh mesh = bar();
  sim::WorldConfig config;
  config.cell.plate->hole = sim::makeHole(mesh, Eigen::Matrix3d::Identity());
  const robot::SupportSurface& table = *config.cell.support;
  const robot::HolePlate& plate = *config.cell.plate;
  sim::SimbodyWorldOptions world_options;
  world_options.object_offset_in_hand = {0.0, 0.0, -kHangBelow};
  const double bottom_below_hand = -mesh.bounds().min().z() + kHangBelow;
  world_options.initial_hand_height =
      plate.pose.translation().z() + kStartGap + bottom_below_hand - table.height();
  sim::SimbodyWorld world(config, mesh, object_in_hand, world_options);
  robot::RollerGrasper& grasper = world.grasper();

  // Across to the hole at 0.15 m/s: whole frames, then the remainder.
  const Eigen::Vector2d across = plate.pose.translation().head<2>() - table.top_centre.head<2>();
  constexpr double kTravelSpeed = 0.15;
  const double travel_time = across.norm() / kTravelSpeed;
  const Eigen::Vector2d velocity = kTravelSpeed * across.normalized();
  grasper.commandFlangeTwist({velocity.x(), velocity.y(), 0.0}, Eigen::Vector3d::Zero());
  const int frames = static_cast<int>(travel_time / 0.01);
  for (int k = 0; k < frames; ++k)
    grasper.step(0.01);
  if (travel_time - 0.01 * frames > 1e-9) grasper.step(travel_time - 0.01 * frames);
  grasper.commandFlangeTwist(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());

  // Through the plate: the gap, the plate, the pass depth.
  const double required_descent = kStartGap + plate.thickness + kPassDepth;
  Attempt result;
  result.outcome = insertAlongAxis(grasper, required_descent, options);
  const sim::Oracle& oracle = world.oracle();
  const double bottom = (oracle.objectPose() * oracle.objectMesh().vertices).row(2).minCoeff();
  result.bottom_below_plate_top = plate.pose.translation().z() - bottom;
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
  return result;
}

// The jam threshold: encoder noise of 1e-4 per finger reading gives the 5-reading mean of the
// summed opening, less the 10-reading rest value, a spread of about 0.9e-4 m, so 0.6 mm is
// some 7 standard deviations; at 0.15 mm per mm it stands for 4 mm of push-up, well inside
// the 18 mm descent.
InsertionOptions insertionOptions() {
  InsertionOptions options;
  options.jam_widening = 0.6e-3;
  return options;
}

void print(const char* name, const Attempt& a) {
  std::printf(
      "%s: %s; bar bottom %.2f mm below the plate top, fingers opened %.3f mm at most, "
      "%.2f s simulated, %.1f s wall\n",
      name, a.outcome.reason.c_str(), a.bottom_below_plate_top * 1e3, a.outcome.max_widening * 1e3,
      a.outcome.seconds, a.wall_seconds);
}

TEST(SimbodyInsertionControl, TheTargetOrientationGoesThroughThePlate) {
  const InsertionOptions options = insertionOptions();
  const Attempt right = attempt(Eigen::Quaterniond::Identity(), options);
  print("target orientation", right);
  EXPECT_EQ(right.outcome.result, InsertionResult::kInserted) << right.outcome.reason;
  // Really through: the bar's bottom is below the plate's bottom face by the pass depth, less
  // at most a millimetre of gel give and grasp creep.
  const double thickness = sim::WorldConfig{}.cell.plate->thickness;
  EXPECT_GT(right.bottom_below_plate_top, thickness + kPassDepth - 0.001);
  EXPECT_LT(right.outcome.max_widening, options.jam_widening);
}

TEST(SimbodyInsertionControl, AQuarterTurnJamsAndSaysWhy) {
  const InsertionOptions options = insertionOptions();
  const Eigen::Quaterniond quarter(Eigen::AngleAxisd(0.5 * kPi, Eigen::Vector3d::UnitZ()));
  const Attempt wrong = attempt(quarter, options);
  print("quarter turn", wrong);
  EXPECT_EQ(wrong.outcome.result, InsertionResult::kJammed) << wrong.outcome.reason;
  EXPECT_NE(wrong.outcome.reason.find("jammed"), std::string::npos);
  // The bar stands on the plate (within the fixture contact's indentation) ...
  EXPECT_LT(wrong.bottom_below_plate_top, 0.0005);
  // ... and the move stopped soon after the contact: the gap, the push-up the threshold
  // stands for, the mean's lag, and a millimetre of gel and fixture give.
  const double slope = testing::wideningPerPushUp(kBottom.y(), kTop.y(), kHeight);
  EXPECT_LT(wrong.outcome.descended, kStartGap + options.jam_widening / slope +
                                         options.jam_frames * options.speed * options.period +
                                         0.001);
}

}  // namespace
}  // namespace tactex::control
