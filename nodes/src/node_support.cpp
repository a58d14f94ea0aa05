#include "node_support.hpp"

namespace tactex::nodes::detail {

bt::PortInfo reasonPort() {
  return bt::OutputPort<std::string>("reason", "one line: what the node did, or why it failed");
}

void setOutputIfConnected(bt::TreeNode& node, const std::string& port, bt::Value value) {
  for (const bt::PortBinding& binding : node.config().ports) {
    if (binding.info->name == port && binding.is_reference) {
      node.setOutputValue(port, std::move(value));
      return;
    }
  }
}

bt::NodeStatus failNode(bt::TreeNode& node, MissionContext& context, const std::string& reason) {
  context.log.failed(node.name(), reason);
  setOutputIfConnected(node, "reason", bt::Value(reason));
  return bt::NodeStatus::kFailure;
}

void noteNode(bt::TreeNode& node, MissionContext& context, const std::string& text) {
  context.log.note(node.name(), text);
  setOutputIfConnected(node, "reason", bt::Value(text));
}

std::string portText(const bt::TreeNode& node, const std::string& port) {
  const bt::Value value = node.getInputValue(port);
  if (value.empty()) return {};
  // Value::toString prints reals with six decimals, which would lose small tolerances.
  if (value.kind() == bt::Value::Kind::kReal) return robot::formatParameterValue(value.toReal());
  return value.toString();
}

}  // namespace tactex::nodes::detail
