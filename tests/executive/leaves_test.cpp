// Leaves: AlwaysSuccess/AlwaysFailure, Script, ScriptCondition, SetBlackboard, UnsetBlackboard
// and Sleep.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <ostream>
#include <string>

#include "tactex/executive/blackboard.hpp"
#include "tactex/executive/errors.hpp"
#include "tactex/executive/factory.hpp"
#include "tactex/executive/tree.hpp"
#include "tactex/executive/tree_node.hpp"

namespace tactex::bt {

// Lets gtest print statuses by name in this file.
[[maybe_unused]] static void PrintTo(NodeStatus status, std::ostream* os) {
  *os << toString(status);
}

namespace {

constexpr NodeStatus kRunning = NodeStatus::kRunning;
constexpr NodeStatus kSuccess = NodeStatus::kSuccess;
constexpr NodeStatus kFailure = NodeStatus::kFailure;
constexpr NodeStatus kSkipped = NodeStatus::kSkipped;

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
[[maybe_unused]] std::string say(const std::string& tag) {
  return "<Script code=\"log := log .. '" + tag + "'\"/>";
}
// A ScriptCondition that appends `tag` to "log" and fails.
[[maybe_unused]] std::string sayFail(const std::string& tag) {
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

long long millisSince(Clock::time_point start) {
  return std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start).count();
}

// ---- AlwaysSuccess / AlwaysFailure ----------------------------------------------------------

using ConstantLeafTest = ControlTest;

TEST_F(ConstantLeafTest, AlwaysSuccessSucceeds) {
  load("<AlwaysSuccess/>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kSuccess);
  EXPECT_EQ(tree_.tickExactlyOnce(), kSuccess);
}

TEST_F(ConstantLeafTest, AlwaysFailureFails) {
  load("<AlwaysFailure/>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kFailure);
  EXPECT_EQ(tree_.tickExactlyOnce(), kFailure);
}

// ---- Script ---------------------------------------------------------------------------------

using ScriptLeafTest = ControlTest;

TEST_F(ScriptLeafTest, RunsItsStatementsInOrder) {
  load("<Script code=\"a := 1; b := a + 2; a := 10\"/>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kSuccess);
  EXPECT_EQ(num("a"), 10);
  EXPECT_EQ(num("b"), 3);
}

TEST_F(ScriptLeafTest, SucceedsWhateverTheScriptValue) {
  load("<Script code=\"false\"/>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kSuccess);
}

TEST_F(ScriptLeafTest, RunsOnEveryTick) {
  board_->set("n", Value(0));
  load("<Script code=\"n += 1\"/>");
  tree_.tickOnce();
  tree_.tickOnce();
  EXPECT_EQ(num("n"), 2);
}

TEST_F(ScriptLeafTest, EvaluationErrorIsThrown) {
  load("<Script code=\"x := undefined_name + 1\"/>");
  EXPECT_THROW(tree_.tickOnce(), RuntimeError);
}

TEST_F(ScriptLeafTest, SyntaxErrorIsRejectedWhenTheTreeIsBuilt) {
  EXPECT_THROW(load("<Script code=\"a := \"/>"), Error);
}

TEST_F(ScriptLeafTest, CodeFromTheBlackboardIsRecompiledWhenItChanges) {
  board_->set("src", Value("n := 5"));
  load("<Script code=\"{src}\"/>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(num("n"), 5);
  board_->set("src", Value("n := 7"));
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(num("n"), 7);
}

// ---- ScriptCondition ------------------------------------------------------------------------

using ScriptConditionTest = ControlTest;

TEST_F(ScriptConditionTest, TrueIsSuccessAndFalseIsFailure) {
  board_->set("x", Value(3));
  load("<ScriptCondition code=\"x > 2\"/>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  board_->set("x", Value(1));
  EXPECT_EQ(tree_.tickOnce(), kFailure);
}

TEST_F(ScriptConditionTest, StatementsBeforeTheLastOneRunForTheirEffects) {
  load("<ScriptCondition code=\"m := 4; m == 4\"/>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(num("m"), 4);
}

// ---- SetBlackboard / UnsetBlackboard --------------------------------------------------------

using SetBlackboardTest = ControlTest;

TEST_F(SetBlackboardTest, StoresLiteralTextAsAString) {
  load("<SetBlackboard output_key=\"k\" value=\"42\"/>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  const Value stored = board_->get("k");
  ASSERT_TRUE(stored.isString());
  EXPECT_EQ(stored.asStringUnchecked(), "42");
}

TEST_F(SetBlackboardTest, CopiesAReferencedEntryWithItsType) {
  board_->set("src", Value(7));
  load("<SetBlackboard output_key=\"dst\" value=\"{src}\"/>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  const Value stored = board_->get("dst");
  ASSERT_EQ(stored.kind(), Value::Kind::kInt);
  EXPECT_EQ(stored.asIntUnchecked(), 7);
}

TEST_F(SetBlackboardTest, ParsesTextIntoAnExistingTypedEntry) {
  board_->setTyped("dst", 5);
  load("<SetBlackboard output_key=\"dst\" value=\"42\"/>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  const Value stored = board_->get("dst");
  ASSERT_EQ(stored.kind(), Value::Kind::kInt);
  EXPECT_EQ(stored.asIntUnchecked(), 42);
}

TEST_F(SetBlackboardTest, TextThatDoesNotParseIntoTheTypedEntryIsAnError) {
  board_->setTyped("dst", 5);
  load("<SetBlackboard output_key=\"dst\" value=\"abc\"/>");
  EXPECT_THROW(tree_.tickOnce(), Error);
}

TEST_F(SetBlackboardTest, EntryCreatedByACopyTakesTheSourceType) {
  board_->setTyped("src", 7);
  load(
      "<Sequence><SetBlackboard output_key=\"dst\" value=\"{src}\"/>"
      "<SetBlackboard output_key=\"dst\" value=\"42\"/></Sequence>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  const Value stored = board_->get("dst");
  ASSERT_EQ(stored.kind(), Value::Kind::kInt);  // the text was parsed as the copied int type
  EXPECT_EQ(stored.asIntUnchecked(), 42);
}

TEST_F(SetBlackboardTest, OutputKeyGivenAsAReferenceNamesTheTargetEntry) {
  board_->set("target", Value("dest"));
  load("<SetBlackboard output_key=\"{target}\" value=\"hi\"/>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(board_->get<std::string>("dest").value_or("<unset>"), "hi");
  EXPECT_EQ(board_->get<std::string>("target").value_or("<unset>"), "dest");
}

// The {nowhere} entry exists from the moment the tree is built (as in BehaviorTree.CPP), but
// holds nothing: there is nothing to copy, which is a FAILURE, and dst is not created.
TEST_F(SetBlackboardTest, CopyingFromAnEntryWithoutValueFails) {
  load("<SetBlackboard output_key=\"dst\" value=\"{nowhere}\"/>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(board_->find("dst"), nullptr);
}

using UnsetBlackboardTest = ControlTest;

TEST_F(UnsetBlackboardTest, RemovesTheEntry) {
  board_->set("k", Value(1));
  load("<UnsetBlackboard key=\"k\"/>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_TRUE(board_->get("k").empty());
}

TEST_F(UnsetBlackboardTest, ScriptsNoLongerSeeTheRemovedEntry) {
  board_->set("k", Value(1));
  load("<Sequence><UnsetBlackboard key=\"k\"/><Script code=\"x := k\"/></Sequence>");
  EXPECT_THROW(tree_.tickOnce(), RuntimeError);
}

TEST_F(UnsetBlackboardTest, MissingKeyStillSucceeds) {
  load("<UnsetBlackboard key=\"never_set\"/>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
}

// ---- Sleep ----------------------------------------------------------------------------------

using SleepTest = ControlTest;

TEST_F(SleepTest, IsRunningUntilTheTimeHasPassed) {
  load("<Sleep msec=\"200\"/>");
  const auto start = Clock::now();
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_LT(millisSince(start), 150);  // ticking a Sleep does not block
}

TEST_F(SleepTest, TickWhileRunningReturnsAboutMsecLater) {
  load("<Sleep msec=\"60\"/>");
  const auto start = Clock::now();
  EXPECT_EQ(tree_.tickWhileRunning(std::chrono::milliseconds(1000)), kSuccess);
  const long long elapsed = millisSince(start);
  EXPECT_GE(elapsed, 60);
  EXPECT_LT(elapsed, 400);  // woken when the time is up, not after the 1 s sleep limit
}

TEST_F(SleepTest, ZeroSucceedsAtOnce) {
  load("<Sleep msec=\"0\"/>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kSuccess);
}

TEST_F(SleepTest, StartsOverOnTheNextActivation) {
  load("<Sleep msec=\"30\"/>");
  EXPECT_EQ(tree_.tickWhileRunning(), kSuccess);
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
}

TEST_F(SleepTest, HaltedSleepStartsOverWhenTickedAgain) {
  load("<Sleep msec=\"60\"/>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  tree_.haltTree();
  const auto start = Clock::now();
  EXPECT_EQ(tree_.tickWhileRunning(std::chrono::milliseconds(1000)), kSuccess);
  EXPECT_GE(millisSince(start), 60);
}

}  // namespace
}  // namespace tactex::bt
