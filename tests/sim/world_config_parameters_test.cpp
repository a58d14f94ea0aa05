// The simulated worlds' settings describe themselves: each scalar field of SlipModel,
// WorldConfig, KinematicOptions and SimbodyWorldOptions is listed once, the defaults are valid,
// and a bad value is refused with the owner, field, value, unit and expected range, the same
// message from validate() and from the world that is given it.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/sim/kinematic_world.hpp"
#include "tactex/sim/simbody_world.hpp"
#include "tactex/sim/world_config.hpp"

namespace tactex::sim {
namespace {

std::string messageOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const robot::InvalidParameter& error) {
    return error.what();
  }
  return "";
}

geometry::TriangleMesh smallSphere() {
  return geometry::sphereMesh(0.015, 2);
}

TEST(SlipModelParameters, DefaultsValidateAndBadValuesAreNamedWhereTheyAreSet) {
  EXPECT_NO_THROW(SlipModel{}.validate());
  EXPECT_EQ(
      SlipModel::parameters().names(),
      (std::vector<std::string>{"fraction", "noise_sigma", "variation", "rolling_ratio_error"}));
  EXPECT_EQ(SlipModel::parameters().info("fraction").range_text, "in [0, 1]");
  SlipModel slip;
  SlipModel::parameters().set(slip, "fraction", "0.25");
  EXPECT_EQ(slip.fraction, 0.25);
  slip.fraction = 1.5;
  EXPECT_EQ(messageOf([&] { slip.validate(); }),
            "WorldConfig.slip.fraction = 1.5, expected in [0, 1]");
  slip = SlipModel{};
  slip.noise_sigma = -0.1;
  EXPECT_EQ(messageOf([&] { slip.validate(); }),
            "WorldConfig.slip.noise_sigma = -0.1, expected >= 0");
  // Text that is out of range leaves the value as it was.
  EXPECT_EQ(messageOf([&] { SlipModel::parameters().set(slip, "fraction", "2"); }),
            "WorldConfig.slip.fraction = 2, expected in [0, 1]");
  EXPECT_EQ(slip.fraction, 0.0);
}

TEST(WorldConfigParameters, DefaultsValidateAndTheWorldsGiveTheSameMessage) {
  const WorldConfig defaults;
  EXPECT_NO_THROW(defaults.validate());
  EXPECT_EQ(WorldConfig::parameters().names(),
            (std::vector<std::string>{"encoder_noise_sigma", "depth_noise_sigma", "frame_period",
                                      "revolute_encoder_noise_sigma", "axial_wobble",
                                      "contact_dropout"}));
  EXPECT_EQ(WorldConfig::parameters().info("encoder_noise_sigma").default_text, "1e-04");
  EXPECT_EQ(WorldConfig::parameters().info("frame_period").unit, "s");

  WorldConfig config;
  WorldConfig::parameters().set(config, "depth_noise_sigma", "2e-5");
  EXPECT_EQ(config.depth_noise_sigma, 2e-5);
  config.frame_period = 0.0;
  const std::string period = "WorldConfig.frame_period = 0 s, expected > 0 s";
  EXPECT_EQ(messageOf([&] { config.validate(); }), period);
  EXPECT_EQ(
      messageOf([&] { KinematicWorld(config, smallSphere(), Eigen::Quaterniond::Identity()); }),
      period);
  EXPECT_EQ(messageOf([&] { SimbodyWorld(config, smallSphere(), Eigen::Quaterniond::Identity()); }),
            period);

  // A slip field is checked as part of the configuration, with the same message.
  config = WorldConfig{};
  config.slip.fraction = -0.5;
  const std::string slip = "WorldConfig.slip.fraction = -0.5, expected in [0, 1]";
  EXPECT_EQ(messageOf([&] { config.validate(); }), slip);
  EXPECT_EQ(
      messageOf([&] { KinematicWorld(config, smallSphere(), Eigen::Quaterniond::Identity()); }),
      slip);
  // The Simbody world also needs some of the roll to turn its rollers.
  config.slip.fraction = 1.0;
  EXPECT_NO_THROW(config.validate());
  EXPECT_EQ(messageOf([&] { SimbodyWorld(config, smallSphere(), Eigen::Quaterniond::Identity()); }),
            "WorldConfig.slip.fraction = 1, expected below 1 in the Simbody world");

  config = WorldConfig{};
  config.encoder_noise_sigma = INFINITY;
  EXPECT_EQ(messageOf([&] { config.validate(); }),
            "WorldConfig.encoder_noise_sigma = inf, expected >= 0");
  EXPECT_NE(messageOf([&] { WorldConfig::parameters().set(config, "seed", "3"); }).find("known: "),
            std::string::npos);
}

