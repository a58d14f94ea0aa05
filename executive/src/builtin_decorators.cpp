// Decorators: status rewrites, loops, retries, time limits, RunOnce, Precondition, Loop<T>,
// and the SubTree node.
#include <chrono>

#include "builtin_nodes.hpp"
#include "tactex/executive/errors.hpp"

namespace tactex::bt {
namespace {

using detail::throwIdleChild;

using Clock = std::chrono::steady_clock;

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

// RetryUntilSuccessful (kRepeatOn = FAILURE) and Repeat (kRepeatOn = SUCCESS): re-run the
// child while it returns kRepeatOn, up to the port's count (-1: forever). A child that finished
// within the tick makes the node yield to the tree, so reactive ancestors re-check.
template <NodeStatus kRepeatOn>
class CountedLoopNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortList providedPorts() {
    if constexpr (kRetry) {
      return {Required(InputPort<int>(kPort, "attempts before failing; -1 retries forever"))};
    } else {
      return {Required(InputPort<int>(kPort, "successes to repeat; -1 repeats forever"))};
    }
  }

 private:
  static constexpr bool kRetry = kRepeatOn == NodeStatus::kFailure;
  static constexpr const char* kPort = kRetry ? "num_attempts" : "num_cycles";

  NodeStatus tick() override {
    int limit = requireInput<int>(kPort);
    bool again = count_ < limit || limit == -1;
    setStatus(NodeStatus::kRunning);
    while (again) {
      const NodeStatus before = child_->status();
      const NodeStatus s = child_->executeTick();
      if (s == NodeStatus::kRunning) return s;
      if (s == NodeStatus::kIdle) throwIdleChild(*this);
      resetChild();
      if (s == NodeStatus::kSkipped) return s;  // the count is kept
      if (s != kRepeatOn) {
        count_ = 0;
        return s;
      }
      ++count_;
      if constexpr (kRetry) {
        // The budget may have changed on the blackboard while the child ran.
        if (auto updated = getInput<int>(kPort)) limit = *updated;
      }
      again = count_ < limit || limit == -1;
      if (before == NodeStatus::kIdle && again) {
        emitWakeUpSignal();
        return NodeStatus::kRunning;
      }
    }
    count_ = 0;
    return kRepeatOn;
  }
  void halt() override {
    count_ = 0;
    DecoratorNode::halt();
  }
  int count_ = 0;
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

class PreconditionNode : public DecoratorNode {
 public:
  PreconditionNode(const std::string& name, NodeConfig config)
      : DecoratorNode(name, std::move(config)), script_(*this, "if") {}
  static PortList providedPorts() {
    return {Required(InputPort<std::string>("if", "script; the child runs while it holds")),
            InputPort<NodeStatus>("else", "FAILURE", "status returned when the script is false")};
  }

 private:
  NodeStatus tick() override {
    const NodeStatus otherwise = requireInput<NodeStatus>("else");
    if (!child_running_) child_running_ = Script::truthy(script_.run(*this));
    if (!child_running_) return otherwise;
    const NodeStatus s = child_->executeTick();
    if (isCompleted(s)) child_running_ = false;
    return s;
  }
  void halt() override {
    child_running_ = false;
    DecoratorNode::halt();
  }
  detail::PortScript script_;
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
    throw NodeExecutionError("node " + describe() + ": port 'queue' holds a " + source.typeName() +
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

}  // namespace

std::unique_ptr<TreeNode> makeSubTreeNode(const std::string& name, NodeConfig config,
                                          const std::string& subtree_id) {
  return std::make_unique<SubTreeNode>(name, std::move(config), subtree_id);
}

namespace detail {

void registerBuiltinDecorators(Factory& factory) {
  registerBuiltin<InverterNode>(factory, "Inverter", "swaps SUCCESS and FAILURE of its child");
  registerBuiltin<ForceStatusNode>(factory, "ForceSuccess", "SUCCESS whenever the child completes",
                                   NodeStatus::kSuccess);
  registerBuiltin<ForceStatusNode>(factory, "ForceFailure", "FAILURE whenever the child completes",
                                   NodeStatus::kFailure);
  registerBuiltin<CountedLoopNode<NodeStatus::kFailure>>(
      factory, "RetryUntilSuccessful", "re-runs a failing child num_attempts times");
  registerBuiltin<CountedLoopNode<NodeStatus::kSuccess>>(
      factory, "Repeat", "runs a succeeding child num_cycles times");
  registerBuiltin<KeepRunningUntilFailureNode>(
      factory, "KeepRunningUntilFailure",
      "RUNNING while the child succeeds; FAILURE when it fails");
  registerBuiltin<RunOnceNode>(factory, "RunOnce", "runs its child only once");
  registerBuiltin<PreconditionNode>(factory, "Precondition",
                                    "runs the child when the script holds, else returns 'else'");
  registerBuiltin<TimeoutNode>(factory, "Timeout", "halts the child and fails after msec");
  registerBuiltin<DelayNode>(factory, "Delay", "waits delay_msec before running the child");
  registerBuiltin<LoopNode<int>>(factory, "LoopInt",
                                 "runs the child once per integer in the queue");
  registerBuiltin<LoopNode<double>>(factory, "LoopDouble",
                                    "runs the child once per real in the queue");
  registerBuiltin<LoopNode<std::string>>(factory, "LoopString",
                                         "runs the child once per string in the queue");
  registerBuiltin<LoopNode<bool>>(factory, "LoopBool", "runs the child once per bool in the queue");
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
