#include <gtest/gtest.h>

#include "control/fake_grasper.hpp"
#include "tactex/control/insertion_motion.hpp"
#include "tactex/control/surface_press.hpp"

namespace tactex::control {
namespace {

TEST(SurfacePress, ChangesPitchOnlyWhileTheObjectRestsOnTheSurface) {
  testing::FakeGrasper grasper;
  grasper.surface_height = 0.05;  // object bottom starts 2 cm above it
  const SurfacePressOptions options;
  const double start_height = grasper.latest().flange_pose.translation().z();
  const SurfacePressReport report = changePitchWithSurfacePress(grasper, 0.8, options);
  EXPECT_NEAR(report.pitch_after, 0.8, options.pitch_tolerance);
  EXPECT_NEAR(grasper.latest().joints[robot::kLeftPitch], 0.8, options.pitch_tolerance);
  EXPECT_NEAR(grasper.latest().joints[robot::kRightPitch], 0.8, options.pitch_tolerance);
  EXPECT_EQ(grasper.pitch_moved_while_free, 0.0);
  EXPECT_NEAR(grasper.pitch_moved_while_pressed, 0.8, options.pitch_tolerance);
  // Contact was found about where the object meets the surface: the threshold's push-up plus
  // the lag of the moving mean over contact_frames readings.
  EXPECT_NEAR(report.lowered, 0.02 + options.contact_widening / grasper.finger_compliance,
              options.contact_frames * options.lowering_speed * options.period + 1e-9);
  EXPECT_GE(report.widening_at_contact, options.contact_widening);
  // The hand held still while pitching: the press stays what it was at contact, where the
  // last readings ran ahead of their mean by at most the mean's lag.
  EXPECT_LT(report.max_widening, options.contact_widening +
                                     options.contact_frames * grasper.finger_compliance *
                                         options.lowering_speed * options.period +
                                     1e-9);
  // Lifted back: the object is free again at the starting height.
  EXPECT_NEAR(grasper.latest().flange_pose.translation().z(), start_height,
              options.lowering_speed * options.period + 1e-9);
  EXPECT_EQ(grasper.push(grasper.latest().flange_pose.translation().z()), 0.0);
}

TEST(SurfacePress, ACreepingPressStopsAtTheWideningCap) {
  testing::FakeGrasper grasper;
  grasper.surface_height = 0.05;
  SurfacePressOptions options;
  options.press_speed = 0.005;
  const double start_height = grasper.latest().flange_pose.translation().z();
  const SurfacePressReport report = changePitchWithSurfacePress(grasper, 0.8, options);
  EXPECT_NEAR(report.pitch_after, 0.8, options.pitch_tolerance);
  EXPECT_EQ(grasper.pitch_moved_while_free, 0.0);
  // 0.8 rad at 0.5 rad/s is 1.6 s, 8 mm of creep: more than the cap's 2 mm / 0.3 = 6.7 mm of
  // push-up, so the hand stopped there (plus the mean's lag over contact_frames readings).
  EXPECT_GT(report.max_widening, options.max_press_widening);
  EXPECT_LT(report.max_widening, options.max_press_widening +
                                     options.contact_frames * grasper.finger_compliance *
                                         options.press_speed * options.period +
                                     1e-9);
  EXPECT_NEAR(grasper.latest().flange_pose.translation().z(), start_height,
              options.lowering_speed * options.period + 1e-9);
}

// A prism gripped on parallel faces: the surface pushes it up without opening the fingers, and
// the arm stops at its force limit. The stopped hand is the contact.
TEST(SurfacePress, AHandStoppedByTheSurfaceIsAContactWithoutWidening) {
  testing::FakeGrasper grasper;
  grasper.surface_height = 0.05;  // object bottom starts 2 cm above it
  grasper.finger_compliance = 0.0;
  grasper.stall_push = 0.001;
  const SurfacePressOptions options;
  const double start_height = grasper.latest().flange_pose.translation().z();
  const SurfacePressReport report = changePitchWithSurfacePress(grasper, 0.8, options);
  EXPECT_EQ(report.result, SurfacePressResult::kPitchChanged) << report.reason;
  EXPECT_TRUE(report.contact_by_stall);
  EXPECT_NE(report.reason.find("hand stopped"), std::string::npos) << report.reason;
  EXPECT_EQ(report.widening_at_contact, 0.0);
  // The arm stops 1 mm into the push; the stall is seen within contact_frames readings.
  EXPECT_NEAR(report.lowered, 0.021,
              options.contact_frames * options.lowering_speed * options.period + 1e-9);
  EXPECT_EQ(grasper.pitch_moved_while_free, 0.0);
  EXPECT_NEAR(grasper.pitch_moved_while_pressed, 0.8, options.pitch_tolerance);
  EXPECT_NEAR(grasper.latest().flange_pose.translation().z(), start_height,
              options.lowering_speed * options.period + 1e-9);
}

TEST(SurfacePress, NoSurfaceWithinReachIsAFailureAndTheHandComesBack) {
  testing::FakeGrasper grasper;
  grasper.surface_height = -1.0;
  SurfacePressOptions options;
  options.max_lowering = 0.03;
  const double start_height = grasper.latest().flange_pose.translation().z();
  const SurfacePressReport report = changePitchWithSurfacePress(grasper, 0.5, options);
  EXPECT_EQ(report.result, SurfacePressResult::kNoContact) << report.reason;
  EXPECT_NE(report.reason.find("no contact"), std::string::npos) << report.reason;
  EXPECT_GT(report.lowered, options.max_lowering);
  EXPECT_EQ(grasper.pitch_moved_while_free, 0.0);
  EXPECT_NEAR(grasper.latest().flange_pose.translation().z(), start_height, 2e-4);
}

TEST(SurfacePress, RejectsATargetOutsideThePitchLimits) {
  testing::FakeGrasper grasper;
  EXPECT_THROW(changePitchWithSurfacePress(grasper, 2.0), std::invalid_argument);
}

TEST(Insertion, AFittingObjectGoesThrough) {
  testing::FakeGrasper grasper;
  grasper.surface_height = -1.0;  // nothing in the way: the hole is wide enough
  const InsertionOutcome outcome = insertAlongAxis(grasper, 0.04);
  EXPECT_TRUE(outcome.success()) << outcome.reason;
  EXPECT_GE(outcome.descended, 0.04);
  EXPECT_LT(outcome.descended, 0.04 + 0.005 * 0.01 + 1e-9);
}

TEST(Insertion, AnObjectAgainstThePlateJamsWithTheReason) {
  testing::FakeGrasper grasper;
  grasper.surface_height = 0.06;  // the plate's top, 1 cm below the object
  const InsertionOptions options;
  const InsertionOutcome outcome = insertAlongAxis(grasper, 0.05, options);
  EXPECT_EQ(outcome.result, InsertionResult::kJammed) << outcome.reason;
  EXPECT_NE(outcome.reason.find("jammed"), std::string::npos);
  // It stops right after the mean widening of the last jam_frames readings passes the
  // threshold: contact at 1 cm plus the push-up the threshold stands for, plus the mean's lag.
  EXPECT_NEAR(outcome.descended, 0.01 + options.jam_widening / grasper.finger_compliance,
              options.jam_frames * options.speed * options.period + 1e-9);
}

TEST(Insertion, AStiffJamIsReportedAsNoProgress) {
  testing::FakeGrasper grasper;
  grasper.surface_height = 0.06;
  grasper.stall_push = 0.001;  // the arm stops long before the fingers open 1.5 mm
  const InsertionOutcome outcome = insertAlongAxis(grasper, 0.05);
  EXPECT_EQ(outcome.result, InsertionResult::kNoProgress) << outcome.reason;
  EXPECT_NE(outcome.reason.find("no progress"), std::string::npos);
}

TEST(Insertion, RejectsBadInput) {
  testing::FakeGrasper grasper;
  EXPECT_THROW((void)insertAlongAxis(grasper, 0.0), std::invalid_argument);
  InsertionOptions options;
  options.axis = Eigen::Vector3d(0, 0, -2);
  EXPECT_THROW((void)insertAlongAxis(grasper, 0.01, options), std::invalid_argument);
}

}  // namespace
}  // namespace tactex::control
