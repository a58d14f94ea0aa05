// Every control options struct a user sets from a tree or the command line describes itself:
// each scalar field listed once, the defaults valid, and a bad value refused with the owner,
// field, value, unit and expected range in the message.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "tactex/control/approach_planner.hpp"
#include "tactex/control/insertion_clearance.hpp"
#include "tactex/control/insertion_motion.hpp"
#include "tactex/control/plan_tracker.hpp"
#include "tactex/control/reorientation_execution.hpp"
#include "tactex/control/reorientation_planner.hpp"
#include "tactex/control/surface_press.hpp"
#include "tactex/control/velocity_controller.hpp"

namespace tactex::control {
namespace {

std::string messageOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const robot::InvalidParameter& error) {
    return error.what();
  }
  return "";
}

TEST(TrajectoryOptionsParameters, DefaultsValidateAndBadValuesAreNamed) {
  const TrajectoryOptions defaults;
  EXPECT_NO_THROW(defaults.validate());
  EXPECT_EQ(TrajectoryOptions::parameters().names(),
            (std::vector<std::string>{"intervals", "max_duration", "min_interval", "rate_margin",
                                      "time_weight", "effort_weight", "pitch_change_weight",
                                      "pitch_change_smoothing", "constraint_tolerance",
                                      "terminal_tolerance", "max_iterations"}));
  TrajectoryOptions options;
  options.max_duration = -1.0;
  EXPECT_EQ(messageOf([&] { options.validate(); }),
            "TrajectoryOptions.max_duration = -1 s, expected > 0 s");
  EXPECT_EQ(messageOf([&] { ReorientationPlanner(robot::GripperModel{}, options); }),
            "TrajectoryOptions.max_duration = -1 s, expected > 0 s");
  options = TrajectoryOptions{};
  options.min_interval = 0.5;  // 40 intervals of at least 0.5 s cannot fit in 10 s
  EXPECT_EQ(messageOf([&] { options.validate(); }),
            "TrajectoryOptions.min_interval = 0.5 s, expected below max_duration / intervals = "
            "0.25 s");
  options = TrajectoryOptions{};
  TrajectoryOptions::parameters().set(options, "intervals", "20");
  EXPECT_EQ(options.intervals, 20);
}

TEST(ApproachOptionsParameters, DefaultsValidateAndThePlannerIsAChoice) {
  const ApproachOptions defaults;
  EXPECT_NO_THROW(defaults.validate());
  EXPECT_EQ(ApproachOptions::parameters().names(),
            (std::vector<std::string>{"planner", "time_limit", "simplify", "clearance_margin"}));
  EXPECT_EQ(ApproachOptions::parameters().info("planner").choices, approachPlannerNames());
  EXPECT_EQ(ApproachOptions::parameters().info("planner").default_text, "RRTConnect");
  ApproachOptions options;
  options.planner = "Dijkstra";
  std::string expected = "ApproachOptions.planner = 'Dijkstra', expected one of: ";
  for (const std::string& name : approachPlannerNames())
    expected += name + (name == approachPlannerNames().back() ? "" : ", ");
  EXPECT_EQ(messageOf([&] { options.validate(); }), expected);
  options = ApproachOptions{};
  options.workspace = Eigen::AlignedBox3d();  // empty
  EXPECT_NE(messageOf([&] { options.validate(); }).find("ApproachOptions.workspace"),
            std::string::npos);
}

TEST(SurfacePressOptionsParameters, DefaultsValidateAndBadValuesAreNamed) {
  const SurfacePressOptions defaults;
  EXPECT_NO_THROW(defaults.validate());
  EXPECT_EQ(SurfacePressOptions::parameters().names(),
            (std::vector<std::string>{"lowering_speed", "contact_widening", "max_lowering",
                                      "pitch_tolerance", "pitch_gain", "max_pitch_time", "period",
                                      "rest_frames", "contact_frames", "press_speed",
                                      "max_pitch_rate", "max_press_widening"}));
  SurfacePressOptions options;
  options.rest_frames = 0;
  EXPECT_EQ(messageOf([&] { options.validate(); }),
            "SurfacePressOptions.rest_frames = 0, expected >= 1");
  options = SurfacePressOptions{};
  options.max_press_widening = 0.0003;
  EXPECT_EQ(messageOf([&] { options.validate(); }),
            "SurfacePressOptions.max_press_widening = 0.0003 m, expected above contact_widening "
            "= 0.0004 m");
  options = SurfacePressOptions{};
  options.press_speed = 0.0;  // holding still is allowed
  EXPECT_NO_THROW(options.validate());
}

