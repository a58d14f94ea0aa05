// Turning the object in hand: PlanReorientation asks Ipopt for a plan to the target
// orientation (an exploration section under the rollers, or the insertion orientation);
// ReorientWithSurfacePress follows it, pressing the object on the support surface where the
// plan changes the roller pitch, and replans when the estimate drifts.
#pragma once

#include <optional>
#include <string>

#include "tactex/control/reorientation_motion.hpp"
#include "tactex/executive/tree_node.hpp"
#include "tactex/nodes/mission_context.hpp"
#include "tactex/nodes/mission_values.hpp"

namespace tactex::nodes {

class PlanReorientation final : public bt::ActionNode {
 public:
  PlanReorientation(const std::string& name, bt::NodeConfig config, MissionContext& context);
  static bt::PortList providedPorts();

 private:
  bt::NodeStatus tick() override;
  MissionContext& context_;
  std::optional<control::ReorientationMotion> motion_;  // built on the first tick: its requests
};

class ReorientWithSurfacePress final : public bt::StatefulActionNode {
 public:
  ReorientWithSurfacePress(const std::string& name, bt::NodeConfig config, MissionContext& context);
  static bt::PortList providedPorts();

 private:
  bt::NodeStatus onStart() override;
  bt::NodeStatus onRunning() override;
  void onHalted() override;

  MissionContext& context_;
  std::optional<control::ReorientationMotion> motion_;
  PlanHandle plan_;
};

}  // namespace tactex::nodes
