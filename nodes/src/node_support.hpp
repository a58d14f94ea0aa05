// What every insertion node does the same way: how it is built with the mission context, how
// a failure is reported (reason port, log, FAILURE), and how an options struct's parameter
// list becomes typed, described ports.
#pragma once

#include <memory>
#include <string>
#include <utility>

#include "tactex/executive/factory.hpp"
#include "tactex/executive/tree_node.hpp"
#include "tactex/nodes/mission_context.hpp"
#include "tactex/robot/parameter_list.hpp"

namespace tactex::nodes::detail {

// Registers Node (constructor (name, config, MissionContext&), static providedPorts()).
template <typename Node>
void registerMissionNode(bt::Factory& factory, const std::string& id, MissionContext& context,
                         std::string description) {
  factory.registerBuilder(
      bt::NodeManifest{id, bt::detail::kindOf<Node>(), Node::providedPorts(),
                       std::move(description)},
      [&context](const std::string& name, bt::NodeConfig config) -> std::unique_ptr<bt::TreeNode> {
        return std::make_unique<Node>(name, std::move(config), context);
      });
}

// The output port every node has for the one-line reason of its last outcome.
bt::PortInfo reasonPort();

// Writes `value` to `port` when the tree connected it to a blackboard entry; an unconnected
// optional output is simply not written.
void setOutputIfConnected(bt::TreeNode& node, const std::string& port, bt::Value value);

// Logs `reason` as the node's failure, writes it to the reason port, returns FAILURE.
bt::NodeStatus failNode(bt::TreeNode& node, MissionContext& context, const std::string& reason);
// Logs `text` as the node's note and writes it to the reason port.
void noteNode(bt::TreeNode& node, MissionContext& context, const std::string& text);

// One input port per parameter: its type from the parameter's kind, its default and its
// description (unit and range) from the list.
template <typename Options>
void addParameterPorts(bt::PortList& ports, const robot::ParameterList<Options>& list) {
  for (const robot::ParameterInfo& info : list.describe()) {
    switch (info.kind) {
      case robot::ParameterKind::kReal:
        ports.push_back(bt::InputPort<double>(info.name, info.default_text, info.summary()));
        break;
      case robot::ParameterKind::kInteger:
        ports.push_back(bt::InputPort<int>(info.name, info.default_text, info.summary()));
        break;
      case robot::ParameterKind::kBoolean:
        ports.push_back(bt::InputPort<bool>(info.name, info.default_text, info.summary()));
        break;
      case robot::ParameterKind::kChoice:
        ports.push_back(bt::InputPort<std::string>(info.name, info.default_text, info.summary()));
        break;
    }
  }
}

// The text a port holds now ("" when unset), for parameter parsing.
std::string portText(const bt::TreeNode& node, const std::string& port);

// `defaults` with every listed parameter read from its port. Throws robot::InvalidParameter
// (prefixed with the node) for a value out of range.
template <typename Options>
Options optionsFromPorts(const bt::TreeNode& node, const robot::ParameterList<Options>& list,
                         Options options = {}) {
  for (const std::string& name : list.names()) {
    const std::string text = portText(node, name);
    if (text.empty()) continue;
    try {
      list.set(options, name, text);
    } catch (const robot::InvalidParameter& error) {
      throw robot::InvalidParameter("node " + node.describe() + ": " + error.what());
    }
  }
  return options;
}

// Checks the literal values the XML gave the listed ports, when the tree is built (the
// node's constructor), so a bad value is refused before anything moves. Blackboard values are
// checked when read.
template <typename Options>
void checkLiteralParameters(const bt::TreeNode& node, const robot::ParameterList<Options>& list) {
  Options scratch{};
  for (const bt::PortBinding& binding : node.config().ports) {
    if (binding.is_reference || binding.literal.empty()) continue;
    if (!list.contains(binding.info->name)) continue;
    try {
      list.set(scratch, binding.info->name, binding.literal.toString());
    } catch (const robot::InvalidParameter& error) {
      throw robot::InvalidParameter("node " + node.describe() + ": " + error.what());
    }
  }
}

}  // namespace tactex::nodes::detail
