// The robot side of the Simbody world: what the grasper gives, what it refuses, and that the
// ground truth is out of its reach.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/robot/sensor_frame.hpp"
#include "tactex/sim/simbody_world.hpp"

namespace tactex::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

class SimbodyInterface : public ::testing::Test {
 protected:
  static WorldConfig quietConfig() {
    WorldConfig config;
    config.encoder_noise_sigma = 0.0;
    return config;
  }
  SimbodyWorld world_{quietConfig(), geometry::sphereMesh(0.02, 4), Eigen::Quaterniond::Identity()};
};

template <typename Action>
std::string invalidArgumentMessage(Action action) {
  try {
    action();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(no std::invalid_argument thrown)";
}

TEST_F(SimbodyInterface, GrasperCannotReachTheOracle) {
  robot::RollerGrasper& grasper = world_.grasper();
  EXPECT_EQ(dynamic_cast<const Oracle*>(&grasper), nullptr);
  EXPECT_NE(static_cast<const void*>(&grasper), static_cast<const void*>(&world_.oracle()));
}

TEST_F(SimbodyInterface, BadCommandsThrowNamingTheValueAndKeepTheOldCommand) {
  robot::RollerGrasper& grasper = world_.grasper();
  robot::JointRates rates;
  rates.wrist = 0.5;
  grasper.commandJointRates(rates);

  robot::JointRates bad = rates;
  bad.roll[robot::index(robot::Side::kRight)] = kNaN;
  EXPECT_NE(invalidArgumentMessage([&] { grasper.commandJointRates(bad); }).find("right roll"),
            std::string::npos);
  bad = rates;
  bad.pitch[0] = 2.0 * grasper.model().limits.pitch_rate_max;
  EXPECT_NE(invalidArgumentMessage([&] { grasper.commandJointRates(bad); }).find("left pitch"),
            std::string::npos);
  EXPECT_NE(invalidArgumentMessage([&] {
              grasper.commandFingerSetpoint(robot::Side::kLeft, 0.02);
            }).find("left finger = 0.02"),
            std::string::npos);
  EXPECT_NE(invalidArgumentMessage([&] {
              grasper.commandFlangeTwist({0, kNaN, 0}, Eigen::Vector3d::Zero());
            }).find("component 1"),
            std::string::npos);
  EXPECT_NE(invalidArgumentMessage([&] { grasper.step(0.0); }).find("dt = 0"), std::string::npos);

  // The valid wrist command is still in force: the wrist turns at 0.5 rad/s.
  const double wrist_before = grasper.latest().joints[robot::kWrist];
  grasper.step(0.1);
  EXPECT_NEAR(grasper.latest().joints[robot::kWrist] - wrist_before, 0.05, 1e-6);
}

TEST_F(SimbodyInterface, PitchStopsAtItsLimit) {
  robot::RollerGrasper& grasper = world_.grasper();
  robot::JointRates rates;
  rates.pitch = {grasper.model().limits.pitch_rate_max, 0.0};
  grasper.commandJointRates(rates);
  for (int k = 0; k < 120; ++k)
    grasper.step(0.01);  // 1.2 s at 1.57 rad/s: past 1.5708
  EXPECT_NEAR(grasper.latest().joints[robot::kLeftPitch], grasper.model().limits.pitch_max, 1e-6);
  EXPECT_NEAR(grasper.latest().joints[robot::kRightPitch], 0.0, 1e-9);
}

// The readings and the maps agree with gripper_model.hpp's frames: for a held sphere of
// radius R centred at c, the gel indentation the finger readings imply is
// r + R - |axis - c| on each side, and the map shows exactly that depth at its centre.
TEST_F(SimbodyInterface, TactileMapsShowTheIndentationTheJointsImply) {
  robot::RollerGrasper& grasper = world_.grasper();
  const robot::SensorFrame frame = grasper.step(0.01);
  EXPECT_NO_THROW(robot::validateSensorFrame(frame, grasper.model()));
  const robot::GripperModel& model = grasper.model();
  const Eigen::Vector3d centre = world_.oracle().objectInHand().translation();
  for (robot::Side side : robot::kBothSides) {
    const Eigen::Vector3d axis = model.rollerFrame(side, frame.joints).translation();
    Eigen::Vector3d offset = centre - axis;
    offset.y() = 0.0;
    const double expected = model.roller_radius + 0.02 - offset.norm();
    const robot::TactileMap& map = frame.tactile[robot::index(side)];
    ASSERT_GT(map.contactPixelCount(), 0);
    Eigen::Index row = 0, col = 0;
    const double deepest = map.depth.maxCoeff(&row, &col);
    // Pixels are 0.6-0.75 mm apart on a cap of 10 mm effective radius: the deepest pixel
    // misses the peak by under 0.03 mm.
    EXPECT_GT(expected, 0.0);
    EXPECT_NEAR(deepest, expected, 3e-5);
    EXPECT_NEAR(static_cast<double>(row), 0.5 * (model.sensor.rows - 1), 1.0);
    EXPECT_NEAR(static_cast<double>(col), 0.5 * (model.sensor.cols - 1), 1.0);
  }
}

TEST(SimbodyConstruction, RejectsAnObjectWiderThanTheGripperOpens) {
  const std::string message = invalidArgumentMessage([] {
    SimbodyWorld world(WorldConfig{}, geometry::boxMesh({0.09, 0.03, 0.03}, 4),
                       Eigen::Quaterniond::Identity());
  });
  EXPECT_NE(message.find("wider than the gripper opens"), std::string::npos) << message;
}

TEST(SimbodyConstruction, RejectsAnOpenMesh) {
  geometry::TriangleMesh open = geometry::boxMesh({0.03, 0.03, 0.03}, 4);
  open.faces.conservativeResize(3, open.faceCount() - 2);
  EXPECT_THROW(SimbodyWorld(WorldConfig{}, open, Eigen::Quaterniond::Identity()),
               std::invalid_argument);
}

TEST(SimbodyConstruction, RejectsAnIntegratorOrderCPodesDoesNotHave) {
  SimbodyWorldOptions options;
  options.max_bdf_order = 6;
  try {
    SimbodyWorld world(WorldConfig{}, geometry::boxMesh({0.03, 0.03, 0.03}, 4),
                       Eigen::Quaterniond::Identity(), options);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("max_bdf_order = 6"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace tactex::sim
