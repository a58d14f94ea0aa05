// Sequence, AsyncSequence, SequenceWithMemory, ReactiveSequence, Fallback, AsyncFallback and
// ReactiveFallback: which children are ticked, in what order, what each tick returns, and which
// children are halted.
#include <gtest/gtest.h>

#include <cstdint>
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

// ---- Sequence -------------------------------------------------------------------------------

using SequenceTest = ControlTest;

TEST_F(SequenceTest, TicksAllChildrenInOrderWithinOneTick) {
  load("<Sequence>" + say("A") + say("B") + say("C") + "</Sequence>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kSuccess);
  EXPECT_EQ(log(), "ABC");
}

TEST_F(SequenceTest, StopsAtFirstFailure) {
  load("<Sequence>" + say("A") + sayFail("B") + say("C") + "</Sequence>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(log(), "AB");
}

TEST_F(SequenceTest, ResumesAtRunningChildWithoutRetickingEarlierOnes) {
  load("<Sequence>" + say("A") + "<Busy name=\"B\" cycles=\"2\"/>" + say("C") + "</Sequence>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(log(), "AB");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(log(), "ABB");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "ABBBC");
  EXPECT_EQ(probes_["B"].starts, 1);
}

TEST_F(SequenceTest, RestartsFromFirstChildAfterFailure) {
  load("<Sequence>" + say("A") + "<Busy name=\"B\" cycles=\"1\" result=\"FAILURE\"/></Sequence>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(log(), "ABB");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(log(), "ABBAB");
}

TEST_F(SequenceTest, RestartsFromFirstChildAfterSuccess) {
  load("<Sequence>" + say("A") + say("B") + "</Sequence>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "ABAB");
}

TEST_F(SequenceTest, SkippedChildrenAreSteppedOverAndDoNotFail) {
  load("<Sequence><AlwaysFailure _skipIf=\"true\"/>" + say("A") + "</Sequence>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "A");
}

TEST_F(SequenceTest, AllChildrenSkippedIsSkipped) {
  load("<Sequence><AlwaysSuccess _skipIf=\"true\"/><AlwaysFailure _skipIf=\"true\"/></Sequence>");
  EXPECT_EQ(tree_.tickOnce(), kSkipped);
}

TEST_F(SequenceTest, SkippedChildBeforeRunningOneStillEndsInSuccess) {
  load("<Sequence><AlwaysFailure _skipIf=\"true\"/><Busy name=\"B\" cycles=\"1\"/></Sequence>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
}

// ---- AsyncSequence --------------------------------------------------------------------------

using AsyncSequenceTest = ControlTest;

TEST_F(AsyncSequenceTest, YieldsRunningAfterEachSynchronousChild) {
  load("<AsyncSequence>" + say("A") + say("B") + say("C") + "</AsyncSequence>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(log(), "A");
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(log(), "AB");
  EXPECT_EQ(tree_.tickExactlyOnce(), kSuccess);
  EXPECT_EQ(log(), "ABC");
}

TEST_F(AsyncSequenceTest, TickOnceReticksOnTheWakeUpUntilDone) {
  load("<AsyncSequence>" + say("A") + say("B") + say("C") + "</AsyncSequence>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "ABC");
}

TEST_F(AsyncSequenceTest, DoesNotYieldAfterChildThatWasAlreadyRunning) {
  load("<AsyncSequence><Busy name=\"B\" cycles=\"1\"/>" + say("C") + "</AsyncSequence>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(log(), "B");
  EXPECT_EQ(tree_.tickExactlyOnce(), kSuccess);  // B finishes and C runs in the same tick
  EXPECT_EQ(log(), "BBC");
}

TEST_F(AsyncSequenceTest, WakeUpLeftByTickExactlyOnceMakesTheNextTickOnceTickAgain) {
  load("<AsyncSequence>" + say("A") + "<Busy name=\"B\" cycles=\"1\"/></AsyncSequence>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);  // yields after A; the wake-up stays pending
  EXPECT_EQ(tree_.tickOnce(), kSuccess);         // B starts, then the pending wake-up re-ticks
  EXPECT_EQ(log(), "ABB");
}

TEST_F(AsyncSequenceTest, FailureRestartsFromFirstChild) {
  load("<AsyncSequence>" + say("A") + sayFail("B") + "</AsyncSequence>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(log(), "AB");
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(log(), "ABA");
}

// ---- SequenceWithMemory ---------------------------------------------------------------------

using SequenceWithMemoryTest = ControlTest;

TEST_F(SequenceWithMemoryTest, YieldsRunningAfterEachSynchronousChild) {
  load("<SequenceWithMemory>" + say("A") + say("B") + "</SequenceWithMemory>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(log(), "A");
  EXPECT_EQ(tree_.tickExactlyOnce(), kSuccess);
  EXPECT_EQ(log(), "AB");
}

TEST_F(SequenceWithMemoryTest, TickOnceReticksOnTheWakeUpUntilDone) {
  load("<SequenceWithMemory>" + say("A") + say("B") + say("C") + "</SequenceWithMemory>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "ABC");
}

TEST_F(SequenceWithMemoryTest, RetriesOnlyTheFailedChild) {
  board_->set("ok", Value(0));
  load("<SequenceWithMemory>" + say("A") +
       "<ScriptCondition code=\"log := log .. 'B'; ok == 1\"/>" + say("C") +
       "</SequenceWithMemory>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(log(), "AB");
  EXPECT_EQ(tree_.tickOnce(), kFailure);  // A is not run again
  EXPECT_EQ(log(), "ABB");
  board_->set("ok", Value(1));
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "ABBBC");
}

TEST_F(SequenceWithMemoryTest, StartsOverAfterSuccess) {
  load("<SequenceWithMemory>" + say("A") + say("B") + "</SequenceWithMemory>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(log(), "ABA");
}

TEST_F(SequenceWithMemoryTest, PositionSurvivesAHalt) {
  load("<SequenceWithMemory>" + say("A") + "<Busy name=\"B\" cycles=\"5\"/>" + say("C") +
       "</SequenceWithMemory>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);  // A, then the yield
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);  // B starts
  tree_.haltTree();
  EXPECT_EQ(probes_["B"].halts, 1);
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);  // resumes at B, A is not re-run
  EXPECT_EQ(log(), "ABB");
  EXPECT_EQ(probes_["B"].starts, 2);
}

// ---- ReactiveSequence -----------------------------------------------------------------------

using ReactiveSequenceTest = ControlTest;

TEST_F(ReactiveSequenceTest, ReticksEarlierChildrenOnEveryTick) {
  load("<ReactiveSequence>" + say("A") + "<Busy name=\"B\" cycles=\"2\"/></ReactiveSequence>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(log(), "AB");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(log(), "ABAB");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "ABABAB");
  EXPECT_EQ(probes_["B"].starts, 1);
}

TEST_F(ReactiveSequenceTest, FailingConditionHaltsTheRunningChild) {
  board_->set("go", Value(1));
  load(
      "<ReactiveSequence><ScriptCondition code=\"go == 1\"/>"
      "<Busy name=\"B\" cycles=\"-1\" _onHalted=\"log := log .. 'h'\"/></ReactiveSequence>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  board_->set("go", Value(0));
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(log(), "BBh");
  EXPECT_EQ(probes_["B"].halts, 1);
}

TEST_F(ReactiveSequenceTest, EarlierRunningChildHaltsTheLaterRunningOne) {
  board_->set("wait", Value(0));
  load(
      "<ReactiveSequence>"
      "<Fallback><ScriptCondition code=\"wait == 0\"/><Busy name=\"W\" cycles=\"-1\"/></Fallback>"
      "<Busy name=\"B\" cycles=\"-1\"/></ReactiveSequence>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(probes_["B"].ticks, 1);
  board_->set("wait", Value(1));
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(probes_["W"].ticks, 1);
  EXPECT_EQ(probes_["B"].ticks, 1);
  EXPECT_EQ(probes_["B"].halts, 1);
}

TEST_F(ReactiveSequenceTest, SkippedChildIsCheckedAgainOnNextTick) {
  board_->set("skip", Value(1));
  load(
      "<ReactiveSequence><Script code=\"log := log .. 'A'\" _skipIf=\"skip == 1\"/>"
      "<Busy name=\"B\" cycles=\"-1\"/></ReactiveSequence>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(log(), "B");
  board_->set("skip", Value(0));
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(log(), "BAB");
}

TEST_F(ReactiveSequenceTest, AllChildrenSkippedIsSkipped) {
  load(
      "<ReactiveSequence><AlwaysSuccess _skipIf=\"true\"/><AlwaysFailure _skipIf=\"true\"/>"
      "</ReactiveSequence>");
  EXPECT_EQ(tree_.tickOnce(), kSkipped);
}

TEST_F(ReactiveSequenceTest, SucceedsWhenAllChildrenSucceedInOneTick) {
  load("<ReactiveSequence>" + say("A") + say("B") + "</ReactiveSequence>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kSuccess);
  EXPECT_EQ(log(), "AB");
}

// ---- Fallback -------------------------------------------------------------------------------

using FallbackTest = ControlTest;

TEST_F(FallbackTest, StopsAtFirstSuccess) {
  load("<Fallback>" + sayFail("A") + say("B") + say("C") + "</Fallback>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kSuccess);
  EXPECT_EQ(log(), "AB");
}

TEST_F(FallbackTest, FailsWhenEveryChildFails) {
  load("<Fallback>" + sayFail("A") + sayFail("B") + "</Fallback>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kFailure);
  EXPECT_EQ(log(), "AB");
}

TEST_F(FallbackTest, ResumesAtRunningChildWithoutRetickingEarlierOnes) {
  load("<Fallback>" + sayFail("A") + "<Busy name=\"B\" cycles=\"1\" result=\"FAILURE\"/>" +
       say("C") + "</Fallback>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(log(), "AB");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "ABBC");
}

TEST_F(FallbackTest, RestartsFromFirstChildAfterFailure) {
  load("<Fallback>" + sayFail("A") + sayFail("B") + "</Fallback>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(log(), "ABAB");
}

TEST_F(FallbackTest, SkippedChildrenAreSteppedOver) {
  load("<Fallback><AlwaysSuccess _skipIf=\"true\"/>" + sayFail("A") + "</Fallback>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(log(), "A");
}

TEST_F(FallbackTest, AllChildrenSkippedIsSkipped) {
  load("<Fallback><AlwaysSuccess _skipIf=\"true\"/><AlwaysFailure _skipIf=\"true\"/></Fallback>");
  EXPECT_EQ(tree_.tickOnce(), kSkipped);
}

// ---- AsyncFallback --------------------------------------------------------------------------

using AsyncFallbackTest = ControlTest;

TEST_F(AsyncFallbackTest, YieldsRunningAfterEachSynchronousFailure) {
  load("<AsyncFallback>" + sayFail("A") + sayFail("B") + say("C") + "</AsyncFallback>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(log(), "A");
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(log(), "AB");
  EXPECT_EQ(tree_.tickExactlyOnce(), kSuccess);
  EXPECT_EQ(log(), "ABC");
}

TEST_F(AsyncFallbackTest, TickOnceReticksOnTheWakeUpUntilDone) {
  load("<AsyncFallback>" + sayFail("A") + sayFail("B") + "</AsyncFallback>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(log(), "AB");
}

TEST_F(AsyncFallbackTest, DoesNotYieldAfterChildThatWasAlreadyRunning) {
  load("<AsyncFallback><Busy name=\"B\" cycles=\"1\" result=\"FAILURE\"/>" + say("C") +
       "</AsyncFallback>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kRunning);
  EXPECT_EQ(tree_.tickExactlyOnce(), kSuccess);
  EXPECT_EQ(log(), "BBC");
}

// ---- ReactiveFallback -----------------------------------------------------------------------

using ReactiveFallbackTest = ControlTest;

TEST_F(ReactiveFallbackTest, ReticksConditionAndHaltsActionWhenItHolds) {
  board_->set("done", Value(0));
  load(
      "<ReactiveFallback><ScriptCondition code=\"log := log .. 'c'; done == 1\"/>"
      "<Busy name=\"B\" cycles=\"-1\"/></ReactiveFallback>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(log(), "cBcB");
  board_->set("done", Value(1));
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "cBcBc");
  EXPECT_EQ(probes_["B"].halts, 1);
}

TEST_F(ReactiveFallbackTest, FailsWhenEveryChildFails) {
  load("<ReactiveFallback>" + sayFail("A") + sayFail("B") + "</ReactiveFallback>");
  EXPECT_EQ(tree_.tickExactlyOnce(), kFailure);
  EXPECT_EQ(log(), "AB");
}

TEST_F(ReactiveFallbackTest, EarlierRunningChildHaltsTheLaterRunningOne) {
  board_->set("wait", Value(0));
  load(
      "<ReactiveFallback>"
      "<Sequence><ScriptCondition code=\"wait == 1\"/><Busy name=\"W\" cycles=\"-1\"/></Sequence>"
      "<Busy name=\"B\" cycles=\"-1\"/></ReactiveFallback>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  board_->set("wait", Value(1));
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(probes_["W"].ticks, 1);
  EXPECT_EQ(probes_["B"].ticks, 1);
  EXPECT_EQ(probes_["B"].halts, 1);
}

TEST_F(ReactiveFallbackTest, AllChildrenSkippedIsSkipped) {
  load(
      "<ReactiveFallback><AlwaysSuccess _skipIf=\"true\"/><AlwaysFailure _skipIf=\"true\"/>"
      "</ReactiveFallback>");
  EXPECT_EQ(tree_.tickOnce(), kSkipped);
}

}  // namespace
}  // namespace tactex::bt
