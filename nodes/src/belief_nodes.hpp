// From sensed points to a decision: UpdateBelief fits the Gaussian-process shape belief,
// ScoreOrientations scores every candidate orientation against the hole by Monte-Carlo
// sampling of the belief, SelectSection picks the next section by the policy it is given,
// FitLikely asks whether the best orientation fits with enough probability.
#pragma once

#include <memory>
#include <string>

#include "tactex/estimation/scoring/fit_scorer.hpp"
#include "tactex/executive/tree_node.hpp"
#include "tactex/nodes/mission_context.hpp"

namespace tactex::nodes {

class UpdateBelief final : public bt::ActionNode {
 public:
  UpdateBelief(const std::string& name, bt::NodeConfig config, MissionContext& context);
  static bt::PortList providedPorts();

 private:
  bt::NodeStatus tick() override;
  MissionContext& context_;
};

class ScoreOrientations final : public bt::ActionNode {
 public:
  ScoreOrientations(const std::string& name, bt::NodeConfig config, MissionContext& context);
  static bt::PortList providedPorts();

 private:
  bt::NodeStatus tick() override;
  MissionContext& context_;
  std::unique_ptr<estimation::FitScorer> scorer_;  // this node's buffers over the shared model
};

class SelectSection final : public bt::ActionNode {
 public:
  SelectSection(const std::string& name, bt::NodeConfig config, MissionContext& context);
  static bt::PortList providedPorts();

 private:
  bt::NodeStatus tick() override;
  MissionContext& context_;
};

class FitLikely final : public bt::ConditionNode {
 public:
  FitLikely(const std::string& name, bt::NodeConfig config, MissionContext& context);
  static bt::PortList providedPorts();

 private:
  bt::NodeStatus tick() override;
  MissionContext& context_;
};

}  // namespace tactex::nodes
