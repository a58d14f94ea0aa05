// Halting: a halt reaches every RUNNING descendant, _onHalted runs innermost first and only for
// nodes that were RUNNING, Tree::haltTree, and ticking a finished or halted tree again.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tactex/executive/blackboard.hpp"
#include "tactex/executive/errors.hpp"
#include "tactex/executive/factory.hpp"
#include "tactex/executive/tree.hpp"
#include "tactex/executive/tree_node.hpp"

namespace tactex::bt {
namespace {

// What the test nodes did, by instance name.
struct Journal {
  std::vector<std::string> halted;  // onHalted calls, in order
  std::map<std::string, int> starts;
  std::map<std::string, int> runs;
  std::map<std::string, int> ticks;
};

// RUNNING until halted.
class Busy : public StatefulActionNode {
 public:
  Busy(const std::string& name, NodeConfig config, Journal* journal)
      : StatefulActionNode(name, std::move(config)), journal_(journal) {}

 protected:
  NodeStatus onStart() override {
    ++journal_->starts[name()];
    return NodeStatus::kRunning;
  }
  NodeStatus onRunning() override {
    ++journal_->runs[name()];
    return NodeStatus::kRunning;
  }
  void onHalted() override { journal_->halted.push_back(name()); }

 private:
  Journal* journal_;
};

// RUNNING on its first tick, SUCCESS on the second.
class TwoStep : public StatefulActionNode {
 public:
  TwoStep(const std::string& name, NodeConfig config, Journal* journal)
      : StatefulActionNode(name, std::move(config)), journal_(journal) {}

 protected:
  NodeStatus onStart() override {
    ++journal_->starts[name()];
    return NodeStatus::kRunning;
  }
  NodeStatus onRunning() override {
    ++journal_->runs[name()];
    return NodeStatus::kSuccess;
  }
  void onHalted() override { journal_->halted.push_back(name()); }

 private:
  Journal* journal_;
};

class Halting : public ::testing::Test {
 protected:
  void SetUp() override {
    Journal* journal = &journal_;
    factory_.registerBuilder(
        NodeManifest{"Busy", NodeKind::kAction, {}, "runs until halted", false},
        [journal](const std::string& name, NodeConfig config) -> std::unique_ptr<TreeNode> {
          return std::make_unique<Busy>(name, std::move(config), journal);
        });
    factory_.registerBuilder(
        NodeManifest{"TwoStep", NodeKind::kAction, {}, "RUNNING, then SUCCESS", false},
        [journal](const std::string& name, NodeConfig config) -> std::unique_ptr<TreeNode> {
          return std::make_unique<TwoStep>(name, std::move(config), journal);
        });
    factory_.registerSimpleAction("Count", [journal](TreeNode& self) {
      ++journal->ticks[self.name()];
      return NodeStatus::kSuccess;
    });
    board_->set("h", Value(""));
  }

  Tree build(const std::string& xml) {
    factory_.registerTreesFromText(xml, "halting.xml");
    return factory_.createMainTree(board_);
  }

  static void expectAllIdle(const Tree& tree) {
    tree.visitNodes(
        [](TreeNode& node) { EXPECT_EQ(node.status(), NodeStatus::kIdle) << node.path(); });
  }

  static std::vector<std::string> sorted(std::vector<std::string> names) {
    std::sort(names.begin(), names.end());
    return names;
  }

  Factory factory_;
  Journal journal_;
  Blackboard::Ptr board_ = Blackboard::create();
};

// A Parallel whose children are RUNNING at several depths, one in a subtree.
const char* const kGatedParallel = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence>
      <ScriptCondition code="go == 1"/>
      <Parallel success_count="-1">
        <Sequence><AlwaysSuccess/><Busy name="a"/></Sequence>
        <Inverter><Busy name="b"/></Inverter>
        <SubTree ID="Sub"/>
      </Parallel>
    </ReactiveSequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub"><Busy name="c"/></BehaviorTree>
</root>)";

TEST_F(Halting, ParentHaltReachesEveryRunningDescendant) {
  board_->set("go", Value(1));
  Tree tree = build(kGatedParallel);
  ASSERT_EQ(tree.tickOnce(), NodeStatus::kRunning);
  std::size_t running = 0;
  tree.visitNodes(
      [&running](TreeNode& node) { running += node.status() == NodeStatus::kRunning ? 1 : 0; });
  // ReactiveSequence, Parallel, Sequence, Busy a, Inverter, Busy b, SubTree, Busy c.
  EXPECT_EQ(running, 8U);
  EXPECT_TRUE(journal_.halted.empty());

  board_->set("go", Value(0));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kFailure);
  EXPECT_EQ(sorted(journal_.halted), (std::vector<std::string>{"a", "b", "c"}));
  expectAllIdle(tree);
}

