// The node base classes: every behavior-tree node is a TreeNode; controls, decorators and
// leaves add children or execution styles on top.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tactex/executive/blackboard.hpp"
#include "tactex/executive/errors.hpp"
#include "tactex/executive/ports.hpp"
#include "tactex/executive/script.hpp"
#include "tactex/executive/status.hpp"

namespace tactex::bt {

class TreeContext;

enum class NodeKind : std::uint8_t { kAction, kCondition, kControl, kDecorator, kSubTree };
std::string_view toString(NodeKind kind);

// How one declared port of a node instance is fed: a literal parsed into the port's type, or a
// blackboard key (resolved once, then cached).
struct PortBinding {
  const PortInfo* info = nullptr;
  bool is_reference = false;
  std::string key;  // for references
  Value literal;    // for literals
  mutable Blackboard::Entry* entry = nullptr;
};

// Where in the XML a node came from, for error messages.
struct SourceLocation {
  std::shared_ptr<const std::string> file;  // shared by every node of a document
  int line = 0;
  [[nodiscard]] std::string str() const;
};

enum class PreCondition : std::uint8_t { kFailureIf = 0, kSuccessIf, kSkipIf, kWhile, kCount };
enum class PostCondition : std::uint8_t { kOnHalted = 0, kOnFailure, kOnSuccess, kAlways, kCount };

struct NodeConditions {
  std::array<Script, static_cast<std::size_t>(PreCondition::kCount)> pre;
  std::array<Script, static_cast<std::size_t>(PostCondition::kCount)> post;
};

// Everything a node instance gets from the factory.
struct NodeConfig {
  Blackboard::Ptr blackboard;
  const EnumTable* enums = nullptr;
  std::vector<PortBinding> ports;
  std::string registration_id;
  std::string path;  // "Main/Sequence::2/Script::3"
  std::uint16_t uid = 0;
  std::size_t subtree_index = 0;  // which Tree::subtrees() instance the node belongs to
  SourceLocation location;
  TreeContext* context = nullptr;
  std::unique_ptr<NodeConditions> conditions;  // null when the node has none
};

class TreeNode {
 public:
  TreeNode(std::string name, NodeConfig config);
  TreeNode(const TreeNode&) = delete;
  TreeNode& operator=(const TreeNode&) = delete;
  virtual ~TreeNode();

  // Runs the pre-conditions, tick() and the post-conditions; updates the status.
  NodeStatus executeTick();
  // Stops a RUNNING node and its running descendants, then runs _onHalted.
  void haltNode();
  void resetStatus();

  [[nodiscard]] NodeStatus status() const { return status_.load(std::memory_order_acquire); }
  [[nodiscard]] virtual NodeKind kind() const = 0;
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const std::string& registrationId() const { return config_.registration_id; }
  [[nodiscard]] const std::string& path() const { return config_.path; }
  [[nodiscard]] std::uint16_t uid() const { return config_.uid; }
  [[nodiscard]] const NodeConfig& config() const { return config_; }
  [[nodiscard]] std::uint64_t tickCount() const { return tick_count_; }

  // The port's value converted to T; nullopt when the port is unset or its entry holds nothing.
  // Throws RuntimeError naming the node and port when the port is undeclared or the value does
  // not convert.
  template <typename T>
  std::optional<T> getInput(std::string_view port) const;
  // Like getInput, but a missing value is a RuntimeError.
  template <typename T>
  T requireInput(std::string_view port) const;
  template <typename T>
  void setOutput(std::string_view port, T value);
  // The raw value on a port (copy), or empty.
  [[nodiscard]] Value getInputValue(std::string_view port) const;
  void setOutputValue(std::string_view port, Value value);
  // The blackboard entry a reference port points to (created if needed), or nullptr for a
  // literal port.
  Blackboard::Entry* portEntry(std::string_view port) const;

  // Asks the tree to tick again at once (after this tick), without sleeping.
  void emitWakeUpSignal() const;
  // Tells the tree that this node waits for time to pass or for another thread, so the tree may
  // sleep until the deadline or a wake-up.
  void waitUntil(std::chrono::steady_clock::time_point deadline) const;
  void waitForWakeUp() const;
  // The limits for scripts this node runs: its tree's, or the defaults outside a tree.
  [[nodiscard]] const ScriptLimits& scriptLimits() const;

  virtual void visitChildren(const std::function<void(TreeNode&)>& visitor);
  [[nodiscard]] std::string describe() const;  // "'name' [ID] (file:line)"

