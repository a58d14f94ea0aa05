// The control library's surface-press pitch change against the Simbody world: pitching the
// rollers with the object free drags it along by torsional friction (what the no-slip model's
// pitch_drags_object = true predicts); the same pitch change done by
// changePitchWithSurfacePress (lower until the finger compliance shows contact, pitch while
// pressed, lift) leaves the object's orientation nearly unchanged. The test reads the true
// orientation through the oracle; the procedure sees only the grasper's readings.
//
// The press is a firm one: the flange is position-controlled, so a hand held still after
// contact leaves the object resting on the surface with little force, and the cylinder
// rollers' line contacts twist it about the grasp axis, tipping it about a bottom edge (with
// the default hold-still press: 11.8 degrees of the free 28.7, whatever the table's friction).
// Descending on while it pitches slides the object up between the rollers, so it presses on
// the surface with their sliding friction (1.0 degree).
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "control/tapered_box.hpp"
#include "simbody/simbody_test_support.hpp"
#include "tactex/control/surface_press.hpp"
#include "tactex/geometry/so3.hpp"
#include "tactex/sim/simbody_world.hpp"

namespace tactex::control {
namespace {

constexpr double kDegPerRad = 57.29577951308232;
constexpr double kTargetPitch = 0.5;  // rad, from pitch 0
constexpr double kGap = 0.010;        // m from the object's bottom down to the table at the start
// 32 mm square at the bottom, 24 mm at the top, 30 mm tall: the sloping sides open the fingers
// by 8 / 30 = 0.27 mm per mm the table pushes the object up.
const Eigen::Vector2d kBottom(0.032, 0.032);
const Eigen::Vector2d kTop(0.024, 0.024);
constexpr double kHeight = 0.030;

std::unique_ptr<sim::SimbodyWorld> makeWorld() {
  const geometry::TriangleMesh mesh = testing::taperedBox(kBottom, kTop, kHeight, 10);
  sim::SimbodyWorldOptions options;
  options.initial_hand_height = kGap - mesh.bounds().min().z();
  sim::WorldConfig config;
  config.cell.plate->hole = robot::HoleContour::circle(0.03);
  return std::make_unique<sim::SimbodyWorld>(config, mesh, Eigen::Quaterniond::Identity(), options);
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

SurfacePressOptions firmPress() {
  SurfacePressOptions options;
  options.press_speed = 0.01;
  options.max_press_widening = 0.006;
  return options;
}

TEST(SimbodySurfacePress, PressedPitchChangeTurnsTheObjectFarLessThanAFreeOne) {
  const SurfacePressOptions press_options = firmPress();
  const auto clock_start = std::chrono::steady_clock::now();

  // Free: the same pitch change at the press's pitch rate, the hand held still.
  auto free_world = makeWorld();
  const Eigen::Isometry3d free_before = free_world->oracle().objectInHand();
  robot::JointRates rates;
  rates.pitch = {press_options.max_pitch_rate, press_options.max_pitch_rate};
  const sim::testing::TurnRecord free_turn =
      sim::testing::holdRates(free_world->grasper(), free_world->oracle(), rates,
                              kTargetPitch / press_options.max_pitch_rate, 0.01, true);
  const double free_angle =
      geometry::angularDistance(free_before.linear(), free_world->oracle().objectInHand().linear());
  const double free_pitch = free_world->grasper().latest().joints[robot::kLeftPitch];
  const double free_seconds = secondsSince(clock_start);

  // Pressed: the control procedure.
  auto pressed_world = makeWorld();
  const Eigen::Isometry3d pressed_before = pressed_world->oracle().objectInHand();
  const SurfacePressReport report =
      changePitchWithSurfacePress(pressed_world->grasper(), kTargetPitch, press_options);
  const Eigen::Isometry3d pressed_after = pressed_world->oracle().objectInHand();
  const double pressed_angle =
      geometry::angularDistance(pressed_before.linear(), pressed_after.linear());
  // Hand z points from the grasp centre toward the wrist: up, while the hand points down.
  const double slid_up = pressed_after.translation().z() - pressed_before.translation().z();

  std::printf(
      "pitch %.1f deg: free object turned %.2f deg (no-slip model %.2f deg), pressed %.2f deg; "
      "press lowered %.2f mm, fingers opened %.3f mm at contact, %.3f mm at most, %.1f s "
      "simulated, slid %.1f mm up in the hand; wall time free %.1f s, total %.1f s\n",
      kTargetPitch * kDegPerRad, free_angle * kDegPerRad, free_turn.predicted.x() * kDegPerRad,
      pressed_angle * kDegPerRad, report.lowered * 1e3, report.widening_at_contact * 1e3,
      report.max_widening * 1e3, report.seconds, slid_up * 1e3, free_seconds,
      secondsSince(clock_start));

  // Both reached the pitch.
  EXPECT_NEAR(free_pitch, kTargetPitch, 0.01);
  EXPECT_NEAR(report.pitch_after, kTargetPitch, press_options.pitch_tolerance);
  // Free: the object follows the pitch about the grasp axis as pitch_drags_object predicts,
  // less some torsional slip (the Simbody world's own test allows 20 %).
  EXPECT_NEAR(free_turn.actual.x(), free_turn.predicted.x(),
              0.2 * std::abs(free_turn.predicted.x()));
  EXPECT_NEAR(free_angle, std::abs(free_turn.actual.x()), 0.1 * free_angle);
  // The press found the table where it is: after the gap, plus the push-up that opens the
  // fingers by the contact threshold (slope of the sides), plus the detection lag of
  // contact_frames readings and at most a millimetre of gel and table indentation.
  const double slope = testing::wideningPerPushUp(kBottom.x(), kTop.x(), kHeight);
  EXPECT_GT(report.lowered, kGap);
  EXPECT_LT(report.lowered,
            kGap + press_options.contact_widening / slope +
                press_options.contact_frames * press_options.lowering_speed * press_options.period +
                0.001);
  // "Far less": under a fifth of the free turn (the margin the Simbody world's own press test
  // uses).
  EXPECT_LT(pressed_angle, free_angle / 5.0);
  // The firm press slides the object up in the hand by at most the hand's descent while it
  // pitched (press_speed for the press's seconds), and the grasp keeps it.
  EXPECT_GT(slid_up, 0.0);
  EXPECT_LT(slid_up, press_options.press_speed * report.seconds);
  std::array<bool, 2> touching{false, false};
  for (const sim::RollerContact& contact : pressed_world->rollerContacts())
    if (contact.normal_force > 0.0) touching[robot::index(contact.side)] = true;
  EXPECT_TRUE(touching[0] && touching[1]);
}

}  // namespace
}  // namespace tactex::control
