// Decorators: Inverter, ForceSuccess/ForceFailure, RetryUntilSuccessful, Repeat,
// KeepRunningUntilFailure, RunOnce, Precondition, Timeout, Delay and the Loop<T> family.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <ostream>
#include <string>

#include "control_test_fixture.hpp"
#include "tactex/executive/blackboard.hpp"
#include "tactex/executive/factory.hpp"
#include "tactex/executive/tree.hpp"
#include "tactex/executive/tree_node.hpp"

namespace tactex::bt {

namespace {

using namespace test;  // NOLINT(google-build-using-namespace): the shared fixture

// ---- Inverter / ForceSuccess / ForceFailure ---------------------------------------------------

using InverterTest = ControlTest;

TEST_F(InverterTest, SwapsSuccessAndFailure) {
  load("<Inverter><AlwaysSuccess/></Inverter>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  load("<Inverter><AlwaysFailure/></Inverter>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
}

TEST_F(InverterTest, PassesRunningThrough) {
  load("<Inverter><Busy name=\"B\" cycles=\"1\"/></Inverter>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kFailure);
}

TEST_F(InverterTest, PassesSkippedThrough) {
  load("<Inverter><AlwaysSuccess _skipIf=\"true\"/></Inverter>");
  EXPECT_EQ(tree_.tickOnce(), kSkipped);
}

using ForceStatusTest = ControlTest;

TEST_F(ForceStatusTest, ForceSuccessTurnsFailureIntoSuccess) {
  load("<ForceSuccess><AlwaysFailure/></ForceSuccess>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
}

TEST_F(ForceStatusTest, ForceFailureTurnsSuccessIntoFailure) {
  load("<ForceFailure><AlwaysSuccess/></ForceFailure>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
}

TEST_F(ForceStatusTest, RunningIsPassedThroughUntilTheChildCompletes) {
  load("<ForceSuccess><Busy name=\"B\" cycles=\"1\" result=\"FAILURE\"/></ForceSuccess>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  load("<ForceFailure><Busy name=\"C\" cycles=\"1\"/></ForceFailure>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kFailure);
}

TEST_F(ForceStatusTest, SkippedIsPassedThrough) {
  load("<ForceSuccess><AlwaysFailure _skipIf=\"true\"/></ForceSuccess>");
  EXPECT_EQ(tree_.tickOnce(), kSkipped);
  load("<ForceFailure><AlwaysSuccess _skipIf=\"true\"/></ForceFailure>");
  EXPECT_EQ(tree_.tickOnce(), kSkipped);
}

// ---- RetryUntilSuccessful -------------------------------------------------------------------

class RetryTest : public ControlTest {
 protected:
  RetryTest() { board_->set("n", Value(0)); }
};

TEST_F(RetryTest, YieldsRunningBetweenSynchronousAttempts) {
  load(
      "<RetryUntilSuccessful num_attempts=\"3\"><ScriptCondition code=\"n += 1; false\"/>"
      "</RetryUntilSuccessful>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(num("n"), 1);
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(num("n"), 2);
  EXPECT_EQ(tree_.tickExactlyOnce(), kFailure);
  EXPECT_EQ(num("n"), 3);
}

TEST_F(RetryTest, TickOnceRunsEveryAttemptInOneCall) {
  load(
      "<RetryUntilSuccessful num_attempts=\"3\"><ScriptCondition code=\"n += 1; false\"/>"
      "</RetryUntilSuccessful>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(num("n"), 3);
}

TEST_F(RetryTest, SucceedsAsSoonAsTheChildSucceeds) {
  load(
      "<RetryUntilSuccessful num_attempts=\"5\"><ScriptCondition code=\"n += 1; n == 2\"/>"
      "</RetryUntilSuccessful>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(num("n"), 2);
}

TEST_F(RetryTest, AttemptCountStartsOverAfterSuccess) {
  load(
      "<RetryUntilSuccessful num_attempts=\"2\">"
      "<ScriptCondition code=\"n += 1; n == 2 || n == 5\"/></RetryUntilSuccessful>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(num("n"), 4);
}

TEST_F(RetryTest, BudgetLoweredDuringAnAttemptIsSeenRightAfterTheFailure) {
  board_->set("max", Value(5));
  load(
      "<RetryUntilSuccessful num_attempts=\"{max}\">"
      "<ScriptCondition code=\"n += 1; max := 1; false\"/></RetryUntilSuccessful>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kFailure);
  EXPECT_EQ(num("n"), 1);
}

TEST_F(RetryTest, BudgetRaisedDuringAnAttemptAllowsMoreAttempts) {
  board_->set("max", Value(1));
  load(
      "<RetryUntilSuccessful num_attempts=\"{max}\">"
      "<ScriptCondition code=\"n += 1; max := 3; false\"/></RetryUntilSuccessful>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(num("n"), 3);
}

TEST_F(RetryTest, MinusOneRetriesUntilSuccess) {
  load(
      "<RetryUntilSuccessful num_attempts=\"-1\"><ScriptCondition code=\"n += 1; n == 10\"/>"
      "</RetryUntilSuccessful>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(num("n"), 10);
}

TEST_F(RetryTest, ZeroAttemptsFailsWithoutTickingTheChild) {
  load(
      "<RetryUntilSuccessful num_attempts=\"0\"><ScriptCondition code=\"n += 1; true\"/>"
      "</RetryUntilSuccessful>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(num("n"), 0);
}

TEST_F(RetryTest, ChildThatFailsAfterRunningIsRestartedInTheSameTick) {
  load(
      "<RetryUntilSuccessful num_attempts=\"2\">"
      "<Busy name=\"B\" cycles=\"1\" result=\"FAILURE\"/></RetryUntilSuccessful>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(probes_["B"].starts, 2);
  EXPECT_EQ(probes_["B"].ticks, 3);
  EXPECT_EQ(tree_.tickExactlyOnce(), kFailure);
  EXPECT_EQ(probes_["B"].ticks, 4);
}

TEST_F(RetryTest, HaltResetsTheAttemptCount) {
  load(
      "<RetryUntilSuccessful num_attempts=\"3\">"
      "<Busy name=\"B\" cycles=\"1\" result=\"FAILURE\"/></RetryUntilSuccessful>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);  // first failure, second attempt started
  tree_.haltTree();
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(tree_.tickExactlyOnce(), kFailure);  // three fresh attempts after the halt
}

TEST_F(RetryTest, SkippedChildIsSkipped) {
  load(
      "<RetryUntilSuccessful num_attempts=\"3\"><AlwaysFailure _skipIf=\"true\"/>"
      "</RetryUntilSuccessful>");
  EXPECT_EQ(tree_.tickOnce(), kSkipped);
}

// ---- Repeat ---------------------------------------------------------------------------------

class RepeatTest : public ControlTest {
 protected:
  RepeatTest() { board_->set("n", Value(0)); }
};

TEST_F(RepeatTest, YieldsRunningBetweenSynchronousCycles) {
  load("<Repeat num_cycles=\"3\"><Script code=\"n += 1\"/></Repeat>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(num("n"), 1);
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(num("n"), 2);
  EXPECT_EQ(tree_.tickExactlyOnce(), kSuccess);
  EXPECT_EQ(num("n"), 3);
}

TEST_F(RepeatTest, TickOnceRunsEveryCycleInOneCall) {
  load("<Repeat num_cycles=\"3\"><Script code=\"n += 1\"/></Repeat>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(num("n"), 3);
}

TEST_F(RepeatTest, FailureStopsTheLoopAndRestartsTheCount) {
  load("<Repeat num_cycles=\"5\"><ScriptCondition code=\"n += 1; n != 2\"/></Repeat>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(num("n"), 2);
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(num("n"), 7);
}

TEST_F(RepeatTest, ZeroCyclesSucceedsWithoutTickingTheChild) {
  load("<Repeat num_cycles=\"0\"><Script code=\"n += 1\"/></Repeat>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(num("n"), 0);
}

TEST_F(RepeatTest, MinusOneRepeatsUntilTheChildFails) {
  load("<Repeat num_cycles=\"-1\"><ScriptCondition code=\"n += 1; n != 4\"/></Repeat>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(num("n"), 4);
}

TEST_F(RepeatTest, NumCyclesIsReadOnlyAtTheStartOfATick) {
  board_->set("c", Value(3));
  load("<Repeat num_cycles=\"{c}\"><Script code=\"n += 1; c := 1\"/></Repeat>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(tree_.tickExactlyOnce(), kSuccess);
  EXPECT_EQ(num("n"), 1);
}

TEST_F(RepeatTest, ChildThatSucceedsAfterRunningIsRestartedInTheSameTick) {
  load("<Repeat num_cycles=\"2\"><Busy name=\"B\" cycles=\"1\"/></Repeat>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(probes_["B"].starts, 2);
  EXPECT_EQ(tree_.tickExactlyOnce(), kSuccess);
  EXPECT_EQ(probes_["B"].ticks, 4);
}

TEST_F(RepeatTest, HaltResetsTheCycleCount) {
  load("<Repeat num_cycles=\"2\"><Busy name=\"B\" cycles=\"1\"/></Repeat>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);  // first cycle done, second started
  tree_.haltTree();
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(tree_.tickExactlyOnce(), kSuccess);  // two fresh cycles after the halt
}

TEST_F(RepeatTest, SkippedChildIsSkipped) {
  load("<Repeat num_cycles=\"3\"><AlwaysSuccess _skipIf=\"true\"/></Repeat>");
  EXPECT_EQ(tree_.tickOnce(), kSkipped);
}

// ---- KeepRunningUntilFailure ----------------------------------------------------------------

using KeepRunningUntilFailureTest = ControlTest;

TEST_F(KeepRunningUntilFailureTest, TicksTheChildOncePerTickUntilItFails) {
  board_->set("n", Value(0));
  load(
      "<KeepRunningUntilFailure><ScriptCondition code=\"n += 1; n != 3\"/>"
      "</KeepRunningUntilFailure>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);  // no wake-up: tickOnce does not tick again
  EXPECT_EQ(num("n"), 1);
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(num("n"), 2);
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(num("n"), 3);
}

TEST_F(KeepRunningUntilFailureTest, RunningChildKeepsItRunning) {
  load("<KeepRunningUntilFailure><Busy name=\"B\" cycles=\"1\"/></KeepRunningUntilFailure>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(probes_["B"].starts, 2);
}

TEST_F(KeepRunningUntilFailureTest, SkippedChildKeepsItRunning) {
  load("<KeepRunningUntilFailure><AlwaysFailure _skipIf=\"true\"/></KeepRunningUntilFailure>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
}

// ---- RunOnce --------------------------------------------------------------------------------

class RunOnceTest : public ControlTest {
 protected:
  RunOnceTest() { board_->set("n", Value(0)); }
};

TEST_F(RunOnceTest, SkipsAfterTheFirstCompletionByDefault) {
  load("<RunOnce><Script code=\"n += 1\"/></RunOnce>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(tree_.tickOnce(), kSkipped);
  EXPECT_EQ(tree_.tickOnce(), kSkipped);
  EXPECT_EQ(num("n"), 1);
}

TEST_F(RunOnceTest, WithoutThenSkipRepeatsTheFirstResult) {
  load("<RunOnce then_skip=\"false\"><ScriptCondition code=\"n += 1; n != 1\"/></RunOnce>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(num("n"), 1);
}

TEST_F(RunOnceTest, RunningChildIsNotYetARun) {
  load("<RunOnce><Busy name=\"B\" cycles=\"1\"/></RunOnce>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(tree_.tickOnce(), kSkipped);
  EXPECT_EQ(probes_["B"].starts, 1);
}

TEST_F(RunOnceTest, SequenceStepsOverTheSkippedRunOnce) {
  load("<Sequence><RunOnce>" + say("A") + "</RunOnce>" + say("B") + "</Sequence>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "ABB");
}

TEST_F(RunOnceTest, CompletedRunIsRememberedAcrossAHalt) {
  load("<Sequence><RunOnce>" + say("A") + "</RunOnce><Busy name=\"B\" cycles=\"-1\"/></Sequence>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  tree_.haltTree();
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(log(), "ABB");
}

// ---- Precondition ---------------------------------------------------------------------------

class PreconditionNodeTest : public ControlTest {
 protected:
  PreconditionNodeTest() {
    board_->set("n", Value(0));
    board_->set("go", Value(1));
  }
};

TEST_F(PreconditionNodeTest, RunsTheChildWhenTheScriptHolds) {
  load("<Precondition if=\"go == 1\"><Script code=\"n += 1\"/></Precondition>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(num("n"), 1);
}

TEST_F(PreconditionNodeTest, ReturnsElseWithoutTickingTheChildWhenTheScriptFails) {
  board_->set("go", Value(0));
  load("<Precondition if=\"go == 1\"><Script code=\"n += 1\"/></Precondition>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  load("<Precondition if=\"go == 1\" else=\"SUCCESS\"><Script code=\"n += 1\"/></Precondition>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  load("<Precondition if=\"go == 1\" else=\"SKIPPED\"><Script code=\"n += 1\"/></Precondition>");
  EXPECT_EQ(tree_.tickOnce(), kSkipped);
  EXPECT_EQ(num("n"), 0);
}

TEST_F(PreconditionNodeTest, ReturnsTheChildStatusNotElse) {
  load("<Precondition if=\"go == 1\" else=\"SUCCESS\"><AlwaysFailure/></Precondition>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
}

TEST_F(PreconditionNodeTest, ScriptIsNotEvaluatedAgainWhileTheChildRuns) {
  board_->set("k", Value(0));
  load("<Precondition if=\"k += 1; go == 1\"><Busy name=\"B\" cycles=\"2\"/></Precondition>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  board_->set("go", Value(0));
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(num("k"), 1);
  EXPECT_EQ(tree_.tickOnce(), kFailure);  // a new activation checks the script again
  EXPECT_EQ(num("k"), 2);
}

// ---- Timeout --------------------------------------------------------------------------------

using TimeoutTest = ControlTest;

TEST_F(TimeoutTest, ChildThatFinishesInTimePassesThrough) {
  load("<Timeout msec=\"1000\"><Busy name=\"B\" cycles=\"2\"/></Timeout>");
  EXPECT_EQ(tree_.tickWhileRunning(), kSuccess);
  EXPECT_EQ(probes_["B"].halts, 0);
  load("<Timeout msec=\"1000\"><AlwaysFailure/></Timeout>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kFailure);
}

TEST_F(TimeoutTest, SlowChildIsHaltedAndTheTimeoutFails) {
  load("<Timeout msec=\"30\"><Busy name=\"B\" cycles=\"-1\"/></Timeout>");
  const auto start = Clock::now();
  EXPECT_EQ(tree_.tickWhileRunning(std::chrono::milliseconds(1000)), kFailure);
  const long long elapsed = millisSince(start);
  EXPECT_GE(elapsed, 30);
  EXPECT_LT(elapsed, 600);  // woken at the deadline, not after the 1 s sleep limit
  EXPECT_EQ(probes_["B"].halts, 1);
}

TEST_F(TimeoutTest, InterruptsALongSleep) {
  load("<Timeout msec=\"30\"><Sleep msec=\"2000\"/></Timeout>");
  const auto start = Clock::now();
  EXPECT_EQ(tree_.tickWhileRunning(std::chrono::milliseconds(1000)), kFailure);
  EXPECT_LT(millisSince(start), 600);
}

TEST_F(TimeoutTest, ZeroMeansNoLimit) {
  load("<Timeout msec=\"0\"><Sleep msec=\"40\"/></Timeout>");
  EXPECT_EQ(tree_.tickWhileRunning(), kSuccess);
}

TEST_F(TimeoutTest, EachActivationGetsAFreshDeadline) {
  load("<Timeout msec=\"30\"><Busy name=\"B\" cycles=\"-1\"/></Timeout>");
  EXPECT_EQ(tree_.tickWhileRunning(), kFailure);
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(probes_["B"].starts, 2);
}

// ---- Delay ----------------------------------------------------------------------------------

class DelayTest : public ControlTest {
 protected:
  DelayTest() { board_->set("n", Value(0)); }
};

TEST_F(DelayTest, WaitsBeforeTickingTheChild) {
  load("<Delay delay_msec=\"40\"><Script code=\"n += 1\"/></Delay>");
  const auto start = Clock::now();
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(num("n"), 0);
  EXPECT_EQ(tree_.tickWhileRunning(std::chrono::milliseconds(1000)), kSuccess);
  const long long elapsed = millisSince(start);
  EXPECT_EQ(num("n"), 1);
  EXPECT_GE(elapsed, 40);
  EXPECT_LT(elapsed, 600);  // woken at the end of the delay, not after the 1 s sleep limit
}

TEST_F(DelayTest, ZeroDelayTicksTheChildInTheFirstTick) {
  load("<Delay delay_msec=\"0\"><Script code=\"n += 1\"/></Delay>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kSuccess);
  EXPECT_EQ(num("n"), 1);
}

TEST_F(DelayTest, RunningChildIsTickedOnEveryTickAfterTheDelay) {
  load("<Delay delay_msec=\"0\"><Busy name=\"B\" cycles=\"2\"/></Delay>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(tree_.tickExactlyOnce(), kSuccess);
  EXPECT_EQ(probes_["B"].ticks, 3);
}

TEST_F(DelayTest, WaitsAgainOnTheNextActivation) {
  load("<Delay delay_msec=\"30\"><Script code=\"n += 1\"/></Delay>");
  EXPECT_EQ(tree_.tickWhileRunning(), kSuccess);
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(num("n"), 1);
}

// ---- LoopInt / LoopDouble / LoopString / LoopBool -------------------------------------------

using LoopTest = ControlTest;

constexpr const char* kLoopStringTree =
    "<LoopString queue=\"a;b;c\" value=\"{item}\"><Script code=\"log := log .. item\"/>"
    "</LoopString>";

TEST_F(LoopTest, PopsOneLiteralItemPerTick) {
  load(kLoopStringTree);
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(log(), "a");
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(log(), "ab");
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);  // the last item still returns RUNNING
  EXPECT_EQ(log(), "abc");
  EXPECT_EQ(tree_.tickExactlyOnce(), kSuccess);
  EXPECT_EQ(log(), "abc");
}

TEST_F(LoopTest, TickOnceAlsoAdvancesOnlyOneItem) {
  load(kLoopStringTree);
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(log(), "a");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(log(), "ab");
}

TEST_F(LoopTest, LiteralQueueStartsOverOnTheNextActivation) {
  load(kLoopStringTree);
  EXPECT_EQ(tree_.tickWhileRunning(), kSuccess);
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(log(), "abca");
}

TEST_F(LoopTest, BlackboardQueueIsDrainedInPlace) {
  auto queue = std::make_shared<std::deque<int>>(std::deque<int>{1, 2, 3});
  board_->setTyped("q", queue);
  board_->set("sum", Value(0));
  load("<LoopInt queue=\"{q}\" value=\"{v}\"><Script code=\"sum += v\"/></LoopInt>");
  EXPECT_EQ(tree_.tickWhileRunning(), kSuccess);
  EXPECT_EQ(num("sum"), 6);
  EXPECT_TRUE(queue->empty());
}

TEST_F(LoopTest, ChildFailureStopsTheLoopAndLeavesTheRestQueued) {
  auto queue = std::make_shared<std::deque<int>>(std::deque<int>{1, 2, 3});
  board_->setTyped("q", queue);
  load("<LoopInt queue=\"{q}\" value=\"{v}\"><ScriptCondition code=\"v != 2\"/></LoopInt>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(tree_.tickExactlyOnce(), kFailure);
  ASSERT_EQ(queue->size(), 1u);
  EXPECT_EQ(queue->front(), 3);
}

TEST_F(LoopTest, BlackboardQueueEntryIsReadAgainBeforeEachItem) {
  board_->setTyped("q", std::make_shared<std::deque<int>>(std::deque<int>{1, 2, 3}));
  board_->set("sum", Value(0));
  bool replaced = false;
  factory_.registerSimpleAction("ReplaceQueue", [this, &replaced](TreeNode&) {
    if (!replaced) {
      board_->setTyped("q", std::make_shared<std::deque<int>>(std::deque<int>{10, 20}));
      replaced = true;
    }
    return NodeStatus::kSuccess;
  });
  load(
      "<LoopInt queue=\"{q}\" value=\"{v}\"><Sequence><Script code=\"sum += v\"/>"
      "<ReplaceQueue/></Sequence></LoopInt>");
  EXPECT_EQ(tree_.tickWhileRunning(), kSuccess);
  EXPECT_EQ(num("sum"), 31);  // 1 from the first queue, then 10 and 20 from its replacement
}

TEST_F(LoopTest, EmptyQueueReturnsIfEmptyWithoutTickingTheChild) {
  board_->setTyped("q", std::make_shared<std::deque<int>>());
  board_->set("n", Value(0));
  load("<LoopInt queue=\"{q}\"><Script code=\"n += 1\"/></LoopInt>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kSuccess);
  load("<LoopInt queue=\"{q}\" if_empty=\"FAILURE\"><Script code=\"n += 1\"/></LoopInt>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kFailure);
  load("<LoopInt queue=\"{q}\" if_empty=\"SKIPPED\"><Script code=\"n += 1\"/></LoopInt>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kSkipped);
  EXPECT_EQ(num("n"), 0);
}

TEST_F(LoopTest, MissingQueueEntryReturnsIfEmpty) {
  load("<LoopInt queue=\"{nothing}\" if_empty=\"FAILURE\"><AlwaysSuccess/></LoopInt>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kFailure);
}

TEST_F(LoopTest, LoopIntParsesLiteralIntegers) {
  board_->set("sum", Value(0));
  load("<LoopInt queue=\"1;2;3\" value=\"{v}\"><Script code=\"sum += v\"/></LoopInt>");
  EXPECT_EQ(tree_.tickWhileRunning(), kSuccess);
  EXPECT_EQ(num("sum"), 6);
}

TEST_F(LoopTest, LoopDoubleParsesLiteralReals) {
  board_->set("s", Value(0.0));
  load("<LoopDouble queue=\"1.5;2.25\" value=\"{x}\"><Script code=\"s := s + x\"/></LoopDouble>");
  EXPECT_EQ(tree_.tickWhileRunning(), kSuccess);
  EXPECT_DOUBLE_EQ(board_->get<double>("s").value_or(-1.0), 3.75);
}

TEST_F(LoopTest, LoopBoolParsesLiteralBools) {
  load(
      "<LoopBool queue=\"true;false;true\" value=\"{b}\"><ScriptCondition code=\"b\"/></LoopBool>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(tree_.tickExactlyOnce(), kFailure);  // the second item is false
}

TEST_F(LoopTest, RunningChildFinishesBeforeTheNextItemIsPopped) {
  load(
      "<LoopString queue=\"a;b\" value=\"{item}\"><Sequence>"
      "<Script code=\"log := log .. item\"/><Busy name=\"B\" cycles=\"1\"/></Sequence>"
      "</LoopString>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(log(), "aBB");
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(log(), "aBBbBB");
  EXPECT_EQ(tree_.tickExactlyOnce(), kSuccess);
}

}  // namespace
}  // namespace tactex::bt