TEST_F(Halting, HaltedNodesStartAgainWithOnStart) {
  board_->set("go", Value(1));
  Tree tree = build(kGatedParallel);
  tree.tickOnce();
  tree.tickOnce();
  EXPECT_EQ(journal_.runs["a"], 1);
  board_->set("go", Value(0));
  tree.tickOnce();
  board_->set("go", Value(1));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kRunning);
  for (const char* name : {"a", "b", "c"}) {
    EXPECT_EQ(journal_.starts[name], 2) << name;
    EXPECT_EQ(journal_.runs[name], 1) << name << ": a halted node must not resume with onRunning";
  }
}

// _onHalted of each node appends its tag to the root entry h.
const char* const kTaggedBody = R"(
      <Parallel success_count="-1" _onHalted="@h := @h .. 'par;'">
        <Inverter _onHalted="@h := @h .. 'inv;'">
          <Busy name="first" _onHalted="@h := @h .. 'busy;'"/>
        </Inverter>
        <AlwaysSuccess _onHalted="@h := @h .. 'done;'"/>
        <Sequence _onHalted="@h := @h .. 'seq;'">
          <Busy name="second" _onHalted="@h := @h .. 'second;'"/>
          <AlwaysSuccess _onHalted="@h := @h .. 'never;'"/>
        </Sequence>
      </Parallel>)";

TEST_F(Halting, OnHaltedRunsInnermostFirstOnlyForRunningNodesOnHaltTree) {
  Tree tree = build(std::string(R"(<root BTCPP_format="4"><BehaviorTree ID="Main">)") +
                    kTaggedBody + "</BehaviorTree></root>");
  ASSERT_EQ(tree.tickOnce(), NodeStatus::kRunning);
  EXPECT_EQ(board_->get("h"), Value(""));
  tree.haltTree();
  // Children before parents, in child order; the completed AlwaysSuccess and the never
  // ticked one are not halted.
  EXPECT_EQ(board_->get("h"), Value("busy;inv;second;seq;par;"));
  EXPECT_EQ(journal_.halted, (std::vector<std::string>{"first", "second"}));
  expectAllIdle(tree);
}

TEST_F(Halting, OnHaltedRunsInnermostFirstOnlyForRunningNodesOnParentHalt) {
  board_->set("go", Value(1));
  Tree tree = build(std::string(R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
    <ReactiveSequence _onHalted="@h := @h .. 'reactive;'">
      <ScriptCondition code="go == 1" _onHalted="@h := @h .. 'cond;'"/>)") +
                    kTaggedBody + "</ReactiveSequence></BehaviorTree></root>");
  ASSERT_EQ(tree.tickOnce(), NodeStatus::kRunning);
  board_->set("go", Value(0));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kFailure);
  // The ReactiveSequence completed (it was not halted) and its condition was not RUNNING.
  EXPECT_EQ(board_->get("h"), Value("busy;inv;second;seq;par;"));
  expectAllIdle(tree);
}

TEST_F(Halting, OnHaltedDoesNotRunForCompletedNodes) {
  Tree tree = build(R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
    <Sequence _onHalted="@h := @h .. 'seq;'">
      <TwoStep name="step" _onHalted="@h := @h .. 'step;'"/>
      <AlwaysSuccess _onHalted="@h := @h .. 'ok;'"/>
    </Sequence>
  </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::kSuccess);
  tree.haltTree();
  EXPECT_EQ(board_->get("h"), Value(""));
  EXPECT_TRUE(journal_.halted.empty());
}

