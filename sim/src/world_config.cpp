#include "tactex/sim/world_config.hpp"

namespace tactex::sim {

const robot::ParameterList<SlipModel>& SlipModel::parameters() {
  using robot::ValueRange;
  static const robot::ParameterList<SlipModel> list = [] {
    robot::ParameterList<SlipModel> built("WorldConfig.slip");
    built
        .real("fraction", &SlipModel::fraction, "", ValueRange::closed(0.0, 1.0),
              "share of the commanded roll that does not reach the object")
        .real("noise_sigma", &SlipModel::noise_sigma, "", ValueRange::nonNegative(),
              "relative standard deviation of the transmitted share, drawn per frame");
    return built;
  }();
  return list;
}

void SlipModel::validate() const {
  parameters().validate(*this);
}

const robot::ParameterList<WorldConfig>& WorldConfig::parameters() {
  using robot::ValueRange;
  static const robot::ParameterList<WorldConfig> list = [] {
    robot::ParameterList<WorldConfig> built("WorldConfig");
    built
        .real("encoder_noise_sigma", &WorldConfig::encoder_noise_sigma, "",
              ValueRange::nonNegative(),
              "standard deviation of each joint reading's noise, in rad for the revolute "
              "joints and m for the fingers")
        .real("depth_noise_sigma", &WorldConfig::depth_noise_sigma, "m", ValueRange::nonNegative(),
              "standard deviation of each tactile pixel's depth noise")
        .real("frame_period", &WorldConfig::frame_period, "s", ValueRange::positive(),
              "time between two sensor readings");
    return built;
  }();
  return list;
}

void WorldConfig::validate() const {
  gripper.validate();
  slip.validate();
  parameters().validate(*this);
}

}  // namespace tactex::sim
