// Surface presses on the canonical objects in the kinematic world, each held in a few random
// orientations: whether the fingers open on the table or the object slides up until the arm
// stops, every press ends with the pitch changed and the object left where it was.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "tactex/control/surface_press.hpp"
#include "tactex/geometry/so3.hpp"
#include "tactex/sim/canonical_objects.hpp"
#include "tactex/sim/kinematic_world.hpp"

namespace tactex::control {
namespace {

TEST(SurfacePressKinematic, EveryPressOnACanonicalObjectEndsWithThePitchChanged) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal;
  const SurfacePressOptions options;
  int by_stall = 0;
  int presses = 0;
  for (int object : {0, 4, 9}) {
    const sim::InsertionTask task = sim::canonicalTask(object);
    for (int trial = 0; trial < 3; ++trial) {
      const Eigen::Quaterniond held =
          Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
      sim::WorldConfig config;
      config.seed = 7 + trial;
      sim::KinematicWorld world(config, task.mesh, held);
      robot::RollerGrasper& grasper = world.grasper();
      grasper.step(0.01);
      const Eigen::Matrix3d before = world.oracle().objectInHand().linear();
      const double target = trial % 2 == 0 ? 0.7 : -0.5;
      const SurfacePressReport report = changePitchWithSurfacePress(grasper, target, options);
      ASSERT_EQ(report.result, SurfacePressResult::kPitchChanged)
          << "object " << object << " trial " << trial << ": " << report.reason;
      EXPECT_NEAR(report.pitch_after, target, options.pitch_tolerance);
      // Pressed, the object does not follow the pitch; only the encoder noise of the last
      // free servo steps can move it (none here: the press ends settled, then lifts).
      const Eigen::Matrix3d after = world.oracle().objectInHand().linear();
      EXPECT_LT(geometry::angularDistance(before, after), 1e-9)
          << "object " << object << " trial " << trial;
      by_stall += report.contact_by_stall ? 1 : 0;
      ++presses;
    }
  }
  std::cout << by_stall << " of " << presses << " presses found the surface by the hand stopping\n";
}

}  // namespace
}  // namespace tactex::control
