// Private to tactex::control: the rolling lever the reorientation execution may trust from one
// reading's tactile maps. measuredHalfSeparation takes each contact at its map's deepest pixel;
// when that pixel lies on the map's first or last row around the roller, the contact may sit
// beyond the window, farther round the roller, where the lever is larger (sum(d) / sum(cos phi)
// grows as phi does): the measurement is then only a lower bound.
#pragma once

#include <optional>

#include "tactex/robot/gripper_model.hpp"
#include "tactex/robot/sensor_frame.hpp"

namespace tactex::control::detail {

struct MapLever {
  std::optional<double> lever;  // m, measuredHalfSeparation's value
  bool on_rim = false;          // a deepest pixel lies on its map's first or last row
  // The lever, when the maps measure it with both contacts inside their windows.
  [[nodiscard]] std::optional<double> trusted() const { return on_rim ? std::nullopt : lever; }
};

[[nodiscard]] MapLever leverFromMaps(const robot::GripperModel& model,
                                     const robot::SensorFrame& frame);

}  // namespace tactex::control::detail
