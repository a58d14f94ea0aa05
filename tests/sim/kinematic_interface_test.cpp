// The kinematic world's robot boundary: the grasper cannot reach the ground truth, bad commands
// and impossible grasps fail with messages that name the value, and rejected commands leave
// the held ones in force.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "sim/kinematic_test_meshes.hpp"
#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/sim/kinematic_world.hpp"

namespace tactex::sim {
namespace {

WorldConfig quietConfig() {
  WorldConfig config;
  config.encoder_noise_sigma = 0.0;
  return config;
}

// What an estimator holding only the robot interface can find out: readings.
struct InterfaceOnlyEstimator {
  explicit InterfaceOnlyEstimator(robot::RollerGrasper& robot) : grasper(robot) {}
  robot::RollerGrasper& grasper;
  [[nodiscard]] bool canReachGroundTruth() const {
    return dynamic_cast<const Oracle*>(&grasper) != nullptr;
  }
};

TEST(KinematicInterfaceTest, GrasperCannotReachTheOracle) {
  static_assert(!std::is_base_of_v<Oracle, robot::RollerGrasper>);
  static_assert(!std::is_base_of_v<robot::RollerGrasper, Oracle>);
  // What the interface returns besides itself is plain data with nothing behind it.
  static_assert(!std::is_polymorphic_v<robot::SensorFrame>);
  static_assert(!std::is_polymorphic_v<robot::GripperModel>);
  KinematicWorld world(quietConfig(), geometry::sphereMesh(0.015, 2),
                       Eigen::Quaterniond::Identity());
  robot::RollerGrasper& grasper = world.grasper();
  const Oracle& oracle = world.oracle();
  EXPECT_EQ(dynamic_cast<const Oracle*>(&grasper), nullptr);
  EXPECT_EQ(dynamic_cast<const robot::RollerGrasper*>(&oracle), nullptr);
  EXPECT_NE(static_cast<const void*>(&grasper), static_cast<const void*>(&oracle));
  EXPECT_FALSE(InterfaceOnlyEstimator(grasper).canReachGroundTruth());
}

TEST(KinematicInterfaceTest, NonFiniteAndOutOfRangeCommandsNameTheValue) {
  KinematicWorld world(quietConfig(), geometry::sphereMesh(0.015, 2),
                       Eigen::Quaterniond::Identity());
  robot::RollerGrasper& grasper = world.grasper();
  robot::JointRates good;
  good.roll = {1.0, 1.0};
  grasper.commandJointRates(good);

  auto expectRejected = [](auto&& call, const std::string& needle) {
    try {
      call();
      ADD_FAILURE() << "no exception for " << needle;
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(needle), std::string::npos) << error.what();
    }
  };
  robot::JointRates bad = good;
  bad.roll[0] = NAN;
  expectRejected([&] { grasper.commandJointRates(bad); }, "roll[left] = nan");
  bad = good;
  bad.pitch[1] = 100.0;
  expectRejected([&] { grasper.commandJointRates(bad); }, "pitch[right] = 100");
  bad = good;
  bad.wrist = INFINITY;
  expectRejected([&] { grasper.commandJointRates(bad); }, "wrist = inf");
  expectRejected([&] { grasper.commandFingerSetpoint(robot::Side::kRight, NAN); },
                 "right finger = nan");
  expectRejected([&] { grasper.commandFingerSetpoint(robot::Side::kLeft, 0.5); },
                 "left finger = 0.5");
  expectRejected(
      [&] { grasper.commandFlangeTwist(Eigen::Vector3d(0, 0, NAN), Eigen::Vector3d::Zero()); },
      "linear = (0.000000, 0.000000, nan)");
  expectRejected(
      [&] { grasper.commandFlangeTwist(Eigen::Vector3d::Zero(), Eigen::Vector3d(50, 0, 0)); },
      "angular");
  expectRejected([&] { grasper.step(NAN); }, "dt = nan");
  expectRejected([&] { grasper.step(-0.01); }, "dt = -0.01");

