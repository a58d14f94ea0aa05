// Control nodes: Sequence and Fallback families, Parallel, IfThenElse, WhileDoElse, Switch.
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <set>

#include "builtin_nodes.hpp"
#include "tactex/executive/errors.hpp"

namespace tactex::bt {
namespace {

using detail::throwIdleChild;

// Sequence (stop_on = FAILURE) and Fallback (stop_on = SUCCESS): children in order, resuming
// at the running one. Async styles yield to the tree after a child that finished within the
// tick; WithMemory (SequenceWithMemory) also keeps its place after stopping and after a halt.
class OrderedNode : public ControlNode {
 public:
  enum class Style { kPlain, kAsync, kWithMemory };
  OrderedNode(const std::string& name, NodeConfig config, NodeStatus stop_on, Style style)
      : ControlNode(name, std::move(config)), stop_on_(stop_on), style_(style) {}

 private:
  NodeStatus tick() override {
    if (!isActive(status())) skipped_ = 0;
    setStatus(NodeStatus::kRunning);
    const std::size_t n = children_.size();
    while (current_ < n) {
      TreeNode* child = children_[current_];
      const NodeStatus before = child->status();
      const NodeStatus s = child->executeTick();
      if (s == NodeStatus::kRunning) return s;
      if (s == NodeStatus::kIdle) throwIdleChild(*this);
      if (s == stop_on_) {
        if (style_ == Style::kWithMemory) {
          for (std::size_t i = current_; i < n; ++i)
            haltChild(i);
        } else {
          resetChildren();
          current_ = 0;
        }
        return s;
      }
      ++current_;
      if (s == NodeStatus::kSkipped) {
        ++skipped_;
      } else if (style_ != Style::kPlain && before == NodeStatus::kIdle && current_ < n) {
        // A child that finished within this tick: yield so reactive ancestors re-check.
        emitWakeUpSignal();
        return NodeStatus::kRunning;
      }
    }
    const bool all_skipped = skipped_ == n;
    resetChildren();
    current_ = 0;
    skipped_ = 0;
    if (all_skipped) return NodeStatus::kSkipped;
    return stop_on_ == NodeStatus::kFailure ? NodeStatus::kSuccess : NodeStatus::kFailure;
  }

  void halt() override {
    if (style_ != Style::kWithMemory) current_ = 0;  // memory survives a halt
    skipped_ = 0;
    ControlNode::halt();
  }

  NodeStatus stop_on_;
  Style style_;
  std::size_t current_ = 0;
  std::size_t skipped_ = 0;
};

// ReactiveSequence (stop_on = FAILURE) and ReactiveFallback (stop_on = SUCCESS): every tick
// starts again from the first child; a RUNNING child halts all the others.
class ReactiveNode : public ControlNode {
 public:
  ReactiveNode(const std::string& name, NodeConfig config, NodeStatus stop_on)
      : ControlNode(name, std::move(config)), stop_on_(stop_on) {}

 private:
  NodeStatus tick() override {
    bool all_skipped = true;
    setStatus(NodeStatus::kRunning);
    const std::size_t n = children_.size();
    for (std::size_t i = 0; i < n; ++i) {
      const NodeStatus s = children_[i]->executeTick();
      all_skipped = all_skipped && s == NodeStatus::kSkipped;
      if (s == NodeStatus::kRunning) {
        for (std::size_t j = 0; j < n; ++j) {
          if (j != i) haltChild(j);
        }
        return NodeStatus::kRunning;
      }
      if (s == stop_on_) {
        resetChildren();
        return s;
      }
      if (s == NodeStatus::kSkipped) haltChild(i);  // so its precondition is checked again
      if (s == NodeStatus::kIdle) throwIdleChild(*this);
    }
    resetChildren();
    if (all_skipped) return NodeStatus::kSkipped;
    return stop_on_ == NodeStatus::kFailure ? NodeStatus::kSuccess : NodeStatus::kFailure;
  }

