// Decorators: status rewrites, loops, retries, time limits, RunOnce, Precondition, Loop<T>,
// and the SubTree node.
#include <chrono>

#include "builtin_nodes.hpp"
#include "tactex/executive/errors.hpp"

namespace tactex::bt {
namespace {

using Clock = std::chrono::steady_clock;

[[noreturn]] void throwIdleChild(const TreeNode& node) {
  throw RuntimeError("node " + node.describe() + ": its child returned IDLE");
}

class InverterNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 private:
  NodeStatus tick() override {
    setStatus(NodeStatus::kRunning);
    const NodeStatus s = child_->executeTick();
    if (s == NodeStatus::kSuccess) return NodeStatus::kFailure;
    if (s == NodeStatus::kFailure) return NodeStatus::kSuccess;
    return s;
  }
};

// ForceSuccess / ForceFailure: a completed child becomes the forced status.
class ForceStatusNode : public DecoratorNode {
 public:
  ForceStatusNode(const std::string& name, NodeConfig config, NodeStatus forced)
      : DecoratorNode(name, std::move(config)), forced_(forced) {}

 private:
  NodeStatus tick() override {
    setStatus(NodeStatus::kRunning);
    const NodeStatus s = child_->executeTick();
    return isCompleted(s) ? forced_ : s;
  }
  NodeStatus forced_;
};

class RetryNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortList providedPorts() {
    return {
        Required(InputPort<int>("num_attempts", "attempts before failing; -1 retries forever"))};
  }

 private:
  NodeStatus tick() override {
    int attempts = requireInput<int>("num_attempts");
    bool again = tries_ < attempts || attempts == -1;
    setStatus(NodeStatus::kRunning);
    while (again) {
      const NodeStatus before = child_->status();
      const NodeStatus s = child_->executeTick();
      switch (s) {
        case NodeStatus::kSuccess:
          tries_ = 0;
          resetChild();
          return NodeStatus::kSuccess;
        case NodeStatus::kFailure:
          ++tries_;
          // The budget may have changed on the blackboard while the child ran.
          if (auto updated = getInput<int>("num_attempts")) attempts = *updated;
          again = tries_ < attempts || attempts == -1;
          resetChild();
          if (before == NodeStatus::kIdle && again) {
            emitWakeUpSignal();
            return NodeStatus::kRunning;
          }
          break;
        case NodeStatus::kRunning:
          return NodeStatus::kRunning;
        case NodeStatus::kSkipped:
          resetChild();
          return NodeStatus::kSkipped;
        case NodeStatus::kIdle:
          throwIdleChild(*this);
      }
    }
    tries_ = 0;
    return NodeStatus::kFailure;
  }
  void halt() override {
    tries_ = 0;
    DecoratorNode::halt();
  }
  int tries_ = 0;
};

class RepeatNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortList providedPorts() {
    return {Required(InputPort<int>("num_cycles", "successes to repeat; -1 repeats forever"))};
  }

 private:
  NodeStatus tick() override {
    const int cycles = requireInput<int>("num_cycles");
    bool again = done_ < cycles || cycles == -1;
    setStatus(NodeStatus::kRunning);
    while (again) {
      const NodeStatus before = child_->status();
      switch (child_->executeTick()) {
        case NodeStatus::kSuccess:
          ++done_;
          again = done_ < cycles || cycles == -1;
          resetChild();
          if (before == NodeStatus::kIdle && again) {
            emitWakeUpSignal();
            return NodeStatus::kRunning;
          }
          break;
        case NodeStatus::kFailure:
          done_ = 0;
          resetChild();
          return NodeStatus::kFailure;
        case NodeStatus::kRunning:
          return NodeStatus::kRunning;
        case NodeStatus::kSkipped:
          resetChild();
          return NodeStatus::kSkipped;
        case NodeStatus::kIdle:
          throwIdleChild(*this);
      }
    }
    done_ = 0;
    return NodeStatus::kSuccess;
  }
  void halt() override {
    done_ = 0;
    DecoratorNode::halt();
  }
  int done_ = 0;
};

class KeepRunningUntilFailureNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 private:
  NodeStatus tick() override {
    setStatus(NodeStatus::kRunning);
    const NodeStatus s = child_->executeTick();
    if (s == NodeStatus::kFailure) return NodeStatus::kFailure;
    return NodeStatus::kRunning;  // success, running or skipped: keep going
  }
};

class RunOnceNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortList providedPorts() {
    return {InputPort<bool>("then_skip", "true",
                            "after the first run: true skips, false repeats the first result")};
  }

 private:
  NodeStatus tick() override {
    const bool then_skip = getInput<bool>("then_skip").value_or(true);
    if (done_) return then_skip ? NodeStatus::kSkipped : first_result_;
    setStatus(NodeStatus::kRunning);
    const NodeStatus s = child_->executeTick();
    if (isCompleted(s)) {
      done_ = true;
      first_result_ = s;
    }
    return s;
  }
  bool done_ = false;
  NodeStatus first_result_ = NodeStatus::kIdle;
};

