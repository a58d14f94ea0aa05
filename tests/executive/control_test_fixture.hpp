// Shared fixture of the control-node, decorator and leaf suites: a factory with a "Busy" node
// that stays RUNNING for a given number of ticks, and helpers that load a one-tree document
// and read the blackboard log the trees write.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <ostream>
#include <string>

#include "tactex/executive/blackboard.hpp"
#include "tactex/executive/factory.hpp"
#include "tactex/executive/tree.hpp"
#include "tactex/executive/tree_node.hpp"

namespace tactex::bt {

// Lets gtest print statuses by name.
inline void PrintTo(NodeStatus status, std::ostream* os) {
  *os << toString(status);
}

namespace test {

inline constexpr NodeStatus kRunning = NodeStatus::kRunning;
inline constexpr NodeStatus kSuccess = NodeStatus::kSuccess;
inline constexpr NodeStatus kFailure = NodeStatus::kFailure;
inline constexpr NodeStatus kSkipped = NodeStatus::kSkipped;

// What one Busy node instance went through.
struct Probe {
  int starts = 0;  // onStart() calls
  int ticks = 0;   // onStart() + onRunning() calls
  int halts = 0;   // onHalted() calls
};
using Probes = std::map<std::string, Probe>;

// Stays RUNNING for `cycles` ticks (-1: forever), then returns `result`. Every tick appends the
// node's name to the blackboard entry "log".
class BusyNode : public StatefulActionNode {
 public:
  BusyNode(const std::string& name, NodeConfig config, Probes* probes)
      : StatefulActionNode(name, std::move(config)), probes_(probes) {}
  static PortList providedPorts() {
    return {InputPort<int>("cycles", "1", "RUNNING ticks before finishing; -1 never finishes"),
            InputPort<NodeStatus>("result", "SUCCESS", "status once the RUNNING ticks are over")};
  }

 private:
  NodeStatus onStart() override {
    ++probe().starts;
    left_ = requireInput<int>("cycles");
    return step();
  }
  NodeStatus onRunning() override { return step(); }
  void onHalted() override { ++probe().halts; }

  NodeStatus step() {
    ++probe().ticks;
    Blackboard& board = *config().blackboard;
    board.set("log", Value(board.get<std::string>("log").value_or("") + name()));
    if (left_ == 0) return requireInput<NodeStatus>("result");
    if (left_ > 0) --left_;
    return NodeStatus::kRunning;
  }
  Probe& probe() { return (*probes_)[name()]; }

  Probes* probes_;
  int left_ = 0;
};

// A Script that appends `tag` to "log" (SUCCESS).
inline std::string say(const std::string& tag) {
  return "<Script code=\"log := log .. '" + tag + "'\"/>";
}
// A ScriptCondition that appends `tag` to "log" and fails.
inline std::string sayFail(const std::string& tag) {
  return "<ScriptCondition code=\"log := log .. '" + tag + "'; false\"/>";
}

class ControlTest : public ::testing::Test {
 protected:
  ControlTest() {
    factory_.registerBuilder(
        NodeManifest{"Busy", NodeKind::kAction, BusyNode::providedPorts(), "", false},
        [this](const std::string& name, NodeConfig config) -> std::unique_ptr<TreeNode> {
          return std::make_unique<BusyNode>(name, std::move(config), &probes_);
        });
    board_->set("log", Value(std::string()));
  }

  void load(const std::string& body) {
    tree_ = factory_.createTreeFromText(
        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\">" + body + "</BehaviorTree></root>",
        board_);
  }
  std::string log() { return board_->get<std::string>("log").value_or("<no log>"); }
  std::int64_t num(const std::string& key) {
    return board_->get<std::int64_t>(key).value_or(-1000);
  }

  Probes probes_;
  Factory factory_;
  Blackboard::Ptr board_ = Blackboard::create();
  Tree tree_;
};

using Clock = std::chrono::steady_clock;

inline long long millisSince(Clock::time_point start) {
  return std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start).count();
}

}  // namespace test
}  // namespace tactex::bt