  NodeStatus stop_on_;
};

int resolveThreshold(int requested, std::size_t n) {
  if (requested >= 0) return requested;
  return std::max(static_cast<int>(n) + requested + 1, 0);
}

class ParallelNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortList providedPorts() {
    return {InputPort<int>("success_count", "-1",
                           "children that must succeed; -1 means all, -2 all but one..."),
            InputPort<int>("failure_count", "1",
                           "children that must fail; -1 means all, -2 all but one...")};
  }

 private:
  NodeStatus tick() override {
    const int success_port = requireInput<int>("success_count");
    const int failure_port = requireInput<int>("failure_count");
    const std::size_t n = children_.size();
    const int success_needed = resolveThreshold(success_port, n);
    const int failure_needed = resolveThreshold(failure_port, n);
    if (static_cast<int>(n) < success_needed || static_cast<int>(n) < failure_needed) {
      throw NodeExecutionError(
          "node " + describe() + ": " + std::to_string(n) +
          " children can never reach success_count=" + std::to_string(success_port) +
          " / failure_count=" + std::to_string(failure_port));
    }
    setStatus(NodeStatus::kRunning);
    int skipped = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (completed_.count(i) == 0) {
        switch (children_[i]->executeTick()) {
          case NodeStatus::kSkipped:
            ++skipped;
            break;
          case NodeStatus::kSuccess:
            completed_.insert(i);
            ++successes_;
            break;
          case NodeStatus::kFailure:
            completed_.insert(i);
            ++failures_;
            break;
          case NodeStatus::kRunning:
            break;
          case NodeStatus::kIdle:
            throwIdleChild(*this);
        }
      }
      // Thresholds are checked after each child, so later children may not be ticked.
      if (successes_ >= success_needed ||
          (success_port < 0 && successes_ + skipped >= success_needed)) {
        finish();
        return NodeStatus::kSuccess;
      }
      if (static_cast<int>(n) - failures_ < success_needed || failures_ == failure_needed) {
        finish();
        return NodeStatus::kFailure;
      }
    }
    return skipped == static_cast<int>(n) ? NodeStatus::kSkipped : NodeStatus::kRunning;
  }

  void finish() {
    clear();
    resetChildren();
  }
  void clear() {
    completed_.clear();
    successes_ = 0;
    failures_ = 0;
  }
  void halt() override {
    clear();
    ControlNode::halt();
  }

  std::set<std::size_t> completed_;
  int successes_ = 0;
  int failures_ = 0;
};

class ParallelAllNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortList providedPorts() {
    return {InputPort<int>("max_failures", "1",
                           "failures that make the node fail once all children are done; "
                           "negative values count from the number of children")};
  }

 private:
  NodeStatus tick() override {
    const std::size_t n = children_.size();
    const int failure_needed = resolveThreshold(requireInput<int>("max_failures"), n);
    if (static_cast<int>(n) < failure_needed) {
      throw NodeExecutionError(
          "node " + describe() + ": " + std::to_string(n) +
          " children can never reach max_failures=" + std::to_string(failure_needed));
    }
    setStatus(NodeStatus::kRunning);
    std::size_t skipped = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (completed_.count(i) != 0) continue;
      switch (children_[i]->executeTick()) {
        case NodeStatus::kSuccess:
          completed_.insert(i);
          break;
        case NodeStatus::kFailure:
          completed_.insert(i);
          ++failures_;
          break;
        case NodeStatus::kSkipped:
          ++skipped;
          break;
        case NodeStatus::kRunning:
          break;
        case NodeStatus::kIdle:
          throwIdleChild(*this);
      }
    }
    if (skipped == n) return NodeStatus::kSkipped;
    if (skipped + completed_.size() < n) return NodeStatus::kRunning;
    resetChildren();
    const bool failed = failures_ >= failure_needed;
    completed_.clear();
    failures_ = 0;
    return failed ? NodeStatus::kFailure : NodeStatus::kSuccess;
  }

  void halt() override {
    completed_.clear();
    failures_ = 0;
    ControlNode::halt();
  }

  std::set<std::size_t> completed_;
  int failures_ = 0;
};

