// Taking and holding the object: Grasp closes both fingers on it and waits until both rollers
// feel it; ExploreSection rolls it one full turn about the roller axis while the sensing
// gathers the section; GraspHeld says whether the object is still between the rollers.
#pragma once

#include <array>
#include <string>

#include "tactex/executive/tree_node.hpp"
#include "tactex/nodes/mission_context.hpp"

namespace tactex::nodes {

class Grasp final : public bt::StatefulActionNode {
 public:
  Grasp(const std::string& name, bt::NodeConfig config, MissionContext& context);
  static bt::PortList providedPorts();

 private:
  bt::NodeStatus onStart() override;
  bt::NodeStatus onRunning() override;
  void onHalted() override;

  MissionContext& context_;
  double squeeze_ = 0.005;
  double timeout_ = 2.0;
  double elapsed_ = 0.0;
  int frames_in_contact_ = 0;
  std::array<double, 2> previous_fingers_{0.0, 0.0};
};

class ExploreSection final : public bt::StatefulActionNode {
 public:
  ExploreSection(const std::string& name, bt::NodeConfig config, MissionContext& context);
  static bt::PortList providedPorts();

 private:
  bt::NodeStatus onStart() override;
  bt::NodeStatus onRunning() override;
  void onHalted() override;
  bt::NodeStatus finish();
  // Measures the lever and starts the revolution; false when there is no lever at all.
  bool startRolling();

  MissionContext& context_;
  double roll_rate_ = 2.0;  // rad/s of each roller
  double turns_ = 1.05;     // object turns to roll (a little past one, so the loop closes)
  double squeeze_ = 0.005;
  double duration_ = 0.0;  // s of rolling for the wanted turns, from the measured lever
  double elapsed_ = 0.0;
  int empty_frames_ = 0;  // consecutive readings with nothing between the rollers
};

// SUCCESS while the object is between the rollers (a roller feels it, or the fingers stand
// wider apart than the lost-grasp lever); FAILURE, with the reason, once the hand has lost
// it. Trees put it before whatever needs the object, so that a lost object ends the mission
// under its own name instead of as a refused insertion or a failed plan.
class GraspHeld final : public bt::ConditionNode {
 public:
  GraspHeld(const std::string& name, bt::NodeConfig config, MissionContext& context);
  static bt::PortList providedPorts();

 private:
  bt::NodeStatus tick() override;

  MissionContext& context_;
  // A retry loop ticks the node once per attempt after the loss: the log says it once.
  bool loss_logged_ = false;
};

}  // namespace tactex::nodes
