// Frames the insertion nodes move between (GripperModel's conventions): the hand is the
// flange turned by the wrist about z, the sensing estimates hand <- object, the scorer's
// orientations are world <- object with the hole's insertion axis as world z.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "tactex/robot/object_sensing.hpp"
#include "tactex/robot/roller_grasper.hpp"
#include "tactex/robot/work_cell.hpp"

namespace tactex::nodes::detail {

// The contact half-separation as if both contacts lay on the grasp axis, from the finger
// readings alone (m): what a lever is when a contact sits off a sensor's arc. Not positive
// when the fingers have closed past the grasp centre.
double leverFromFingers(const robot::GripperModel& model, const robot::SensorFrame& frame);

// A finger lever below this (m) holds nothing: the canonical objects offer 4-25 mm, and
// control::holdGrip's innermost setpoint is a 1 mm lever, where an empty hand closes to.
constexpr double kLostLever = 0.002;

// Whether `frame` shows an empty hand: the fingers closed to a lever below kLostLever and no
// contact pixel on either roller (a contact off a sensor's arc shows no pixels, so empty maps
// alone do not say the object is gone).
bool holdsNothing(const robot::GripperModel& model, const robot::SensorFrame& frame);

// "the fingers are closed to a lever of L mm and neither roller shows contact", for the reason
// a node gives when holdsNothing says so.
std::string emptyHandText(const robot::GripperModel& model, const robot::SensorFrame& frame);

// World <- hand from the newest reading.
Eigen::Isometry3d worldFromHand(const robot::RollerGrasper& grasper);

// Flange <- object as the sensing estimates it now.
Eigen::Quaterniond flangeFromObject(const robot::RollerGrasper& grasper,
                                    const robot::ObjectSensing& sensing);

// The mean roller axis in the flange frame now (unit).
Eigen::Vector3d rollerAxisInFlange(const robot::SensorFrame& frame);

// Flange <- object that holds the object in `world_from_object` (scorer convention: hole
// axis = world z) relative to the plate, with the flange kept as it is now.
Eigen::Quaterniond flangeTargetForInsertion(const robot::RollerGrasper& grasper,
                                            const robot::HolePlate& plate,
                                            const Eigen::Quaterniond& world_from_object);

// Flange <- object closest to the current estimate that puts the section of
// `world_from_object` (the object axis it maps to world z) along the roller axis now.
Eigen::Quaterniond flangeTargetForExploration(const robot::RollerGrasper& grasper,
                                              const robot::ObjectSensing& sensing,
                                              const Eigen::Quaterniond& world_from_object);

}  // namespace tactex::nodes::detail
