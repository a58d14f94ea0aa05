// The two fidelities agree: the same roll command on the same object (a sphere, two cubes and
// a box) leaves it, in the Simbody world and in the kinematic world, in orientations within
// 5 degrees after a revolution of the rollers. The kinematic world is configured like the
// Simbody one: the gel indentation the Simbody contact settles at and the object's centroid
// on the grasp centre.
//
// Measured (degrees per revolution, Simbody / kinematic, faces of about 1.25 mm): 30 mm cube
// 381.7 / 380.0; 40 mm cube 286.5 / 285.6; 25 x 40 x 35 mm box 384.7 / 383.1; the 20 mm
// sphere ends 1.6 apart. Before the kinematic world weighted each roll rate by the cosine of
// its contact's angle on the roller (the contact leaves the grasp axis while a corner
// passes), the cubes ended 6.6 and 8.8 degrees apart on 2.5 mm faces. What remains is
// Simbody's: its elastic foundation samples the object at face centroids, half a face inside
// a corner, so Simbody turns a box faster while a corner is in contact, in proportion to the
// face size (30 mm cube: 3.8 / 1.7 / 0.9 degrees ahead at 2.5 / 1.25 / 0.83 mm faces; gel
// stiffness, friction transition velocity and integrator accuracy each moved it under
// 0.5 degree). Hence the fine meshes here.
#include <gtest/gtest.h>

#include <cstdio>

#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/sim/kinematic_world.hpp"
#include "tactex/sim/simbody_world.hpp"

namespace tactex::sim {
namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kDegPerRad = 180.0 / kPi;
// The 3 N grip on the 3e6 Pa gel over its 3 mm layer indents it 0.2-0.3 mm (README, "Simbody model
// choices").
constexpr double kSimbodyGelIndentation = 0.00025;

// Both rollers at pi rad/s for 2 s: one revolution.
void rollOneRevolution(robot::RollerGrasper& grasper) {
  robot::JointRates rates;
  rates.roll = {kPi, kPi};
  grasper.commandJointRates(rates);
  for (int k = 0; k < 200; ++k)
    (void)grasper.step(0.01);
}

double angleDeg(const Eigen::Matrix3d& from, const Eigen::Matrix3d& to) {
  return Eigen::AngleAxisd(to * from.transpose()).angle() * kDegPerRad;
}

// Degrees between the two worlds' final hand <- object rotations (read through the oracles).
double disagreementDeg(const geometry::TriangleMesh& mesh) {
  const WorldConfig config;
  const Eigen::Quaterniond start = Eigen::Quaterniond::Identity();
  SimbodyWorld dynamic(config, mesh, start);
  KinematicOptions options;
  options.gel_indentation = kSimbodyGelIndentation;
  options.hang_below_axes = 0.0;  // SimbodyWorldOptions holds the centroid at the grasp centre
  KinematicWorld kinematic(config, options, mesh, start);
  rollOneRevolution(dynamic.grasper());
  rollOneRevolution(kinematic.grasper());
  const Eigen::Matrix3d dynamic_r = dynamic.oracle().objectInHand().linear();
  const Eigen::Matrix3d kinematic_r = kinematic.oracle().objectInHand().linear();
  const double disagreement = angleDeg(kinematic_r, dynamic_r);
  std::printf(
      "Simbody turned the object %.2f deg, the kinematic world %.2f deg; they differ by "
      "%.2f deg\n",
      angleDeg(start.toRotationMatrix(), dynamic_r),
      angleDeg(start.toRotationMatrix(), kinematic_r), disagreement);
  return disagreement;
}

TEST(SimbodyVsKinematic, SphereOrientationsAgreeAfterARevolution) {
  EXPECT_LT(disagreementDeg(geometry::sphereMesh(0.02, 4)), 5.0);
}

// A 30 mm cube turns more than a revolution (its faces are closer to its centre than the
// roller radius), a 40 mm cube less; both pass four corners per turn of the object.
TEST(SimbodyVsKinematic, ThirtyMillimetreCubeOrientationsAgreeAfterARevolution) {
  EXPECT_LT(disagreementDeg(geometry::boxMesh({0.03, 0.03, 0.03}, 24)), 5.0);
}

TEST(SimbodyVsKinematic, FortyMillimetreCubeOrientationsAgreeAfterARevolution) {
  EXPECT_LT(disagreementDeg(geometry::boxMesh({0.04, 0.04, 0.04}, 32)), 5.0);
}

// Unequal sides (25 mm across the grasp, 35 mm up, 40 mm along the rollers): the contacts
// alternate between a near and a far face, so the rate swings more than a cube's.
TEST(SimbodyVsKinematic, BoxOrientationsAgreeAfterARevolution) {
  EXPECT_LT(disagreementDeg(geometry::boxMesh({0.025, 0.04, 0.035}, 24)), 5.0);
}

}  // namespace
}  // namespace tactex::sim
