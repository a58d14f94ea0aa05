#include "tactex/sim/world_config.hpp"

namespace tactex::sim {
namespace {

constexpr double kHalfDegree = 0.5 * 3.14159265358979323846 / 180.0;

}  // namespace

const robot::ParameterList<SlipModel>& SlipModel::parameters() {
  using robot::ValueRange;
  static const robot::ParameterList<SlipModel> list = [] {
    robot::ParameterList<SlipModel> built("WorldConfig.slip");
    built
        .real("fraction", &SlipModel::fraction, "", ValueRange::closed(0.0, 1.0),
              "share of the commanded roll that does not reach the object")
        .real("noise_sigma", &SlipModel::noise_sigma, "", ValueRange::nonNegative(),
              "relative standard deviation of the transmitted share, drawn per frame")
        .real("variation", &SlipModel::variation, "", ValueRange::closed(0.0, 1.0),
              "kinematic world: relative amplitude of each contact's slip around fraction, "
              "driven by the normal force at the contact (the gel's stiffness varies once "
              "around its roller); 0.3 keeps the slip within 0.7..1.3 times fraction")
        .real("rolling_ratio_error", &SlipModel::rolling_ratio_error, "",
              ValueRange::closed(-0.5, 0.5),
              "kinematic world: e, the object's rolling rate is (1 + e) times the model's "
              "r / (2 d) (the gel's effective radius differs from the nominal one)");
    return built;
  }();
  return list;
}

void SlipModel::validate() const {
  parameters().validate(*this);
  // The slip of a contact peaks at fraction * (1 + variation): beyond 1 the object would be
  // driven backwards, which no slip does.
  if (fraction * (1.0 + variation) > 1.0) {
    throw robot::InvalidParameter(
        "WorldConfig.slip.variation = " + robot::formatParameterValue(variation) +
        " with fraction = " + robot::formatParameterValue(fraction) +
        ", expected fraction * (1 + variation) <= 1 (a contact cannot lose more than the roll)");
  }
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
              "time between two sensor readings")
        .real("revolute_encoder_noise_sigma", &WorldConfig::revolute_encoder_noise_sigma, "rad",
              ValueRange::nonNegative(),
              "kinematic world: further noise of each revolute reading (wrist, pitches, rolls), "
              "independent of encoder_noise_sigma; the fingers keep encoder_noise_sigma")
        .real("axial_wobble", &WorldConfig::axial_wobble, "m", ValueRange::closed(0.0, 0.01),
              "kinematic world: amplitude of the object's oscillation along the roller axes, "
              "once per revolution of its in-hand rotation")
        .real("contact_dropout", &WorldConfig::contact_dropout, "", ValueRange::closed(0.0, 1.0),
              "kinematic world: probability per frame and roller that the roller's map reports "
              "no contact");
    return built;
  }();
  return list;
}

void WorldConfig::validate() const {
  gripper.validate();
  slip.validate();
  parameters().validate(*this);
}

const std::vector<std::string>& WorldConfig::mismatchPresets() {
  static const std::vector<std::string> names{"none", "realistic"};
  return names;
}

WorldConfig WorldConfig::withMismatch(const std::string& preset) const {
  if (preset == "realistic") return withRealisticMismatch();
  if (preset != "none") {
    throw robot::InvalidParameter("WorldConfig mismatch preset '" + preset +
                                  "' is unknown, known: none, realistic");
  }
  WorldConfig config = *this;
  config.slip.variation = 0.0;
  config.slip.rolling_ratio_error = 0.0;
  config.revolute_encoder_noise_sigma = 0.0;
  config.axial_wobble = 0.0;
  config.contact_dropout = 0.0;
  return config;
}

WorldConfig WorldConfig::withRealisticMismatch() const {
  WorldConfig config = *this;
  config.slip.fraction = 0.1;
  config.slip.variation = 0.3;
  config.slip.rolling_ratio_error = 0.03;
  config.revolute_encoder_noise_sigma = kHalfDegree;
  config.axial_wobble = 0.0005;
  config.contact_dropout = 0.02;
  return config;
}

bool WorldConfig::hasKinematicMismatch() const {
  return slip.variation != 0.0 || slip.rolling_ratio_error != 0.0 ||
         revolute_encoder_noise_sigma != 0.0 || axial_wobble != 0.0 || contact_dropout != 0.0;
}

void WorldConfig::requireNoKinematicMismatch(const std::string& world) const {
  struct Setting {
    const char* name;
    double value;
  };
  const Setting settings[] = {{"slip.variation", slip.variation},
                              {"slip.rolling_ratio_error", slip.rolling_ratio_error},
                              {"revolute_encoder_noise_sigma", revolute_encoder_noise_sigma},
                              {"axial_wobble", axial_wobble},
                              {"contact_dropout", contact_dropout}};
  for (const Setting& setting : settings) {
    if (setting.value != 0.0) {
      throw robot::InvalidParameter("WorldConfig." + std::string(setting.name) + " = " +
                                    robot::formatParameterValue(setting.value) +
                                    ", expected 0 in " + world + " (a kinematic world mismatch)");
    }
  }
}

}  // namespace tactex::sim
