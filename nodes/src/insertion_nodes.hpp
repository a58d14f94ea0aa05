// Getting the object into the hole: PlanApproach finds a collision-free path (OMPL, FCL) to
// just above the hole with the object held in the chosen orientation; CheckClearance asks FCL
// whether the belief's predicted object passes the hole that way; Insert follows the path and
// descends along the hole axis, backing out when it jams.
#pragma once

#include <string>

#include "tactex/control/insertion_motion.hpp"
#include "tactex/control/path_following.hpp"
#include "tactex/executive/tree_node.hpp"
#include "tactex/nodes/mission_context.hpp"
#include "tactex/nodes/mission_values.hpp"

namespace tactex::nodes {

class PlanApproach final : public bt::ActionNode {
 public:
  PlanApproach(const std::string& name, bt::NodeConfig config, MissionContext& context);
  static bt::PortList providedPorts();

 private:
  bt::NodeStatus tick() override;
  MissionContext& context_;
};

class CheckClearance final : public bt::ConditionNode {
 public:
  CheckClearance(const std::string& name, bt::NodeConfig config, MissionContext& context);
  static bt::PortList providedPorts();

 private:
  bt::NodeStatus tick() override;
  MissionContext& context_;
};

class Insert final : public bt::StatefulActionNode {
 public:
  Insert(const std::string& name, bt::NodeConfig config, MissionContext& context);
  static bt::PortList providedPorts();

 private:
  enum class Phase { kApproach, kDescend, kRetract };
  bt::NodeStatus onStart() override;
  bt::NodeStatus onRunning() override;
  void onHalted() override;
  bt::NodeStatus startRetract(const std::string& why);

  MissionContext& context_;
  ApproachHandle approach_;
  Phase phase_ = Phase::kApproach;
  control::PathFollowing path_;
  control::InsertionMotion insertion_;
  control::PathFollowing retract_;
  std::string failure_;
};

}  // namespace tactex::nodes
