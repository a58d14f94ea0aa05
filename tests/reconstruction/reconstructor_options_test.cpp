// ReconstructorOptions describe themselves: names (nested groups with their prefix), defaults,
// and the validation a TactileReconstructor runs at construction.
#include "tactex/estimation/reconstruction/reconstructor_options.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "tactex/estimation/reconstruction/tactile_reconstructor.hpp"

namespace tactex::estimation {
namespace {

std::string constructionError(const ReconstructorOptions& options) {
  try {
    const TactileReconstructor reconstructor(robot::GripperModel{}, options);
  } catch (const robot::InvalidParameter& error) {
    return error.what();
  }
  return "";
}

TEST(ReconstructorOptions, DefaultsValidateAndNestedFieldsCarryTheirGroupsPrefix) {
  const auto& list = ReconstructorOptions::parameters();
  EXPECT_NO_THROW(list.validate(ReconstructorOptions{}));
  EXPECT_EQ(list.info("loop_capture_distance").default_text, "0.003");
  EXPECT_EQ(list.info("loop_capture_distance").unit, "m");
  EXPECT_EQ(list.info("sequential_max_correction_angle").default_text, "0.06");
  EXPECT_EQ(list.info("revisit_max_correction_translation").default_text, "0.003");
  EXPECT_EQ(list.info("loop_search_min_turn").default_text, "2.6");
  EXPECT_EQ(list.info("revolution_search_max_distance").default_text, "6e-04");
  EXPECT_EQ(list.info("rotation_centre_step").default_text, "5e-04");
  EXPECT_EQ(list.info("keyframe_angle").summary(),
            "odometric rotation between keyframes [rad], > 0");
  EXPECT_EQ(list.info("sequential_icp").default_text, "false");
}

TEST(ReconstructorOptions, SetReachesTheNestedField) {
  const auto& list = ReconstructorOptions::parameters();
  ReconstructorOptions options;
  list.set(options, "loop_capture_distance", "0.004");
  list.set(options, "revisit_capture_distance", "0.005");
  list.set(options, "revolution_search_stride", "2");
  list.set(options, "rotation_centre_half_range", "0.01");
  list.set(options, "fixed_rotation_centre", "false");
  EXPECT_DOUBLE_EQ(options.loop.capture_distance, 0.004);
  EXPECT_DOUBLE_EQ(options.revisit.capture_distance, 0.005);
  EXPECT_DOUBLE_EQ(options.sequential.capture_distance, RegistrationOptions{}.capture_distance);
  EXPECT_EQ(options.revolution_search.stride, 2);
  EXPECT_DOUBLE_EQ(options.rotation_centre.half_range, 0.01);
  EXPECT_FALSE(options.fixed_rotation_centre);
}

TEST(ReconstructorOptions, TheReconstructorRefusesABadValueNamingIt) {
  ReconstructorOptions options;
  options.loop.capture_distance = -0.001;
  EXPECT_EQ(constructionError(options),
            "ReconstructorOptions.loop_capture_distance = -0.001 m, expected > 0 m");
  options = ReconstructorOptions{};
  options.min_contact_pixels = 0;
  EXPECT_EQ(constructionError(options),
            "ReconstructorOptions.min_contact_pixels = 0, expected >= 1");
  options = ReconstructorOptions{};
  options.revolution_search.min_transmission = 1.5;
  EXPECT_EQ(constructionError(options),
            "ReconstructorOptions.revolution_search_min_transmission = 1.5, expected in (0, 1]");
  options = ReconstructorOptions{};
  options.rotation_centre.step = 0.0;
  EXPECT_EQ(constructionError(options),
            "ReconstructorOptions.rotation_centre_step = 0 m, expected > 0 m");
  EXPECT_EQ(constructionError(ReconstructorOptions{}), "");
}

}  // namespace
}  // namespace tactex::estimation
