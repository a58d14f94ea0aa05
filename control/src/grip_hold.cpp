#include "tactex/control/grip_hold.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tactex::control {

void holdGrip(robot::RollerGrasper& grasper, double squeeze) {
  if (!(std::isfinite(squeeze) && squeeze >= 0.0)) {
    throw std::invalid_argument("grip squeeze " + std::to_string(squeeze) +
                                " m: expected a finite value >= 0");
  }
  const robot::GripperModel& model = grasper.model();
  const double innermost =
      std::max(model.limits.finger_min, model.roller_radius + 1e-3 - model.finger_offset);
  const robot::SensorFrame& frame = grasper.latest();
  for (robot::Side side : robot::kBothSides) {
    const double reading = frame.joints[robot::fingerJoint(side)];
    grasper.commandFingerSetpoint(
        side, std::clamp(reading - squeeze, innermost, model.limits.finger_max));
  }
}

}  // namespace tactex::control
