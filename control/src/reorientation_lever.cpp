#include "reorientation_lever.hpp"

#include "tactex/control/grasp_width.hpp"

namespace tactex::control::detail {

MapLever leverFromMaps(const robot::GripperModel& model, const robot::SensorFrame& frame) {
  MapLever result;
  result.lever = measuredHalfSeparation(model, frame);
  if (!result.lever) return result;
  for (const robot::TactileMap& map : frame.tactile) {
    // The same pixel measuredHalfSeparation takes as the contact.
    Eigen::Index row = 0;
    Eigen::Index column = 0;
    map.depth.maxCoeff(&row, &column);
    if (row == 0 || row == map.depth.rows() - 1) result.on_rim = true;
  }
  return result;
}

}  // namespace tactex::control::detail