TEST_F(Halting, HaltTreeStopsEverythingAndIsIdempotent) {
  board_->set("go", Value(1));
  Tree tree = build(kGatedParallel);
  ASSERT_EQ(tree.tickOnce(), NodeStatus::kRunning);
  tree.haltTree();
  EXPECT_EQ(sorted(journal_.halted), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(tree.rootNode()->status(), NodeStatus::kIdle);
  expectAllIdle(tree);
  tree.haltTree();
  EXPECT_EQ(journal_.halted.size(), 3U) << "nothing is RUNNING any more, so nothing is halted";
}

TEST_F(Halting, HaltTreeOnAnUntickedTreeHaltsNothing) {
  Tree tree = build(std::string(R"(<root BTCPP_format="4"><BehaviorTree ID="Main">)") +
                    kTaggedBody + "</BehaviorTree></root>");
  tree.haltTree();
  EXPECT_EQ(board_->get("h"), Value(""));
  EXPECT_TRUE(journal_.halted.empty());
}

TEST_F(Halting, HaltedSequenceRestartsFromItsFirstChild) {
  Tree tree = build(R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
    <Sequence>
      <Count name="before"/>
      <Busy name="busy"/>
    </Sequence>
  </BehaviorTree></root>)");
  tree.tickOnce();
  tree.tickOnce();
  EXPECT_EQ(journal_.ticks["before"], 1) << "a Sequence does not re-tick completed children";
  tree.haltTree();
  EXPECT_EQ(journal_.halted, std::vector<std::string>{"busy"});
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kRunning);
  EXPECT_EQ(journal_.ticks["before"], 2);
  EXPECT_EQ(journal_.starts["busy"], 2);
  EXPECT_EQ(journal_.runs["busy"], 1);
}

TEST_F(Halting, CompletedTreeCanBeTickedAgainFromScratch) {
  Tree tree = build(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Count name="c1"/>
      <TwoStep name="step"/>
      <Inverter><Inverter><Count name="c2"/></Inverter></Inverter>
      <SubTree ID="Sub"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub"><Sequence><TwoStep name="inner"/><Count name="c3"/></Sequence></BehaviorTree>
  </root>)");
  for (int round = 1; round <= 3; ++round) {
    EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::kSuccess) << "round " << round;
    for (const char* name : {"c1", "c2", "c3"})
      EXPECT_EQ(journal_.ticks[name], round) << name;
    for (const char* name : {"step", "inner"}) {
      EXPECT_EQ(journal_.starts[name], round) << name;
      EXPECT_EQ(journal_.runs[name], round) << name;
    }
    expectAllIdle(tree);
  }
  EXPECT_TRUE(journal_.halted.empty());
}

TEST_F(Halting, HaltedTreeCanBeTickedToCompletion) {
  Tree tree = build(R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
    <Sequence><Count name="c"/><TwoStep name="step"/></Sequence>
  </BehaviorTree></root>)");
  ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::kRunning);
  tree.haltTree();
  EXPECT_EQ(journal_.halted, std::vector<std::string>{"step"});
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::kSuccess);
  EXPECT_EQ(journal_.ticks["c"], 2);
  EXPECT_EQ(journal_.starts["step"], 2);
  EXPECT_EQ(journal_.runs["step"], 1);
}

TEST_F(Halting, DestroyingATreeHaltsWhatRuns) {
  {
    Tree tree = build(R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
      <Parallel><Busy name="x"/><Busy name="y"/></Parallel>
    </BehaviorTree></root>)");
    ASSERT_EQ(tree.tickOnce(), NodeStatus::kRunning);
    EXPECT_TRUE(journal_.halted.empty());
  }
  EXPECT_EQ(journal_.halted, (std::vector<std::string>{"x", "y"}));
}

TEST_F(Halting, DecoratorHaltReachesItsRunningChild) {
  Tree tree = build(R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
    <ReactiveFallback>
      <ScriptCondition code="stop == 1"/>
      <ForceFailure><Repeat num_cycles="3"><Busy name="looped"/></Repeat></ForceFailure>
    </ReactiveFallback>
  </BehaviorTree></root>)");
  board_->set("stop", Value(0));
  ASSERT_EQ(tree.tickOnce(), NodeStatus::kRunning);
  board_->set("stop", Value(1));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
  EXPECT_EQ(journal_.halted, std::vector<std::string>{"looped"});
  expectAllIdle(tree);
}

}  // namespace
}  // namespace tactex::bt