// IfThenElse: the condition is ticked once per activation; the chosen branch then runs to the
// end without the condition being looked at again.
class IfThenElseNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  [[nodiscard]] std::size_t minChildren() const override { return 2; }
  [[nodiscard]] std::size_t maxChildren() const override { return 3; }

 private:
  NodeStatus tick() override {
    setStatus(NodeStatus::kRunning);
    if (branch_ == 0) {
      switch (children_[0]->executeTick()) {
        case NodeStatus::kRunning:
          return NodeStatus::kRunning;
        case NodeStatus::kSuccess:
          branch_ = 1;
          break;
        case NodeStatus::kFailure:
          if (children_.size() < 3) return NodeStatus::kFailure;
          branch_ = 2;
          break;
        case NodeStatus::kSkipped:
          resetChildren();
          return NodeStatus::kSkipped;
        case NodeStatus::kIdle:
          throwIdleChild(*this);
      }
    }
    const NodeStatus s = children_[branch_]->executeTick();
    if (s == NodeStatus::kRunning) return s;
    resetChildren();
    branch_ = 0;
    return s;
  }
  void halt() override {
    branch_ = 0;
    ControlNode::halt();
  }

  std::size_t branch_ = 0;
};

// WhileDoElse: the reactive IfThenElse; the condition is ticked every time and a change of
// answer halts the branch that was running.
class WhileDoElseNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  [[nodiscard]] std::size_t minChildren() const override { return 2; }
  [[nodiscard]] std::size_t maxChildren() const override { return 3; }

 private:
  NodeStatus tick() override {
    setStatus(NodeStatus::kRunning);
    const NodeStatus condition = children_[0]->executeTick();
    if (condition == NodeStatus::kRunning) return condition;
    NodeStatus s = NodeStatus::kSkipped;  // a skipped condition skips the whole node
    if (condition == NodeStatus::kSuccess) {
      if (children_.size() == 3) haltChild(2);
      s = children_[1]->executeTick();
    } else if (condition == NodeStatus::kFailure) {
      if (children_.size() == 3) {
        haltChild(1);
        s = children_[2]->executeTick();
      } else {
        s = NodeStatus::kFailure;
      }
    }
    if (s == NodeStatus::kRunning) return s;
    resetChildren();
    return s;
  }
};

// Switch: compares "variable" with case_1..case_N as text, then as whole decimal integers
// (enum names resolve), then as whole decimal reals within float epsilon; the last child is
// the default. Like BehaviorTree.CPP, no sign, hex or blanks are accepted around numbers.
std::optional<double> switchNumber(const std::string& text, const EnumTable* enums,
                                   bool& is_integer) {
  if (enums != nullptr) {
    auto it = enums->find(text);
    if (it != enums->end()) {
      is_integer = true;
      return static_cast<double>(it->second);
    }
  }
  const char* end = text.data() + text.size();
  std::int64_t integer = 0;
  auto [int_end, int_ec] = std::from_chars(text.data(), end, integer);
  if (int_ec == std::errc() && int_end == end) {
    is_integer = true;
    return static_cast<double>(integer);
  }
  double real = 0.0;
  auto [real_end, real_ec] = std::from_chars(text.data(), end, real);
  if (real_ec == std::errc() && real_end == end) {
    is_integer = false;
    return real;
  }
  return std::nullopt;
}

bool caseMatches(const std::string& a, const std::string& b, const EnumTable* enums) {
  if (a == b) return true;
  bool a_integer = false;
  bool b_integer = false;
  const auto x = switchNumber(a, enums, a_integer);
  const auto y = switchNumber(b, enums, b_integer);
  if (!x || !y) return false;
  if (a_integer && b_integer) return *x == *y;
  return std::abs(*x - *y) <= static_cast<double>(std::numeric_limits<float>::epsilon());
}

