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

// Holds the script of a "code" port: compiled once at load time when it is a literal, else
// compiled again whenever the text on the blackboard changes.
class CodePort {
 public:
  explicit CodePort(const TreeNode& node) {
    for (const PortBinding& b : node.config().ports) {
      if (b.info->name == "code" && !b.is_reference && !b.literal.empty()) {
        script_ = Script::compile(b.literal.toString());
        literal_ = true;
      }
    }
  }
  Value run(const TreeNode& node) {
    if (!literal_) {
      const std::string code = node.requireInput<std::string>("code");
      if (script_.empty() || script_.source() != code) script_ = Script::compile(code);
    }
    return script_.run(*node.config().blackboard, node.config().enums);
  }

 private:
  Script script_;
  bool literal_ = false;  // the text never changes: no need to read the port each tick
};

class ScriptNode : public ActionNode {
 public:
  ScriptNode(const std::string& name, NodeConfig config)
      : ActionNode(name, std::move(config)), code_(*this) {}
  static PortList providedPorts() {
    return {Required(InputPort<std::string>("code", "statements to run; always SUCCESS"))};
  }

 private:
  NodeStatus tick() override {
    code_.run(*this);
    return NodeStatus::kSuccess;
  }
  CodePort code_;
};

class ScriptConditionNode : public ConditionNode {
 public:
  ScriptConditionNode(const std::string& name, NodeConfig config)
      : ConditionNode(name, std::move(config)), code_(*this) {}
  static PortList providedPorts() {
    return {Required(InputPort<std::string>("code", "expression; SUCCESS when it holds"))};
  }

 private:
  NodeStatus tick() override {
    return Script::truthy(code_.run(*this)) ? NodeStatus::kSuccess : NodeStatus::kFailure;
  }
  CodePort code_;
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

template <typename Node, typename... Args>
void add(Factory& factory, const std::string& id, NodeKind kind, const std::string& description,
         Args... args) {
  PortList ports;
  if constexpr (detail::HasProvidedPorts<Node>::value) ports = Node::providedPorts();
  factory.registerBuilder(
      NodeManifest{id, kind, std::move(ports), description, true},
      [args...](const std::string& name, NodeConfig config) -> std::unique_ptr<TreeNode> {
        return std::make_unique<Node>(name, std::move(config), args...);
      });
}

}  // namespace

namespace detail {

void registerBuiltinLeaves(Factory& factory) {
  add<ConstantNode>(factory, "AlwaysSuccess", NodeKind::kAction, "returns SUCCESS",
                    NodeStatus::kSuccess);
  add<ConstantNode>(factory, "AlwaysFailure", NodeKind::kAction, "returns FAILURE",
                    NodeStatus::kFailure);
  add<ScriptNode>(factory, "Script", NodeKind::kAction, "runs a script; SUCCESS");
  add<ScriptConditionNode>(factory, "ScriptCondition", NodeKind::kCondition,
                           "SUCCESS when the script's value is true");
  add<SetBlackboardNode>(factory, "SetBlackboard", NodeKind::kAction,
                         "writes value into the entry output_key");
  add<UnsetBlackboardNode>(factory, "UnsetBlackboard", NodeKind::kAction, "removes an entry");
  add<SleepNode>(factory, "Sleep", NodeKind::kAction, "RUNNING for msec, then SUCCESS");
}

}  // namespace detail
}  // namespace tactex::bt
