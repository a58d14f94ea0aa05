// Surface press in the kinematic world: lowering the object onto the table pushes it up in the
// hand, the wedge between the rollers widens the finger readings by the amount the geometry
// predicts, pitching while pressed leaves the object still, and pitching while free turns it.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "sim/kinematic_test_meshes.hpp"
#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/sim/kinematic_world.hpp"

namespace tactex::sim {
namespace {

const robot::GripperModel kModel{};
const KinematicOptions kOptions{};

void run(robot::RollerGrasper& grasper, double seconds) {
  const int frames = static_cast<int>(std::lround(seconds / 0.01));
  for (int i = 0; i < frames; ++i)
    grasper.step(0.01);
}

double orientationChange(const Eigen::Isometry3d& before, const Eigen::Isometry3d& after) {
  return Eigen::Quaterniond(after.linear()).angularDistance(Eigen::Quaterniond(before.linear()));
}

// Axis distance of a sphere of radius R whose centre is at height z from the axes plane:
// the roller circle (radius rho) touches it where |centre - axis| = R + rho.
double sphereAxisDistance(double radius, double z) {
  const double reach = radius + kModel.roller_radius - kOptions.gel_indentation;
  return std::sqrt(reach * reach - z * z);
}

TEST(KinematicPressTest, PressWidensFingersAndPitchLeavesThePressedObjectStill) {
  WorldConfig config;
  config.encoder_noise_sigma = 0.0;
  const double radius = 0.015;
  const geometry::TriangleMesh sphere = geometry::sphereMesh(radius, 3);
  const double facet_gap = radius - test::inscribedRadius(sphere);
  KinematicWorld world(config, sphere, Eigen::Quaterniond::Identity());
  robot::RollerGrasper& grasper = world.grasper();
  const double free_finger = grasper.latest().joints[robot::kLeftFinger];

  // Down at 20 mm/s: the lowest point starts 50 mm above the table, so 2.7 s press it 4 mm.
  grasper.commandFlangeTwist(Eigen::Vector3d(0, 0, -0.02), Eigen::Vector3d::Zero());
  run(grasper, 2.4);
  EXPECT_NEAR(grasper.latest().joints[robot::kLeftFinger], free_finger, 1e-12);  // not yet
  run(grasper, 0.3);
  grasper.commandFlangeTwist(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const double push = 0.004;
  const double widening = sphereAxisDistance(radius, -kOptions.hang_below_axes + push) -
                          sphereAxisDistance(radius, -kOptions.hang_below_axes);
  for (int finger : {robot::kLeftFinger, robot::kRightFinger}) {
    EXPECT_NEAR(grasper.latest().joints[finger] - free_finger, widening, 2.0 * facet_gap);
  }
  EXPECT_GT(widening, 0.3e-3);  // well above the default encoder noise (0.1 mm)

  // Pitch both rollers by 0.5 rad while pressed: the object does not turn.
  const Eigen::Isometry3d pressed_start = world.oracle().objectInHand();
  robot::JointRates pitch;
  pitch.pitch = {0.5, 0.5};
  grasper.commandJointRates(pitch);
  run(grasper, 1.0);
  grasper.commandJointRates(robot::JointRates{});
  const double pressed_turn = orientationChange(pressed_start, world.oracle().objectInHand());
  EXPECT_NEAR(grasper.latest().joints[robot::kLeftPitch], 0.5, 1e-9);

  // Lift clear, then pitch back by 0.5 rad while free: torsional friction drags the object.
  grasper.commandFlangeTwist(Eigen::Vector3d(0, 0, 0.02), Eigen::Vector3d::Zero());
  run(grasper, 0.5);
  grasper.commandFlangeTwist(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_NEAR(grasper.latest().joints[robot::kLeftFinger], free_finger, 2.0 * facet_gap);
  const Eigen::Isometry3d free_start = world.oracle().objectInHand();
  pitch.pitch = {-0.5, -0.5};
  grasper.commandJointRates(pitch);
  run(grasper, 1.0);
  const double free_turn = orientationChange(free_start, world.oracle().objectInHand());

  std::cout << "object turn for a 0.5 rad pitch change: pressed " << pressed_turn << " rad, free "
            << free_turn << " rad\n";
  EXPECT_LT(pressed_turn, 1e-9);
  EXPECT_NEAR(free_turn, 0.5, 1e-6);
  const Eigen::Vector3d axis =
      Eigen::AngleAxisd(Eigen::Quaterniond(world.oracle().objectInHand().linear() *
                                           free_start.linear().transpose()))
          .axis();
  EXPECT_NEAR(std::abs(axis.x()), 1.0, 1e-6);  // about the grasp axis
}

TEST(KinematicPressTest, ArmStopsWhenThePressRunsOutOfTravel) {
  WorldConfig config;
  config.encoder_noise_sigma = 0.0;
  KinematicWorld world(config, geometry::sphereMesh(0.015, 3), Eigen::Quaterniond::Identity());
  robot::RollerGrasper& grasper = world.grasper();
  const double start_z = grasper.latest().flange_pose.translation().z();
  // 50 mm of clearance plus 20 mm more than the in-hand travel.
  grasper.commandFlangeTwist(Eigen::Vector3d(0, 0, -0.05), Eigen::Vector3d::Zero());
  run(grasper, 1.4);
  const double descent = start_z - grasper.latest().flange_pose.translation().z();
  EXPECT_NEAR(descent, kOptions.initial_clearance + kOptions.max_press_travel, 1e-9);
  // The object rests on the table, not in it.
  const geometry::TriangleMesh posed =
      world.oracle().objectMesh().transformed(world.oracle().objectPose());
  EXPECT_NEAR(posed.vertices.row(2).minCoeff(), config.cell.support->height(), 1e-9);
}

}  // namespace
}  // namespace tactex::sim
