// Settings shared by both simulated worlds (Simbody dynamics and the kinematic mode).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tactex/robot/gripper_model.hpp"
#include "tactex/robot/parameter_list.hpp"
#include "tactex/robot/work_cell.hpp"

namespace tactex::sim {

struct SlipModel {
  double fraction = 0.0;     // share of the commanded roll not transmitted to the object
  double noise_sigma = 0.0;  // relative std-dev of the transmitted share, per frame

  // Kinematic world only (its motion model is the one the estimator assumes, so these make
  // it depart from that assumption; the Simbody world's contacts slip by their own friction
  // and it refuses them). Both 0 by default: the world then turns the object exactly as before.
  //
  // Relative amplitude of each contact's slip around `fraction`: the slip at a contact is
  // fraction * (1 - variation * cos(roll angle - phase)), so 0.3 keeps it between 0.7 and 1.3
  // times the mean. What drives it is the normal force at the contact: a moulded gel is not
  // equally stiff all around its roller, the fingers hold the indentation, so the force at the
  // contact rises and falls once per roller revolution, and friction-limited creep falls as the
  // force rises. Linear in the stiffness change, so `fraction` stays the mean over a revolution.
  double variation = 0.0;
  // e: the rolling part of the object's rate is (1 + e) times the model's r / (2 d), as when the
  // gel's effective rolling radius under compression differs from the nominal roller radius.
  double rolling_ratio_error = 0.0;

  // Every field above with its unit, range and meaning; messages name them as
  // "WorldConfig.slip.<field>", where a user sets them.
  static const robot::ParameterList<SlipModel>& parameters();
  // Throws robot::InvalidParameter naming the field, also when a contact's slip could exceed
  // the whole roll (fraction * (1 + variation) > 1).
  void validate() const;
};

struct WorldConfig {
  robot::GripperModel gripper;
  robot::WorkCell cell = robot::WorkCell::standard();  // both worlds need its support surface
  SlipModel slip;
  double encoder_noise_sigma = 1e-4;  // rad (revolute) or m (prismatic), per reading
  double depth_noise_sigma = 0.0;     // m, i.i.d. per tactile pixel
  double frame_period = 0.01;         // s between readings
  std::uint64_t seed = 1;             // every random draw of the world comes from this

  // The kinematic world's further departures from what the estimator assumes, 0 (off) by
  // default; the Simbody world refuses them (see requireNoKinematicMismatch).
  //
  // rad, noise of each revolute reading (wrist, pitches, rolls) on top of encoder_noise_sigma,
  // drawn independently: a revolute reading's standard deviation is the root sum of squares of
  // the two, while the fingers keep encoder_noise_sigma (a roller's encoder at 0.5 degree would
  // otherwise put 8.7 mm of noise on the finger widths).
  double revolute_encoder_noise_sigma = 0.0;
  // m, amplitude of the object's oscillation along the roller axes (hand y) as it turns in the
  // hand, once per revolution of its in-hand rotation: an object that is not aligned with the
  // rollers walks back and forth along them, and its rotation centre with it.
  double axial_wobble = 0.0;
  // Probability per frame and roller that the roller's map reports no contact (an empty map):
  // a contact that comes and goes.
  double contact_dropout = 0.0;

  // The scalar fields above (the noise sigmas, the frame period and the mismatch fields). The
  // seed is not listed: it is 64 bits wide, beyond the list's integers; the gripper, the work
  // cell and the slip model are structures with their own checks.
  static const robot::ParameterList<WorldConfig>& parameters();
  // Throws std::invalid_argument naming the field: robot::InvalidParameter for a listed field
  // or a slip field, the gripper model's own message for a bad gripper. What a world needs of
  // the work cell (a support surface, a plate) its constructor checks.
  void validate() const;

  // The names withMismatch() takes: "none" and "realistic".
  static const std::vector<std::string>& mismatchPresets();
  // This configuration with the named mismatch level. "none" switches the kinematic mismatch
  // off (slip.fraction and slip.noise_sigma are kept); "realistic" is withRealisticMismatch().
  // Throws robot::InvalidParameter for another name, listing the known ones.
  [[nodiscard]] WorldConfig withMismatch(const std::string& preset) const;
  // This configuration with the level of a real gripper that issue 14 asks the estimator to
  // hold against: mean slip 0.1 (slip.fraction; set it afterwards for another mean) varying by
  // +-30% with the contact, a rolling-ratio error of +3%, 0.5 degree revolute encoder noise,
  // a 0.5 mm axial wobble and 2% of the maps without contact. The other fields are kept.
  [[nodiscard]] WorldConfig withRealisticMismatch() const;
  // True when any kinematic-only mismatch field is switched on.
  [[nodiscard]] bool hasKinematicMismatch() const;
  // Throws robot::InvalidParameter naming the first kinematic-only field that is switched on,
  // for a world (`world`, e.g. "the Simbody world") that does not model it.
  void requireNoKinematicMismatch(const std::string& world) const;
};

}  // namespace tactex::sim
