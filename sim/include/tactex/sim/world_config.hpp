// Settings shared by both simulated worlds (Simbody dynamics and the kinematic mode).
#pragma once

#include <cstdint>

#include "tactex/robot/gripper_model.hpp"
#include "tactex/robot/parameter_list.hpp"
#include "tactex/robot/work_cell.hpp"

namespace tactex::sim {

struct SlipModel {
  double fraction = 0.0;     // share of the commanded roll not transmitted to the object
  double noise_sigma = 0.0;  // relative std-dev of the transmitted share, per frame

  // Both fields with their unit, range and meaning; messages name them as
  // "WorldConfig.slip.<field>", where a user sets them.
  static const robot::ParameterList<SlipModel>& parameters();
  void validate() const;  // throws robot::InvalidParameter naming the field
};

struct WorldConfig {
  robot::GripperModel gripper;
  robot::WorkCell cell = robot::WorkCell::standard();  // both worlds need its support surface
  SlipModel slip;
  double encoder_noise_sigma = 1e-4;  // rad (revolute) or m (prismatic), per reading
  double depth_noise_sigma = 0.0;     // m, i.i.d. per tactile pixel
  double frame_period = 0.01;         // s between readings
  std::uint64_t seed = 1;             // every random draw of the world comes from this

  // The scalar fields above (the noise sigmas and the frame period). The seed is not listed:
  // it is 64 bits wide, beyond the list's integers; the gripper, the work cell and the slip
  // model are structures with their own checks.
  static const robot::ParameterList<WorldConfig>& parameters();
  // Throws std::invalid_argument naming the field: robot::InvalidParameter for a listed field
  // or a slip field, the gripper model's own message for a bad gripper. What a world needs of
  // the work cell (a support surface, a plate) its constructor checks.
  void validate() const;
};

}  // namespace tactex::sim