// Compiles a script port once per distinct text (the port may point at a blackboard entry).
class ScriptCache {
 public:
  const Script& get(const std::string& code) {
    if (script_.empty() || code != script_.source()) script_ = Script::compile(code);
    return script_;
  }

 private:
  Script script_;
};

class PreconditionNode : public DecoratorNode {
 public:
  PreconditionNode(const std::string& name, NodeConfig config)
      : DecoratorNode(name, std::move(config)) {
    if (auto code = getInputLiteral()) script_.get(*code);  // syntax errors at load time
  }
  static PortList providedPorts() {
    return {Required(InputPort<std::string>("if", "script; the child runs while it holds")),
            InputPort<NodeStatus>("else", "FAILURE", "status returned when the script is false")};
  }

 private:
  std::optional<std::string> getInputLiteral() const {
    for (const PortBinding& b : config().ports) {
      if (b.info->name == "if" && !b.is_reference && !b.literal.empty())
        return b.literal.toString();
    }
    return std::nullopt;
  }
  NodeStatus tick() override {
    const Script& script = script_.get(requireInput<std::string>("if"));
    const NodeStatus otherwise = requireInput<NodeStatus>("else");
    if (!child_running_) {
      child_running_ = Script::truthy(script.run(*config().blackboard, config().enums));
    }
    if (!child_running_) return otherwise;
    const NodeStatus s = child_->executeTick();
    if (isCompleted(s)) child_running_ = false;
    return s;
  }
  void halt() override {
    child_running_ = false;
    DecoratorNode::halt();
  }
  ScriptCache script_;
  bool child_running_ = false;
};

// Timeout: fails (halting the child) when the child is still running msec after it started.
class TimeoutNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortList providedPorts() {
    return {Required(InputPort<unsigned>("msec", "time limit in milliseconds; 0 means none"))};
  }

 private:
  NodeStatus tick() override {
    const unsigned msec = requireInput<unsigned>("msec");
    if (!started_) {
      started_ = true;
      setStatus(NodeStatus::kRunning);
      deadline_ = Clock::now() + std::chrono::milliseconds(msec);
    }
    if (msec > 0 && Clock::now() >= deadline_) {
      resetChild();
      started_ = false;
      return NodeStatus::kFailure;
    }
    const NodeStatus s = child_->executeTick();
    if (isCompleted(s)) {
      started_ = false;
    } else if (msec > 0) {
      waitUntil(deadline_);
    }
    return s;
  }
  void halt() override {
    started_ = false;
    DecoratorNode::halt();
  }
  bool started_ = false;
  Clock::time_point deadline_;
};

// Delay: waits delay_msec from the first tick, then runs the child.
class DelayNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortList providedPorts() {
    return {Required(InputPort<unsigned>("delay_msec", "wait before ticking the child [ms]"))};
  }

 private:
  NodeStatus tick() override {
    const unsigned msec = requireInput<unsigned>("delay_msec");
    if (!started_) {
      started_ = true;
      setStatus(NodeStatus::kRunning);
      deadline_ = Clock::now() + std::chrono::milliseconds(msec);
    }
    if (Clock::now() < deadline_) {
      waitUntil(deadline_);
      return NodeStatus::kRunning;
    }
    const NodeStatus s = child_->executeTick();
    if (isCompleted(s)) started_ = false;
    return s;
  }
  void halt() override {
    started_ = false;
    DecoratorNode::halt();
  }
  bool started_ = false;
  Clock::time_point deadline_;
};

