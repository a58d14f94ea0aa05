// Pitch changes with a surface press (extrinsic dexterity): lower the hand until the object
// rests lightly on the support surface, change the roller pitch while it is held there, lift.
// Contact is detected from the finger compliance in the joint readings: when the surface
// pushes the object up between the rollers the compliant fingers open a little (an object
// whose grasped width grows below the contacts: a taper, a rounded end held above its widest
// section) or close a little (one held below its widest section); either change of the
// opening by contact_widening counts. A prism gripped on parallel faces slides up without
// moving the fingers until the arm stops at its force limit, so a hand that stops descending
// (the flange going down by less than half the commanded speed over contact_frames readings)
// is resting too. Lowering ends within 2 max_lowering / lowering_speed seconds whatever the
// readings.
//
// While the pitch changes the hand holds still by default. The sloping sides that let the
// fingers feel the surface also keep the press: the finger springs push the object down onto
// the surface with N tan(slope) per side, a force that does not relax the way the grasp's
// friction does (it creeps). Creeping down while pitching shares the rollers' friction between
// the press and the twist unpredictably (README, "Control notes"); press_speed is kept for a
// hand that must hold a press against a relaxing contact.
//
// Heights are world z of the flange; widenings are the summed opening of both fingers (m)
// relative to their mean over the rest readings taken before lowering (negative when they
// closed); max_widening and the caps compare its size.
#pragma once

#include <memory>
#include <string>

#include "tactex/control/motion_status.hpp"
#include "tactex/robot/parameter_list.hpp"
#include "tactex/robot/roller_grasper.hpp"

namespace tactex::control {

struct SurfacePressOptions {
  double lowering_speed = 0.01;      // m/s, down to the surface and back up
  double contact_widening = 0.4e-3;  // m of summed finger opening that means "resting"
  double max_lowering = 0.15;        // m; no contact by then is a failure
  double pitch_tolerance = 0.003;    // rad
  double pitch_gain = 8.0;           // 1/s, proportional pitch servo, capped at the rate limit
  double max_pitch_time = 5.0;       // s
  double period = 0.01;              // s per grasper step (one tick)
  // Readings averaged for the finger opening at rest, and readings whose mean widening must
  // pass contact_widening: encoder noise must not fake a contact.
  int rest_frames = 10;
  int contact_frames = 5;
  double press_speed = 0.0;           // m/s the hand keeps descending while the pitch changes
  double max_pitch_rate = 0.5;        // rad/s while pressed: less shear on the gel
  double max_press_widening = 0.002;  // m; above this the hand stops descending

  static const robot::ParameterList<SurfacePressOptions>& parameters();
  // Throws robot::InvalidParameter naming the field; max_press_widening must exceed
  // contact_widening.
  void validate() const;
};

enum class SurfacePressResult {
  kRunning,          // not finished
  kPitchChanged,     // pitched while pressed and lifted back
  kNoContact,        // no surface within max_lowering (or its time bound); lifted back
  kPitchNotSettled,  // the pitch did not settle within max_pitch_time; lifted back
  kHalted,           // stopped by halt() where it was
};

struct SurfacePressReport {
  SurfacePressResult result = SurfacePressResult::kRunning;
  std::string reason;                // one line with the numbers
  double lowered = 0.0;              // m the flange went down before contact (or giving up)
  double widening_at_contact = 0.0;  // m
  bool contact_by_stall = false;     // contact was the hand stopping, not the fingers opening
  double max_widening = 0.0;         // m while pitching (how hard it pressed)
  double pitch_before = 0.0;         // rad, mean of both rollers
  double pitch_after = 0.0;          // rad, mean of both rollers when the pitching ended
  double seconds = 0.0;              // s of grasper steps
  [[nodiscard]] bool success() const { return result == SurfacePressResult::kPitchChanged; }
};

// The press as a state machine, one grasper step per tick: rest (rest_frames readings of the
// finger opening), lower until contact, pitch while pressed, lift back to the starting height.
// A failure (no contact, pitch not settled) lifts back before it is reported.
class SurfacePressMotion {
 public:
  SurfacePressMotion();
  ~SurfacePressMotion();
  SurfacePressMotion(SurfacePressMotion&&) noexcept;
  SurfacePressMotion& operator=(SurfacePressMotion&&) noexcept;

  // Commands zero joint rates and flange twist and notes where the hand is (no step). Throws
  // std::invalid_argument for a target outside the pitch limits and robot::InvalidParameter
  // for bad options; the motion is then unchanged. `grasper` must outlive the motion.
  void start(robot::RollerGrasper& grasper, double target_pitch,
             const SurfacePressOptions& options = {});

  // Advances by one control period: at most one grasper.step(options.period). Ticking a
  // finished motion changes nothing and returns its final status; throws std::logic_error
  // before start.
  MotionStatus tick();

  // Stops a running motion at once: zero joint rates and zero flange twist are commanded
  // before halt() returns, and the hand stays where it is (on the surface, if it was there).
  // Does nothing to a motion that is not running.
  void halt();

  [[nodiscard]] MotionStatus status() const;
  [[nodiscard]] const SurfacePressReport& report() const;
  // True while the rollers pitch with the object held on the surface (the object does not
  // follow the pitch then).
  [[nodiscard]] bool pitching() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The whole sequence at once: start, then tick until finished. Throws like start; a press
// that finds no surface or does not settle is reported in the result, not thrown.
SurfacePressReport changePitchWithSurfacePress(robot::RollerGrasper& grasper, double target_pitch,
                                               const SurfacePressOptions& options = {});

}  // namespace tactex::control
