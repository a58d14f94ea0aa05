// Leaves: AlwaysSuccess/AlwaysFailure, Script, ScriptCondition, SetBlackboard,
// UnsetBlackboard, Sleep.
#include <chrono>

#include "builtin_nodes.hpp"
#include "tactex/executive/errors.hpp"

namespace tactex::bt {
namespace {

class ConstantNode : public ActionNode {
 public:
  ConstantNode(const std::string& name, NodeConfig config, NodeStatus result)
      : ActionNode(name, std::move(config)), result_(result) {}

 private:
  NodeStatus tick() override { return result_; }
  NodeStatus result_;
};

class ScriptNode : public ActionNode {
 public:
  ScriptNode(const std::string& name, NodeConfig config)
      : ActionNode(name, std::move(config)), code_(*this, "code") {}
  static PortList providedPorts() {
    return {Required(InputPort<std::string>("code", "statements to run; always SUCCESS"))};
  }

 private:
  NodeStatus tick() override {
    code_.run(*this);
    return NodeStatus::kSuccess;
  }
  detail::PortScript code_;
};

class ScriptConditionNode : public ConditionNode {
 public:
  ScriptConditionNode(const std::string& name, NodeConfig config)
      : ConditionNode(name, std::move(config)), code_(*this, "code") {}
  static PortList providedPorts() {
    return {Required(InputPort<std::string>("code", "expression; SUCCESS when it holds"))};
  }

 private:
  NodeStatus tick() override {
    return Script::truthy(code_.run(*this)) ? NodeStatus::kSuccess : NodeStatus::kFailure;
  }
  detail::PortScript code_;
};

// SetBlackboard: output_key names the entry; value is text, or "{key}" to copy another entry
// with its type.
class SetBlackboardNode : public ActionNode {
 public:
  using ActionNode::ActionNode;
  static PortList providedPorts() {
    return {Required(InputPort("value", "text to store, or {key} to copy an entry")),
            Required(BidirectionalPort("output_key", "name of the entry to write"))};
  }

 private:
  NodeStatus tick() override {
    const std::string key = requireInput<std::string>("output_key");
    Blackboard& board = *config().blackboard;
    PortType type;  // a copy takes the type of its source
    Value value;
    if (const Blackboard::Entry* source = portEntry("value")) {
      // Like BehaviorTree.CPP: copying an entry that holds nothing is a FAILURE.
      std::lock_guard<std::mutex> lock(source->mutex);
      if (source->present) {
        value = source->value;
        type = source->type;
      }
    } else {
      value = getInputValue("value");
    }
    if (value.empty()) return NodeStatus::kFailure;
    Blackboard::Entry& entry = board.ensure(key, board.find(key) ? PortType{} : type);
    std::lock_guard<std::mutex> lock(entry.mutex);
    const bool typed = !entry.type.isAny() && !entry.type.isString();
    entry.value = typed && value.isString() ? entry.type.parseLiteral(value.asStringUnchecked())
                                            : std::move(value);
    ++entry.sequence;
    return NodeStatus::kSuccess;
  }
};

class UnsetBlackboardNode : public ActionNode {
 public:
  using ActionNode::ActionNode;
  static PortList providedPorts() {
    return {Required(InputPort<std::string>("key", "name of the entry to remove"))};
  }

 private:
  NodeStatus tick() override {
    config().blackboard->unset(requireInput<std::string>("key"));
    return NodeStatus::kSuccess;
  }
};

class SleepNode : public StatefulActionNode {
 public:
  using StatefulActionNode::StatefulActionNode;
  static PortList providedPorts() {
    return {Required(InputPort<unsigned>("msec", "how long to stay RUNNING [ms]"))};
  }

 private:
  NodeStatus onStart() override {
    const unsigned msec = requireInput<unsigned>("msec");
    if (msec == 0) return NodeStatus::kSuccess;
    deadline_ = std::chrono::steady_clock::now() + std::chrono::milliseconds(msec);
    waitUntil(deadline_);
    return NodeStatus::kRunning;
  }
  NodeStatus onRunning() override {
    if (std::chrono::steady_clock::now() >= deadline_) return NodeStatus::kSuccess;
    waitUntil(deadline_);
    return NodeStatus::kRunning;
  }
  void onHalted() override {}
  std::chrono::steady_clock::time_point deadline_;
};

}  // namespace

namespace detail {

void registerBuiltinLeaves(Factory& factory) {
  registerBuiltin<ConstantNode>(factory, "AlwaysSuccess", "returns SUCCESS", NodeStatus::kSuccess);
  registerBuiltin<ConstantNode>(factory, "AlwaysFailure", "returns FAILURE", NodeStatus::kFailure);
  registerBuiltin<ScriptNode>(factory, "Script", "runs a script; SUCCESS");
  registerBuiltin<ScriptConditionNode>(factory, "ScriptCondition",
                                       "SUCCESS when the script's value is true");
  registerBuiltin<SetBlackboardNode>(factory, "SetBlackboard",
                                     "writes value into the entry output_key");
  registerBuiltin<UnsetBlackboardNode>(factory, "UnsetBlackboard", "removes an entry");
  registerBuiltin<SleepNode>(factory, "Sleep", "RUNNING for msec, then SUCCESS");
}

}  // namespace detail
}  // namespace tactex::bt