  // The rejected commands changed nothing: the good roll rate still drives the rollers.
  const double roll_before = grasper.latest().joints[robot::kLeftRoll];
  grasper.step(0.1);
  EXPECT_NEAR(grasper.latest().joints[robot::kLeftRoll] - roll_before, 0.1, 1e-12);
  EXPECT_NEAR(grasper.latest().time, 0.1, 1e-12);
}

TEST(KinematicInterfaceTest, ObjectWiderThanTheGripperOpensIsRejected) {
  // Half width 40 mm along the grasp axis: the rollers would need finger position
  // 0.040 + (0.020 - 0.0008) - 0.045 = 14.2 mm > finger_max = 10 mm.
  const geometry::TriangleMesh wide = geometry::boxMesh(2.0 * Eigen::Vector3d(0.040, 0.010, 0.010));
  try {
    KinematicWorld world(quietConfig(), wide, Eigen::Quaterniond::Identity());
    ADD_FAILURE() << "a 80 mm wide object was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("too wide"), std::string::npos) << error.what();
  }
  // The same box turned so its 20 mm side faces the rollers fits.
  EXPECT_NO_THROW(
      KinematicWorld(quietConfig(), wide,
                     Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()))));
  // An open mesh is refused before anything else.
  geometry::TriangleMesh open = geometry::boxMesh(2.0 * Eigen::Vector3d(0.01, 0.01, 0.01));
  open.faces.conservativeResize(3, open.faceCount() - 1);
  EXPECT_THROW(KinematicWorld(quietConfig(), open, Eigen::Quaterniond::Identity()),
               std::invalid_argument);
}

TEST(KinematicInterfaceTest, FailedRegraspLeavesTheWorldUnchanged) {
  KinematicWorld world(quietConfig(), geometry::boxMesh(2.0 * Eigen::Vector3d(0.040, 0.010, 0.010)),
                       Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())));
  const Eigen::Isometry3d before = world.oracle().objectInHand();
  const robot::JointVector joints = world.grasper().latest().joints;
  EXPECT_THROW(world.setObjectInHand(Eigen::Quaterniond::Identity()), std::invalid_argument);
  EXPECT_TRUE(world.oracle().objectInHand().isApprox(before));
  EXPECT_EQ(world.grasper().latest().joints, joints);
  // A feasible re-grasp takes effect.
  const Eigen::Quaterniond flipped(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  world.setObjectInHand(flipped);
  EXPECT_LT(Eigen::Quaterniond(world.oracle().objectInHand().linear()).angularDistance(flipped),
            1e-9);
}

TEST(KinematicInterfaceTest, OpeningTheFingersReleasesTheObject) {
  KinematicWorld world(quietConfig(), geometry::sphereMesh(0.015, 2),
                       Eigen::Quaterniond::Identity());
  robot::RollerGrasper& grasper = world.grasper();
  const Eigen::Isometry3d held = world.oracle().objectPose();
  grasper.commandFingerSetpoint(robot::Side::kLeft, 0.0);
  grasper.commandFingerSetpoint(robot::Side::kRight, 0.0);
  grasper.commandFlangeTwist(Eigen::Vector3d(0, 0, 0.05), Eigen::Vector3d::Zero());
  grasper.step(0.2);
  // The hand rose 1 cm; the released object stayed where it was let go.
  EXPECT_TRUE(world.oracle().objectPose().isApprox(held, 1e-9));
  EXPECT_NEAR(grasper.latest().joints[robot::kLeftFinger], 0.0, 1e-12);
  EXPECT_NEAR(world.oracle().objectInHand().translation().z(),
              held.translation().z() - grasper.latest().flange_pose.translation().z(), 1e-9);
  EXPECT_EQ(grasper.latest().tactile[0].contactPixelCount(), 0);
}

}  // namespace
}  // namespace tactex::sim
