#include "tactex/executive/tree_node.hpp"

#include <exception>
#include <thread>

#include "tactex/executive/tree_context.hpp"

namespace tactex::bt {
namespace {

std::size_t index(PreCondition c) {
  return static_cast<std::size_t>(c);
}
std::size_t index(PostCondition c) {
  return static_cast<std::size_t>(c);
}

}  // namespace

std::string_view toString(NodeKind kind) {
  switch (kind) {
    case NodeKind::kAction:
      return "Action";
    case NodeKind::kCondition:
      return "Condition";
    case NodeKind::kControl:
      return "Control";
    case NodeKind::kDecorator:
      return "Decorator";
    case NodeKind::kSubTree:
      return "SubTree";
  }
  return "Unknown";
}

std::string SourceLocation::str() const {
  if (!file || file->empty()) return "<unknown>";
  return line > 0 ? *file + ":" + std::to_string(line) : *file;
}

TreeNode::TreeNode(std::string name, NodeConfig config)
    : name_(std::move(name)), config_(std::move(config)) {}

TreeNode::~TreeNode() = default;

std::string TreeNode::describe() const {
  return "'" + name_ + "' [" + config_.registration_id + "] at " + config_.location.str();
}

NodeStatus TreeNode::executeTick() {
  ++tick_count_;
  std::optional<NodeStatus> result;
  if (config_.conditions) result = checkPreConditions();
  if (!result) {
    try {
      result = tick();
    } catch (const NodeExecutionError&) {
      throw;
    } catch (const std::exception& e) {
      throw NodeExecutionError("node " + describe() + ": " + e.what());
    }
  }
  if (*result == NodeStatus::kIdle) {
    throw NodeExecutionError("node " + describe() + " returned IDLE from tick()");
  }
  if (config_.conditions && isCompleted(*result)) runPostConditions(*result);
  // SKIPPED goes to the parent but is not stored: the node keeps its previous status.
  if (*result != NodeStatus::kSkipped) setStatus(*result);
  if (child_to_reset_when_completed_ != nullptr &&
      isCompleted(child_to_reset_when_completed_->status())) {
    child_to_reset_when_completed_->resetStatus();
  }
  return *result;
}

std::optional<NodeStatus> TreeNode::checkPreConditions() {
  const auto& pre = config_.conditions->pre;
  const NodeStatus current = status();
  auto holds = [this](const Script& script) {
    try {
      return Script::truthy(script.run(*config_.blackboard, config_.enums, scriptLimits()));
    } catch (const std::exception& e) {
      throw NodeExecutionError("node " + describe() + ": " + e.what());
    }
  };
  if (current == NodeStatus::kIdle || current == NodeStatus::kSkipped) {
    if (!pre[index(PreCondition::kFailureIf)].empty() &&
        holds(pre[index(PreCondition::kFailureIf)]))
      return NodeStatus::kFailure;
    if (!pre[index(PreCondition::kSuccessIf)].empty() &&
        holds(pre[index(PreCondition::kSuccessIf)]))
      return NodeStatus::kSuccess;
    if (!pre[index(PreCondition::kSkipIf)].empty() && holds(pre[index(PreCondition::kSkipIf)]))
      return NodeStatus::kSkipped;
    if (!pre[index(PreCondition::kWhile)].empty() && !holds(pre[index(PreCondition::kWhile)]))
      return NodeStatus::kSkipped;
  } else if (current == NodeStatus::kRunning && !pre[index(PreCondition::kWhile)].empty()) {
    if (!holds(pre[index(PreCondition::kWhile)])) {
      haltNode();
      return NodeStatus::kSkipped;
    }
  }
  return std::nullopt;
}

void TreeNode::runScript(const Script& script) {
  if (script.empty()) return;
  try {
    script.run(*config_.blackboard, config_.enums, scriptLimits());
  } catch (const std::exception& e) {
    throw NodeExecutionError("node " + describe() + ": " + e.what());
  }
}

void TreeNode::runPostConditions(NodeStatus status) {
  const auto& post = config_.conditions->post;
  runScript(post[index(status == NodeStatus::kSuccess ? PostCondition::kOnSuccess
                                                      : PostCondition::kOnFailure)]);
  runScript(post[index(PostCondition::kAlways)]);
}

void TreeNode::haltNode() {
  halt();
  resetStatus();
  if (config_.conditions) runScript(config_.conditions->post[index(PostCondition::kOnHalted)]);
}

void TreeNode::setStatus(NodeStatus status) {
  // Only the ticking thread writes a status (threaded actions hand their result over to it), so
  // a load and a store suffice; other threads only read.
  const NodeStatus previous = status_.load(std::memory_order_relaxed);
  if (previous == status) return;
  status_.store(status, std::memory_order_release);
  if (config_.context != nullptr && config_.context->hasObservers()) {
    config_.context->notify({std::chrono::steady_clock::now(), this, previous, status});
  }
}

void TreeNode::resetStatus() {
  setStatus(NodeStatus::kIdle);
}

const PortBinding* TreeNode::findBinding(std::string_view port) const {
  for (const PortBinding& b : config_.ports) {
    if (b.info->name == port) return &b;
  }
  return nullptr;
}

const PortBinding& TreeNode::binding(std::string_view port) const {
  const PortBinding* b = findBinding(port);
  if (b == nullptr) {
    throw NodeExecutionError("node " + describe() + " has no port named '" + std::string(port) +
                             "' (it is not among the ports its type declares)");
  }
  return *b;
}

Blackboard::Entry* TreeNode::portEntry(std::string_view port) const {
  const PortBinding& b = binding(port);
  if (!b.is_reference) return nullptr;
  if (b.entry == nullptr) b.entry = &config_.blackboard->ensure(b.key);
  return b.entry;
}

Value TreeNode::getInputValue(std::string_view port) const {
  const PortBinding& b = binding(port);
  if (!b.is_reference) return b.literal;
  // Reading never creates an entry (ports from the XML have theirs since the tree was built).
  if (b.entry == nullptr) b.entry = config_.blackboard->find(b.key);
  Blackboard::Entry* entry = b.entry;
  if (entry == nullptr) return {};
  std::lock_guard<std::mutex> lock(entry->mutex);
  return entry->present ? entry->value : Value();
}

void TreeNode::setOutputValue(std::string_view port, Value value) {
  const PortBinding& b = binding(port);
  if (!b.is_reference) {
    throw NodeExecutionError("node " + describe() + ": output port '" + std::string(port) +
                             "' is not connected to a blackboard entry (write it as {key})");
  }
  try {
    Blackboard::writeTyped(*portEntry(port), std::move(value), b.info->type);
  } catch (const std::exception& e) {
    throw NodeExecutionError("node " + describe() + ", port '" + std::string(port) +
                             "': " + e.what());
  }
}

void TreeNode::emitWakeUpSignal() const {
  if (config_.context != nullptr) config_.context->emitWakeUp();
}

void TreeNode::waitUntil(std::chrono::steady_clock::time_point deadline) const {
  if (config_.context != nullptr) config_.context->requestWaitUntil(deadline);
}

void TreeNode::waitForWakeUp() const {
  if (config_.context != nullptr) config_.context->requestWaitForWakeUp();
}

const ScriptLimits& TreeNode::scriptLimits() const {
  static const ScriptLimits kDefaults;
  return config_.context != nullptr ? config_.context->scriptLimits() : kDefaults;
}

void TreeNode::visitChildren(const std::function<void(TreeNode&)>& /*visitor*/) {}

// ---- ControlNode / DecoratorNode ----------------------------------------------------------

void ControlNode::visitChildren(const std::function<void(TreeNode&)>& visitor) {
  for (TreeNode* child : children_)
    visitor(*child);
}

void ControlNode::haltChild(std::size_t i) {
  TreeNode* child = children_[i];
  if (child->status() == NodeStatus::kRunning) child->haltNode();
  child->resetStatus();
}

void ControlNode::resetChildren() {
  for (std::size_t i = 0; i < children_.size(); ++i)
    haltChild(i);
}

void DecoratorNode::visitChildren(const std::function<void(TreeNode&)>& visitor) {
  if (child_ != nullptr) visitor(*child_);
}

void DecoratorNode::resetChild() {
  if (child_ == nullptr) return;
  if (child_->status() == NodeStatus::kRunning) child_->haltNode();
  child_->resetStatus();
}

// ---- StatefulActionNode -------------------------------------------------------------------

NodeStatus StatefulActionNode::tick() {
  const NodeStatus previous = status();
  if (previous == NodeStatus::kIdle) return onStart();
  if (previous == NodeStatus::kRunning) return onRunning();
  return previous;
}

void StatefulActionNode::halt() {
  if (status() == NodeStatus::kRunning) onHalted();
}

// ---- ThreadedAction -----------------------------------------------------------------------

struct ThreadedAction::Worker {
  std::thread thread;
  std::atomic<bool> done{false};
  NodeStatus result = NodeStatus::kFailure;
  std::exception_ptr error;
};

ThreadedAction::ThreadedAction(std::string name, NodeConfig config)
    : ActionNode(std::move(name), std::move(config)) {}

ThreadedAction::~ThreadedAction() {
  halt_requested_.store(true);
  joinWorker();
}

void ThreadedAction::joinWorker() {
  if (worker_ && worker_->thread.joinable()) worker_->thread.join();
  worker_.reset();
}

NodeStatus ThreadedAction::tick() {
  if (!worker_) {
    halt_requested_.store(false);
    setStatus(NodeStatus::kRunning);
    worker_ = std::make_unique<Worker>();
    Worker* worker = worker_.get();
    worker->thread = std::thread([this, worker] {
      try {
        worker->result = run();
      } catch (...) {
        worker->error = std::current_exception();
      }
      worker->done.store(true, std::memory_order_release);
      emitWakeUpSignal();
    });
  }
  if (!worker_->done.load(std::memory_order_acquire)) {
    waitForWakeUp();
    return NodeStatus::kRunning;
  }
  std::exception_ptr error = worker_->error;
  const NodeStatus result = worker_->result;
  joinWorker();
  if (error) std::rethrow_exception(error);
  if (result == NodeStatus::kRunning || result == NodeStatus::kIdle) {
    throw NodeExecutionError("threaded action " + describe() + " returned " +
                             std::string(toString(result)) + " from run(); it must finish");
  }
  return result;
}

void ThreadedAction::halt() {
  halt_requested_.store(true);
  joinWorker();
}

}  // namespace tactex::bt
