// Holding an object while the rollers turn it: the compliant fingers press only as hard as
// their setpoints lie inside their readings, so a lumpy object that narrows as it turns slips
// out of a grip whose setpoints stay where the grasp put them. Re-aiming the setpoints at every
// reading keeps the squeeze, as the real gripper's finger controller does.
#pragma once

#include "tactex/robot/roller_grasper.hpp"

namespace tactex::control {

// Sets each finger's setpoint `squeeze` (m) inside its latest reading. A finger that has lost
// the object follows its own reading inward, squeeze by squeeze, and stops where its roller's
// surface would reach the grasp centre (a contact off the sensor's arc shows no pixels, so a
// missing map alone cannot tell a lost object). Throws std::invalid_argument for a squeeze that
// is negative or not finite.
void holdGrip(robot::RollerGrasper& grasper, double squeeze);

}  // namespace tactex::control
