// Registration of the built-in node families (BehaviorTree.CPP 4 semantics).
#pragma once

#include <memory>
#include <string>

#include "tactex/executive/errors.hpp"
#include "tactex/executive/factory.hpp"
#include "tactex/executive/script.hpp"

namespace tactex::bt::detail {

[[noreturn]] inline void throwIdleChild(const TreeNode& node) {
  throw RuntimeError("node " + node.describe() + ": a child returned IDLE");
}

// Registers a built-in node type; args go to the node's constructor after (name, config).
template <typename Node, typename... Args>
void registerBuiltin(Factory& factory, const std::string& id, const std::string& description,
                     Args... args) {
  PortList ports;
  if constexpr (HasProvidedPorts<Node>::value) ports = Node::providedPorts();
  factory.registerBuilder(
      NodeManifest{id, kindOf<Node>(), std::move(ports), description, true},
      [args...](const std::string& name, NodeConfig config) -> std::unique_ptr<TreeNode> {
        return std::make_unique<Node>(name, std::move(config), args...);
      });
}

// The script in a string port ("code", "if"): compiled once when the port is a literal, so a
// syntax error shows when the tree is built, else compiled again whenever the text on the
// blackboard changes.
class PortScript {
 public:
  PortScript(const TreeNode& node, std::string port) : port_(std::move(port)) {
    for (const PortBinding& b : node.config().ports) {
      if (b.info->name == port_ && !b.is_reference && !b.literal.empty()) {
        script_ = Script::compile(b.literal.toString());
        literal_ = true;
      }
    }
  }
  const Script& get(const TreeNode& node) {
    if (!literal_) {
      const std::string code = node.requireInput<std::string>(port_);
      if (script_.empty() || script_.source() != code) script_ = Script::compile(code);
    }
    return script_;
  }
  Value run(const TreeNode& node) {
    return get(node).run(*node.config().blackboard, node.config().enums, node.scriptLimits());
  }

 private:
  std::string port_;
  Script script_;
  bool literal_ = false;  // the text never changes: no need to read the port each tick
};

void registerBuiltinControls(Factory& factory);
void registerBuiltinDecorators(Factory& factory);
void registerBuiltinLeaves(Factory& factory);
void registerBuiltinNodes(Factory& factory);

}  // namespace tactex::bt::detail

namespace tactex::bt {

// The node that runs a <SubTree>: a decorator whose child is the subtree's root.
std::unique_ptr<TreeNode> makeSubTreeNode(const std::string& name, NodeConfig config,
                                          const std::string& subtree_id);

}  // namespace tactex::bt
