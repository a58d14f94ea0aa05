// A grasped object stays in the grasp: gravity against the compliant fingers and gel friction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/sim/simbody_world.hpp"

namespace tactex::sim {
namespace {

// Largest sink of the object in the hand over `seconds` of holding still.
double worstSink(SimbodyWorld& world, double seconds) {
  const Eigen::Vector3d start = world.oracle().objectInHand().translation();
  double worst = 0.0;
  const int frames = static_cast<int>(seconds / 0.01 + 0.5);
  for (int k = 0; k < frames; ++k) {
    world.grasper().step(0.01);
    worst = std::max(worst, start.z() - world.oracle().objectInHand().translation().z());
  }
  return worst;
}

// The friction model is regularized (no true sticking below the transition velocity), so a
// held object creeps at a small steady rate; "held" means it moves far less than the gel
// indentation scale (1 mm) in 5 s instead of falling (which takes 0.1 s from the rollers'
// 20 mm reach).
TEST(SimbodyHold, BoxStaysInTheGraspForFiveSeconds) {
  SimbodyWorld world(WorldConfig{}, geometry::boxMesh({0.03, 0.03, 0.03}, 12),
                     Eigen::Quaterniond::Identity());
  const double sink = worstSink(world, 5.0);
  std::printf("box sank %.3f mm in 5 s\n", sink * 1e3);
  EXPECT_NEAR(world.grasper().latest().time, 5.0, 1e-9);
  EXPECT_LT(sink, 1e-3);
}

TEST(SimbodyHold, SphereStaysInTheGraspForFiveSeconds) {
  SimbodyWorld world(WorldConfig{}, geometry::sphereMesh(0.02, 4), Eigen::Quaterniond::Identity());
  const double sink = worstSink(world, 5.0);
  std::printf("sphere sank %.3f mm in 5 s\n", sink * 1e3);
  EXPECT_LT(sink, 1e-3);
}

}  // namespace
}  // namespace tactex::sim