template <std::size_t kCases>
class SwitchNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortList providedPorts() {
    PortList ports{InputPort<std::string>("variable", "the value to compare with each case")};
    for (std::size_t i = 1; i <= kCases; ++i) {
      ports.push_back(InputPort<std::string>("case_" + std::to_string(i), "a value to match"));
    }
    return ports;
  }
  [[nodiscard]] std::size_t minChildren() const override { return kCases + 1; }
  [[nodiscard]] std::size_t maxChildren() const override { return kCases + 1; }

 private:
  NodeStatus tick() override {
    std::size_t match = kCases;
    if (auto variable = getInput<std::string>("variable")) {
      for (std::size_t i = 0; i < kCases; ++i) {
        auto value = getInput<std::string>(kCaseNames[i]);
        if (value && caseMatches(*variable, *value, config().enums)) {
          match = i;
          break;
        }
      }
    }
    if (running_ >= 0 && static_cast<std::size_t>(running_) != match) {
      haltChild(static_cast<std::size_t>(running_));
    }
    const NodeStatus s = children_[match]->executeTick();
    if (s == NodeStatus::kSkipped) {
      running_ = -1;
    } else if (s == NodeStatus::kRunning) {
      running_ = static_cast<int>(match);
    } else {
      resetChildren();
      running_ = -1;
    }
    return s;
  }
  void halt() override {
    running_ = -1;
    ControlNode::halt();
  }

  static constexpr std::array<const char*, 6> kCaseNames{"case_1", "case_2", "case_3",
                                                         "case_4", "case_5", "case_6"};
  int running_ = -1;
};

}  // namespace

namespace detail {

void registerBuiltinControls(Factory& factory) {
  using Style = OrderedNode::Style;
  constexpr NodeStatus kFailure = NodeStatus::kFailure;
  constexpr NodeStatus kSuccess = NodeStatus::kSuccess;
  registerBuiltin<OrderedNode>(factory, "Sequence", "ticks children in order until one fails",
                               kFailure, Style::kPlain);
  registerBuiltin<OrderedNode>(factory, "AsyncSequence",
                               "a Sequence that yields to the tree between children", kFailure,
                               Style::kAsync);
  registerBuiltin<OrderedNode>(
      factory, "SequenceWithMemory",
      "a Sequence that resumes after the last successful child, even after failing", kFailure,
      Style::kWithMemory);
  registerBuiltin<ReactiveNode>(
      factory, "ReactiveSequence",
      "re-ticks every child from the first on each tick; fails on the first failure", kFailure);
  registerBuiltin<OrderedNode>(factory, "Fallback", "ticks children in order until one succeeds",
                               kSuccess, Style::kPlain);
  registerBuiltin<OrderedNode>(factory, "AsyncFallback",
                               "a Fallback that yields to the tree between children", kSuccess,
                               Style::kAsync);
  registerBuiltin<ReactiveNode>(
      factory, "ReactiveFallback",
      "re-ticks every child from the first on each tick; succeeds on the first success", kSuccess);
  registerBuiltin<ParallelNode>(factory, "Parallel",
                                "ticks all children; thresholds decide the result");
  registerBuiltin<ParallelAllNode>(factory, "ParallelAll",
                                   "ticks all children until every one is done; counts failures");
  registerBuiltin<IfThenElseNode>(
      factory, "IfThenElse", "condition once, then the second (SUCCESS) or third (FAILURE) child");
  registerBuiltin<WhileDoElseNode>(
      factory, "WhileDoElse", "re-checks the condition every tick; runs the second or third child");
  const char* const kSwitch = "runs the child whose case matches variable";
  registerBuiltin<SwitchNode<2>>(factory, "Switch2", kSwitch);
  registerBuiltin<SwitchNode<3>>(factory, "Switch3", kSwitch);
  registerBuiltin<SwitchNode<4>>(factory, "Switch4", kSwitch);
  registerBuiltin<SwitchNode<5>>(factory, "Switch5", kSwitch);
  registerBuiltin<SwitchNode<6>>(factory, "Switch6", kSwitch);
}

}  // namespace detail
}  // namespace tactex::bt
