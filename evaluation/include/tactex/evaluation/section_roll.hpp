// EVALUATION code: rolls one section of an object in a simulated world, both rollers at the
// same rate, and keeps the simulator's ground truth beside what the gripper sensed. What
// `tactex sim roll` records and what `tactex evaluate reconstruction` reconstructs and judges.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <string>
#include <vector>

#include "tactex/robot/gripper_model.hpp"
#include "tactex/robot/sensor_frame.hpp"
#include "tactex/sim/canonical_objects.hpp"
#include "tactex/sim/kinematic_world.hpp"
#include "tactex/sim/simbody_world.hpp"
#include "tactex/sim/world_config.hpp"

namespace tactex::evaluation {

enum class RollWorld { kKinematic, kSimbody };

[[nodiscard]] const char* toString(RollWorld world);  // "kinematic", "simbody"
// Throws std::invalid_argument naming the text and the accepted names.
[[nodiscard]] RollWorld parseRollWorld(const std::string& text);

// Which simulator, with all of its settings.
struct RollWorldSettings {
  RollWorld kind = RollWorld::kKinematic;
  sim::WorldConfig config;           // noise, slip, frame period, seed (both worlds)
  sim::KinematicOptions kinematic;   // the kinematic world only
  sim::SimbodyWorldOptions simbody;  // the Simbody world only
};

struct SectionRollSpec {
  RollWorldSettings world;
  Eigen::Quaterniond object_in_hand = Eigen::Quaterniond::Identity();  // hand <- object at start
  double seconds = 4.0;     // simulated, rounded to whole frame periods (at least one frame)
  double roll_rate = 3.14;  // rad/s, both rollers
  // Finger setpoints re-aimed this far (m) inside their readings before every step, as a robot
  // holds what it rolls (control::holdGrip); 0 leaves them where the grasp put them, and a
  // lumpy object that narrows as it turns is then let go while the rollers spin on.
  double grip_squeeze = 0.005;

  // Throws std::invalid_argument naming the field: a duration or rate that is not a positive
  // finite number, a negative squeeze, or a world setting out of its range.
  void validate() const;
};

// Ground truth of a roll: only evaluation code reads it.
struct SectionRollTruth {
  std::vector<double> times;                      // s, per frame (the frames' time stamps)
  std::vector<Eigen::Isometry3d> object_in_hand;  // hand <- object after each frame
  // Every touched pixel of every frame, back-projected from the roller pose the frame's joints
  // give and placed in the object frame with the true pose (it carries the frame's depth
  // noise). Frame f's points are columns [contact_offsets[f], contact_offsets[f + 1]).
  Eigen::Matrix3Xd contacts;
  std::vector<Eigen::Index> contact_offsets;  // frames + 1 entries

  [[nodiscard]] Eigen::Matrix3Xd frameContacts(std::size_t frame) const;
};

struct SectionRoll {
  robot::GripperModel model;               // the gripper the frames were taken with
  std::vector<robot::SensorFrame> frames;  // what the robot side sees (empty with a sink)
  SectionRollTruth truth;
};

// Builds the world with the object of `task` in the grasp, commands the roll and steps it.
// Each frame goes to `sink` when one is given (a recorder streaming to disk), else into
// SectionRoll::frames. Throws std::invalid_argument as validate() does and as the worlds'
// constructors do (an object wider than the gripper opens, a mesh that is not closed).
[[nodiscard]] SectionRoll rollSection(
    const sim::InsertionTask& task, const SectionRollSpec& spec,
    const std::function<void(const robot::SensorFrame&)>& sink = nullptr);

}  // namespace tactex::evaluation
