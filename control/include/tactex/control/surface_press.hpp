// Pitch changes with a surface press (extrinsic dexterity): lower the hand until the object
// rests lightly on the support surface, change the roller pitch while it is held there, lift.
// Contact is detected from the finger compliance in the joint readings: when the surface
// pushes the object up between the rollers the compliant fingers open a little. That needs an
// object whose grasped width grows below the contacts (a taper, a rounded end held above its
// widest section); a prism gripped on parallel faces slides up without opening the fingers.
//
// While the pitch changes the hand holds still by default. The sloping sides that let the
// fingers feel the surface also keep the press: the finger springs push the object down onto
// the surface with N tan(slope) per side, a force that does not relax the way the grasp's
// friction does (it creeps). Measured in the Simbody world with a tapered box pitched 28.6
// degrees: held still it turned 1.3-1.5 degrees at any pitch rate from 0.25 to 1.57 rad/s;
// creeping down at 2.5-20 mm/s while pitching turned it 3-24 degrees, the steady slip sharing
// the rollers' friction between the press and the twist unpredictably. press_speed is kept for
// a hand that must hold a press against a relaxing contact.
#pragma once

#include "tactex/robot/roller_grasper.hpp"

namespace tactex::control {

struct SurfacePressOptions {
  double lowering_speed = 0.01;      // m/s
  double contact_widening = 0.4e-3;  // m of summed finger opening that means "resting"
  double max_lowering = 0.15;        // m; no contact by then is an error
  double pitch_tolerance = 0.003;    // rad
  double pitch_gain = 8.0;           // 1/s, proportional pitch servo, capped at the rate limit
  double max_pitch_time = 5.0;       // s
  double period = 0.01;              // s per grasper step
  // Readings averaged for the finger opening at rest, and readings whose mean widening must
  // pass contact_widening: encoder noise must not fake a contact.
  int rest_frames = 10;
  int contact_frames = 5;
  double press_speed = 0.0;           // m/s the hand keeps descending while the pitch changes
  double max_pitch_rate = 0.5;        // rad/s while pressed: less shear on the gel
  double max_press_widening = 0.002;  // m; above this the hand stops descending
};

struct SurfacePressReport {
  double lowered = 0.0;              // m the flange went down before contact
  double widening_at_contact = 0.0;  // m
  double max_widening = 0.0;         // m while pitching (how hard it pressed)
  double pitch_before = 0.0;         // rad, mean
  double pitch_after = 0.0;          // rad, mean
  double seconds = 0.0;
};

// Runs the whole press-pitch-lift sequence on `grasper`. Throws std::invalid_argument for a
// target outside the pitch limits or bad options, std::runtime_error when no contact is found
// within max_lowering or the pitch does not settle in max_pitch_time (the hand is stopped and
// lifted back first).
SurfacePressReport changePitchWithSurfacePress(robot::RollerGrasper& grasper, double target_pitch,
                                               const SurfacePressOptions& options = {});

}  // namespace tactex::control