TEST(KinematicOptionsParameters, DefaultsValidateAndBadValuesAreNamed) {
  EXPECT_NO_THROW(KinematicOptions{}.validate());
  EXPECT_EQ(KinematicOptions::parameters().names(),
            (std::vector<std::string>{"gel_indentation", "hang_below_axes", "max_press_travel",
                                      "initial_squeeze", "max_flange_speed", "max_flange_rate",
                                      "initial_clearance", "integrator_tolerance"}));
  KinematicOptions options;
  options.max_flange_speed = 20.0;
  const std::string speed =
      "KinematicOptions.max_flange_speed = 20 m/s, expected in [1e-06, 10] m/s";
  EXPECT_EQ(messageOf([&] { options.validate(); }), speed);
  EXPECT_EQ(messageOf([&] {
              KinematicWorld(WorldConfig{}, options, smallSphere(), Eigen::Quaterniond::Identity());
            }),
            speed);
  // The gel layer bounds the indentation; only the world knows the gripper's gel.
  options = KinematicOptions{};
  const double gel = WorldConfig{}.gripper.sensor.gel_thickness;
  options.gel_indentation = 2.0 * gel;
  EXPECT_NO_THROW(options.validate());
  EXPECT_EQ(messageOf([&] {
              KinematicWorld(WorldConfig{}, options, smallSphere(), Eigen::Quaterniond::Identity());
            }),
            "KinematicOptions.gel_indentation = " + robot::formatParameterValue(2.0 * gel) +
                " m, expected at most the gel thickness " + robot::formatParameterValue(gel) +
                " m");
  options = KinematicOptions{};
  KinematicOptions::parameters().set(options, "hang_below_axes", "0.004");
  EXPECT_EQ(options.hang_below_axes, 0.004);
}

TEST(SimbodyWorldOptionsParameters, DefaultsValidateAndBadValuesAreNamed) {
  EXPECT_NO_THROW(SimbodyWorldOptions{}.validate());
  EXPECT_EQ(SimbodyWorldOptions::parameters().names(),
            (std::vector<std::string>{
                "initial_hand_height", "object_density", "roller_shape", "spheres_per_roller",
                "gel_stiffness", "gel_layer_thickness", "fixture_stiffness", "dissipation",
                "roller_friction", "fixture_friction", "transition_velocity", "finger_stiffness",
                "finger_damping", "grip_squeeze", "accuracy", "max_bdf_order", "settle_time"}));
  EXPECT_EQ(SimbodyWorldOptions::parameters().info("max_bdf_order").default_text, "2");

  SimbodyWorldOptions options;
  options.gel_stiffness = -1.0;
  const std::string stiffness = "SimbodyWorldOptions.gel_stiffness = -1 Pa, expected > 0 Pa";
  EXPECT_EQ(messageOf([&] { options.validate(); }), stiffness);
  EXPECT_EQ(messageOf([&] {
              SimbodyWorld(WorldConfig{}, smallSphere(), Eigen::Quaterniond::Identity(), options);
            }),
            stiffness);
  options = SimbodyWorldOptions{};
  EXPECT_EQ(
      messageOf([&] { SimbodyWorldOptions::parameters().set(options, "max_bdf_order", "6"); }),
      "SimbodyWorldOptions.max_bdf_order = 6, expected in [1, 5]");
  EXPECT_EQ(options.max_bdf_order, 2);
  // Checks beyond single fields: the fixtures' friction against the rollers', the offset.
  options.fixture_friction = 6.0;
  EXPECT_EQ(messageOf([&] { options.validate(); }),
            "SimbodyWorldOptions.fixture_friction = 6, expected below twice roller_friction = 6");
  options = SimbodyWorldOptions{};
  options.object_offset_in_hand.z() = NAN;
  EXPECT_EQ(messageOf([&] { options.validate(); }),
            "SimbodyWorldOptions.object_offset_in_hand is not finite");
}

}  // namespace
}  // namespace tactex::sim
