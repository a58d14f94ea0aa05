// Settings shared by both simulated worlds (Simbody dynamics and the kinematic mode).
#pragma once

#include <cstdint>

#include "tactex/robot/gripper_model.hpp"
#include "tactex/robot/work_cell.hpp"

namespace tactex::sim {

struct SlipModel {
  double fraction = 0.0;     // share of the commanded roll not transmitted to the object
  double noise_sigma = 0.0;  // relative std-dev of the transmitted share, per frame
};

struct WorldConfig {
  robot::GripperModel gripper;
  robot::WorkCell cell = robot::WorkCell::standard();  // both worlds need its support surface
  SlipModel slip;
  double encoder_noise_sigma = 1e-4;  // rad (revolute) or m (prismatic), per reading
  double depth_noise_sigma = 0.0;     // m, i.i.d. per tactile pixel
  double frame_period = 0.01;         // s between readings
  std::uint64_t seed = 1;             // every random draw of the world comes from this
};

}  // namespace tactex::sim