TEST(InsertionOptionsParameters, DefaultsValidateAndBadValuesAreNamed) {
  const InsertionOptions defaults;
  EXPECT_NO_THROW(defaults.validate());
  EXPECT_EQ(InsertionOptions::parameters().names(),
            (std::vector<std::string>{"speed", "jam_widening", "stall_window", "min_progress",
                                      "period", "max_time", "rest_frames", "jam_frames"}));
  InsertionOptions options;
  options.speed = 0.0;
  EXPECT_EQ(messageOf([&] { options.validate(); }),
            "InsertionOptions.speed = 0 m/s, expected > 0 m/s");
  options = InsertionOptions{};
  options.axis = Eigen::Vector3d(0, 0, -2);
  EXPECT_EQ(messageOf([&] { options.validate(); }),
            "InsertionOptions.axis = (0, 0, -2), expected a finite unit vector");
}

TEST(PlanTrackerOptionsParameters, DefaultsValidateAndBadValuesAreNamed) {
  const PlanTrackerOptions defaults;
  EXPECT_NO_THROW(defaults.validate());
  EXPECT_EQ(PlanTrackerOptions::parameters().names(),
            (std::vector<std::string>{"feedback_gain", "replan_threshold", "pitch_gain"}));
  PlanTrackerOptions options;
  options.feedback_gain = -1.0;
  EXPECT_EQ(messageOf([&] { options.validate(); }),
            "PlanTrackerOptions.feedback_gain = -1 1/s, expected >= 0 1/s");
  options.feedback_gain = 0.0;  // pure feedforward is allowed
  EXPECT_NO_THROW(options.validate());
}

TEST(VelocityControllerOptionsParameters, DefaultsValidateAndBadValuesAreNamed) {
  const VelocityControllerOptions defaults;
  EXPECT_NO_THROW(defaults.validate());
  EXPECT_EQ(VelocityControllerOptions::parameters().names(),
            (std::vector<std::string>{"gain", "tolerance", "pitch_limit_horizon"}));
  VelocityControllerOptions options;
  options.tolerance = 0.0;
  EXPECT_EQ(messageOf([&] { options.validate(); }),
            "VelocityControllerOptions.tolerance = 0 rad, expected > 0 rad");
  EXPECT_EQ(
      messageOf([&] { VelocityController(GripperKinematics(robot::GripperModel{}), options); }),
      "VelocityControllerOptions.tolerance = 0 rad, expected > 0 rad");
}

TEST(ClearanceOptionsParameters, DefaultsValidateAndBadValuesAreNamed) {
  const ClearanceOptions defaults;
  EXPECT_NO_THROW(defaults.validate());
  EXPECT_EQ(ClearanceOptions::parameters().names(),
            (std::vector<std::string>{"sweep_step", "depth_resolution", "max_depth"}));
  ClearanceOptions options;
  options.sweep_step = -1.0;
  EXPECT_EQ(messageOf([&] { options.validate(); }),
            "ClearanceOptions.sweep_step = -1 m, expected > 0 m");
  options = ClearanceOptions{};
  options.max_depth = 1e-6;
  EXPECT_EQ(messageOf([&] { options.validate(); }),
            "ClearanceOptions.max_depth = 1e-06 m, expected above depth_resolution = 1e-05 m");
}

TEST(ReorientationExecutionOptionsParameters, DefaultsValidateAndThePressMustSettleTightly) {
  const ReorientationExecutionOptions defaults;
  EXPECT_NO_THROW(defaults.validate());
  EXPECT_EQ(ReorientationExecutionOptions::parameters().names(),
            (std::vector<std::string>{"period", "guessed_lever_turn"}));
  ReorientationExecutionOptions options;
  options.period = 0.0;
  EXPECT_EQ(messageOf([&] { options.validate(); }),
            "ReorientationExecutionOptions.period = 0 s, expected > 0 s");
  options = ReorientationExecutionOptions{};
  options.press.pitch_tolerance = 0.1;
  EXPECT_EQ(messageOf([&] { options.validate(); }),
            "SurfacePressOptions.pitch_tolerance = 0.1 rad, expected below the plan's press "
            "tolerance 0.05 rad");
  options = ReorientationExecutionOptions{};
  options.tracking.replan_threshold = 0.0;
  EXPECT_EQ(messageOf([&] { options.validate(); }),
            "PlanTrackerOptions.replan_threshold = 0 rad, expected > 0 rad");
}

}  // namespace
}  // namespace tactex::control