 protected:
  virtual NodeStatus tick() = 0;
  // Stop what is running; resets children. The status is reset by haltNode().
  virtual void halt() {}
  void setStatus(NodeStatus status);

 private:
  std::optional<NodeStatus> checkPreConditions();
  void runPostConditions(NodeStatus status);
  void runScript(const Script& script);
  const PortBinding& binding(std::string_view port) const;
  const PortBinding* findBinding(std::string_view port) const;

  std::string name_;
  NodeConfig config_;
  std::atomic<NodeStatus> status_{NodeStatus::kIdle};
  std::uint64_t tick_count_ = 0;

 protected:
  // Decorators put a child that completed back to IDLE after every tick (BehaviorTree.CPP
  // does the same), so loops see a fresh child on the next iteration.
  TreeNode* child_to_reset_when_completed_ = nullptr;
};

class ControlNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  [[nodiscard]] NodeKind kind() const override { return NodeKind::kControl; }
  void addChild(TreeNode* child) { children_.push_back(child); }
  [[nodiscard]] const std::vector<TreeNode*>& children() const { return children_; }
  [[nodiscard]] std::size_t childrenCount() const { return children_.size(); }
  void visitChildren(const std::function<void(TreeNode&)>& visitor) override;
  // The allowed number of children, checked when the tree is built.
  [[nodiscard]] virtual std::size_t minChildren() const { return 1; }
  [[nodiscard]] virtual std::size_t maxChildren() const { return SIZE_MAX; }

 protected:
  void halt() override { resetChildren(); }
  void haltChild(std::size_t index);  // halts it if RUNNING, then resets it to IDLE
  void resetChildren();
  std::vector<TreeNode*> children_;
};

class DecoratorNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  [[nodiscard]] NodeKind kind() const override { return NodeKind::kDecorator; }
  void setChild(TreeNode* child) {
    child_ = child;
    child_to_reset_when_completed_ = child;
  }
  [[nodiscard]] TreeNode* child() const { return child_; }
  void visitChildren(const std::function<void(TreeNode&)>& visitor) override;

 protected:
  void halt() override { resetChild(); }
  void resetChild();
  TreeNode* child_ = nullptr;
};

class ActionNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  [[nodiscard]] NodeKind kind() const override { return NodeKind::kAction; }
};

class ConditionNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  [[nodiscard]] NodeKind kind() const override { return NodeKind::kCondition; }
};

// An action that may take several ticks: onStart() on the first tick, onRunning() on the
// following ones, onHalted() when interrupted.
class StatefulActionNode : public ActionNode {
 public:
  using ActionNode::ActionNode;

 protected:
  virtual NodeStatus onStart() = 0;
  virtual NodeStatus onRunning() = 0;
  virtual void onHalted() = 0;

 private:
  NodeStatus tick() final;
  void halt() final;
};

// An action whose work runs on its own thread. run() should poll isHaltRequested() and return
// early when it is set; the tree is woken up when run() finishes. An exception thrown by run()
// is rethrown from the tick that collects it.
class ThreadedAction : public ActionNode {
 public:
  ThreadedAction(std::string name, NodeConfig config);
  ~ThreadedAction() override;

 protected:
  virtual NodeStatus run() = 0;
  [[nodiscard]] bool isHaltRequested() const { return halt_requested_.load(); }

 private:
  struct Worker;
  NodeStatus tick() final;
  void halt() final;
  void joinWorker();

  std::atomic<bool> halt_requested_{false};
  std::unique_ptr<Worker> worker_;
};

// ---- template implementations -------------------------------------------------------------

template <typename T>
std::optional<T> TreeNode::getInput(std::string_view port) const {
  Value value = getInputValue(port);
  if (value.empty()) return std::nullopt;
  try {
    return fromValue<T>(value, config_.enums);
  } catch (const std::exception& e) {
    throw RuntimeError("node " + describe() + ", port '" + std::string(port) + "': " + e.what());
  }
}

template <typename T>
T TreeNode::requireInput(std::string_view port) const {
  auto value = getInput<T>(port);
  if (!value) {
    throw RuntimeError("node " + describe() + ": input port '" + std::string(port) +
                       "' has no value (expected " + TypeTraits<T>::name() + ")");
  }
  return *std::move(value);
}

template <typename T>
void TreeNode::setOutput(std::string_view port, T value) {
  setOutputValue(port, toValue(std::move(value)));
}

}  // namespace tactex::bt
