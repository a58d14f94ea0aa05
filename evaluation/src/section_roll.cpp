// EVALUATION code: reads the simulator's truth (see the header).
#include "tactex/evaluation/section_roll.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "tactex/control/grip_hold.hpp"

namespace tactex::evaluation {
namespace {

// Both simulators behind one pair of accessors, so the roll does not care which.
struct World {
  std::unique_ptr<sim::KinematicWorld> kinematic;
  std::unique_ptr<sim::SimbodyWorld> simbody;
  robot::RollerGrasper& grasper() { return kinematic ? kinematic->grasper() : simbody->grasper(); }
  const sim::Oracle& oracle() const { return kinematic ? kinematic->oracle() : simbody->oracle(); }
};

World makeWorld(const RollWorldSettings& settings, const sim::InsertionTask& task,
                const Eigen::Quaterniond& in_hand) {
  World world;
  if (settings.kind == RollWorld::kKinematic) {
    world.kinematic = std::make_unique<sim::KinematicWorld>(settings.config, settings.kinematic,
                                                            task.mesh, in_hand);
  } else {
    // The Simbody world builds the plate with its hole as a contact body.
    sim::WorldConfig with_hole = settings.config;
    with_hole.cell.plate->hole = task.hole;
    world.simbody =
        std::make_unique<sim::SimbodyWorld>(with_hole, task.mesh, in_hand, settings.simbody);
  }
  return world;
}

// Touched points of one frame in the object frame, placed with the true pose.
void appendContacts(const robot::SensorFrame& frame, const robot::GripperModel& model,
                    const Eigen::Isometry3d& object_from_hand, std::vector<Eigen::Vector3d>& out) {
  for (robot::Side side : robot::kBothSides) {
    const robot::TactileMap& map = frame.tactile[static_cast<std::size_t>(robot::index(side))];
    const Eigen::Isometry3d object_from_roller =
        object_from_hand * model.rollerFrame(side, frame.joints);
    for (int row = 0; row < map.depth.rows(); ++row) {
      for (int col = 0; col < map.depth.cols(); ++col) {
        if (map.valid(row, col) == 0) continue;
        out.push_back(object_from_roller * model.pixelPoint(row, col, map.depth(row, col)));
      }
    }
  }
}

}  // namespace

const char* toString(RollWorld world) {
  return world == RollWorld::kKinematic ? "kinematic" : "simbody";
}

RollWorld parseRollWorld(const std::string& text) {
  if (text == "kinematic") return RollWorld::kKinematic;
  if (text == "simbody") return RollWorld::kSimbody;
  throw std::invalid_argument("world '" + text + "': expected kinematic or simbody");
}

void SectionRollSpec::validate() const {
  if (!(std::isfinite(seconds) && seconds > 0.0)) {
    throw std::invalid_argument("roll duration " + std::to_string(seconds) +
                                " s: expected a positive number of seconds");
  }
  if (!(std::isfinite(roll_rate) && roll_rate > 0.0)) {
    throw std::invalid_argument("roll rate " + std::to_string(roll_rate) +
                                " rad/s: expected a positive rate");
  }
  if (!(std::isfinite(grip_squeeze) && grip_squeeze >= 0.0)) {
    throw std::invalid_argument("grip squeeze " + std::to_string(grip_squeeze) +
                                " m: expected a finite value >= 0");
  }
  world.config.validate();
  if (world.kind == RollWorld::kKinematic) {
    world.kinematic.validate();
  } else {
    world.simbody.validate();
  }
}

Eigen::Matrix3Xd SectionRollTruth::frameContacts(std::size_t frame) const {
  const Eigen::Index begin = contact_offsets.at(frame);
  return contacts.middleCols(begin, contact_offsets.at(frame + 1) - begin);
}

SectionRoll rollSection(const sim::InsertionTask& task, const SectionRollSpec& spec,
                        const std::function<void(const robot::SensorFrame&)>& sink) {
  spec.validate();
  World world = makeWorld(spec.world, task, spec.object_in_hand);
  robot::RollerGrasper& grasper = world.grasper();
  SectionRoll roll;
  roll.model = grasper.model();
  robot::JointRates rates;
  rates.roll = {spec.roll_rate, spec.roll_rate};
  grasper.commandJointRates(rates);

  const double period = spec.world.config.frame_period;
  const int steps = std::max(1, static_cast<int>(std::lround(spec.seconds / period)));
  std::vector<Eigen::Vector3d> contacts;
  roll.truth.contact_offsets.push_back(0);
  for (int i = 0; i < steps; ++i) {
    if (spec.grip_squeeze > 0.0) control::holdGrip(grasper, spec.grip_squeeze);
    const robot::SensorFrame& frame = grasper.step(period);
    const Eigen::Isometry3d in_hand = world.oracle().objectInHand();
    roll.truth.times.push_back(frame.time);
    roll.truth.object_in_hand.push_back(in_hand);
    appendContacts(frame, roll.model, in_hand.inverse(), contacts);
    roll.truth.contact_offsets.push_back(static_cast<Eigen::Index>(contacts.size()));
    if (sink) {
      sink(frame);
    } else {
      roll.frames.push_back(frame);
    }
  }
  roll.truth.contacts.resize(3, static_cast<Eigen::Index>(contacts.size()));
  for (std::size_t i = 0; i < contacts.size(); ++i)
    roll.truth.contacts.col(static_cast<Eigen::Index>(i)) = contacts[i];
  return roll;
}

}  // namespace tactex::evaluation