// Loop<T>: pops one item of the queue per tick into "value" and ticks the child with it.
template <typename T>
class LoopNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortList providedPorts() {
    return {Required(BidirectionalPort<SharedQueue<T>>(
                "queue", "items to loop over: a blackboard queue, or literal 'a;b;c'")),
            InputPort<NodeStatus>("if_empty", "SUCCESS",
                                  "status when the queue is empty (SUCCESS, FAILURE, SKIPPED)"),
            OutputPort<T>("value", "the current item")};
  }

 private:
  SharedQueue<T> activationQueue() {
    Value source = getInputValue("queue");
    if (const auto* shared = source.opaquePtr<SharedQueue<T>>()) {
      const bool literal = portEntry("queue") == nullptr;
      // A literal queue restarts on every activation; a blackboard queue is drained in place.
      return literal ? std::make_shared<std::deque<T>>(**shared) : *shared;
    }
    if (const auto* items = source.opaquePtr<std::vector<T>>()) {
      return std::make_shared<std::deque<T>>(items->begin(), items->end());
    }
    if (source.isString()) return TypeTraits<SharedQueue<T>>::parse(source.asStringUnchecked());
    if (source.empty()) return nullptr;
    throw RuntimeError("node " + describe() + ": port 'queue' holds a " + source.typeName() +
                       ", expected " + TypeTraits<SharedQueue<T>>::name());
  }

  NodeStatus tick() override {
    if (status() == NodeStatus::kIdle) {
      child_running_ = false;
      queue_ = activationQueue();
    } else if (!child_running_ && portEntry("queue") != nullptr) {
      // A queue shared through the blackboard may have been replaced by the child.
      Value source = getInputValue("queue");
      if (const auto* shared = source.opaquePtr<SharedQueue<T>>()) queue_ = *shared;
    }
    if (!child_running_) {
      if (!queue_ || queue_->empty()) return requireInput<NodeStatus>("if_empty");
      T item = queue_->front();
      queue_->pop_front();
      if (portEntry("value") != nullptr) setOutput("value", item);
    }
    setStatus(NodeStatus::kRunning);
    const NodeStatus s = child_->executeTick();
    child_running_ = s == NodeStatus::kRunning;
    if (s == NodeStatus::kFailure) return NodeStatus::kFailure;
    return NodeStatus::kRunning;
  }

  SharedQueue<T> queue_;
  bool child_running_ = false;
};

class SubTreeNode : public DecoratorNode {
 public:
  SubTreeNode(const std::string& name, NodeConfig config, std::string subtree_id)
      : DecoratorNode(name, std::move(config)), subtree_id_(std::move(subtree_id)) {}
  [[nodiscard]] NodeKind kind() const override { return NodeKind::kSubTree; }
  [[nodiscard]] const std::string& subtreeId() const { return subtree_id_; }

 private:
  NodeStatus tick() override {
    if (status() == NodeStatus::kIdle) setStatus(NodeStatus::kRunning);
    return child_->executeTick();
  }
  std::string subtree_id_;
};

template <typename Node, typename... Args>
void add(Factory& factory, const std::string& id, const std::string& description, Args... args) {
  PortList ports;
  if constexpr (detail::HasProvidedPorts<Node>::value) ports = Node::providedPorts();
  factory.registerBuilder(
      NodeManifest{id, NodeKind::kDecorator, std::move(ports), description, true},
      [args...](const std::string& name, NodeConfig config) -> std::unique_ptr<TreeNode> {
        return std::make_unique<Node>(name, std::move(config), args...);
      });
}

}  // namespace

std::unique_ptr<TreeNode> makeSubTreeNode(const std::string& name, NodeConfig config,
                                          const std::string& subtree_id) {
  return std::make_unique<SubTreeNode>(name, std::move(config), subtree_id);
}

namespace detail {

void registerBuiltinDecorators(Factory& factory) {
  add<InverterNode>(factory, "Inverter", "swaps SUCCESS and FAILURE of its child");
  add<ForceStatusNode>(factory, "ForceSuccess", "SUCCESS whenever the child completes",
                       NodeStatus::kSuccess);
  add<ForceStatusNode>(factory, "ForceFailure", "FAILURE whenever the child completes",
                       NodeStatus::kFailure);
  add<RetryNode>(factory, "RetryUntilSuccessful", "re-runs a failing child num_attempts times");
  add<RepeatNode>(factory, "Repeat", "runs a succeeding child num_cycles times");
  add<KeepRunningUntilFailureNode>(factory, "KeepRunningUntilFailure",
                                   "RUNNING while the child succeeds; FAILURE when it fails");
  add<RunOnceNode>(factory, "RunOnce", "runs its child only once");
  add<PreconditionNode>(factory, "Precondition",
                        "runs the child when the script holds, else returns 'else'");
  add<TimeoutNode>(factory, "Timeout", "halts the child and fails after msec");
  add<DelayNode>(factory, "Delay", "waits delay_msec before running the child");
  add<LoopNode<int>>(factory, "LoopInt", "runs the child once per integer in the queue");
  add<LoopNode<double>>(factory, "LoopDouble", "runs the child once per real in the queue");
  add<LoopNode<std::string>>(factory, "LoopString", "runs the child once per string in the queue");
  add<LoopNode<bool>>(factory, "LoopBool", "runs the child once per bool in the queue");
  factory.registerBuilder(
      NodeManifest{"SubTree",
                   NodeKind::kSubTree,
                   {InputPort<bool>("_autoremap", "false",
                                    "let the subtree read and write the parent's entries")},
                   "runs another <BehaviorTree> with its own blackboard",
                   true},
      [](const std::string& name, NodeConfig config) {
        return makeSubTreeNode(name, std::move(config), name);
      });
}

}  // namespace detail
}  // namespace tactex::bt
