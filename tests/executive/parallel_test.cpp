// Parallel (success_count / failure_count, negative values, thresholds checked after each
// child, halting of running siblings, skipped children) and ParallelAll (max_failures).
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <memory>
#include <ostream>
#include <string>

#include "control_test_fixture.hpp"
#include "tactex/executive/blackboard.hpp"
#include "tactex/executive/errors.hpp"
#include "tactex/executive/factory.hpp"
#include "tactex/executive/tree.hpp"
#include "tactex/executive/tree_node.hpp"

namespace tactex::bt {

namespace {

using namespace test;  // NOLINT(google-build-using-namespace): the shared fixture

// ---- Parallel -------------------------------------------------------------------------------

using ParallelTest = ControlTest;

TEST_F(ParallelTest, DefaultWaitsForEveryChildToSucceed) {
  load("<Parallel><Busy name=\"A\" cycles=\"1\"/><Busy name=\"B\" cycles=\"2\"/></Parallel>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "ABABB");
}

TEST_F(ParallelTest, CompletedChildrenAreNotTickedAgain) {
  load("<Parallel><Busy name=\"A\" cycles=\"1\"/><Busy name=\"B\" cycles=\"3\"/></Parallel>");
  for (int i = 0; i < 10 && tree_.tickOnce() == kRunning; ++i) {
  }
  EXPECT_EQ(probes_["A"].ticks, 2);
  EXPECT_EQ(probes_["B"].ticks, 4);
}

TEST_F(ParallelTest, FirstFailureFailsByDefaultWithoutTickingLaterChildren) {
  load(
      "<Parallel><Busy name=\"A\" cycles=\"-1\" _onHalted=\"log := log .. 'h'\"/>"
      "<Busy name=\"F\" cycles=\"0\" result=\"FAILURE\"/><Busy name=\"C\" cycles=\"-1\"/>"
      "</Parallel>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(log(), "AFh");
  EXPECT_EQ(probes_["A"].halts, 1);
  EXPECT_EQ(probes_["C"].ticks, 0);
}

TEST_F(ParallelTest, SuccessCountReachedMidPassHaltsRunningAndSkipsTheRest) {
  load("<Parallel success_count=\"1\"><Busy name=\"A\" cycles=\"-1\"/>" + say("B") +
       "<Busy name=\"C\" cycles=\"-1\"/></Parallel>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "AB");
  EXPECT_EQ(probes_["A"].halts, 1);
  EXPECT_EQ(probes_["C"].ticks, 0);
}

TEST_F(ParallelTest, ToleratesFailuresBelowFailureCount) {
  load(
      "<Parallel success_count=\"1\" failure_count=\"2\"><AlwaysFailure/>"
      "<Busy name=\"B\" cycles=\"1\"/></Parallel>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
}

TEST_F(ParallelTest, FailsWhenFailureCountIsReached) {
  load(
      "<Parallel success_count=\"1\" failure_count=\"2\"><AlwaysFailure/>"
      "<Busy name=\"R\" cycles=\"-1\"/><AlwaysFailure/><Busy name=\"S\" cycles=\"-1\"/>"
      "</Parallel>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(probes_["R"].halts, 1);
  EXPECT_EQ(probes_["S"].ticks, 0);
}

TEST_F(ParallelTest, FailsAsSoonAsSuccessCountCanNoLongerBeReached) {
  load(
      "<Parallel success_count=\"2\" failure_count=\"3\"><AlwaysFailure/><AlwaysFailure/>"
      "<Busy name=\"C\" cycles=\"-1\"/></Parallel>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(probes_["C"].ticks, 0);
}

TEST_F(ParallelTest, NegativeSuccessCountMeansAllButSome) {
  // -2 with three children: two successes are enough.
  load(
      "<Parallel success_count=\"-2\" failure_count=\"-1\"><Busy name=\"A\" cycles=\"-1\"/>"
      "<AlwaysSuccess/><AlwaysSuccess/></Parallel>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(probes_["A"].halts, 1);
}

TEST_F(ParallelTest, NegativeFailureCountMeansAllButSome) {
  // -2 with three children: the second failure decides.
  load(
      "<Parallel success_count=\"1\" failure_count=\"-2\"><AlwaysFailure/>"
      "<Busy name=\"B\" cycles=\"1\" result=\"FAILURE\"/><Busy name=\"C\" cycles=\"-1\"/>"
      "</Parallel>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(probes_["C"].ticks, 1);
  EXPECT_EQ(probes_["C"].halts, 1);
}

TEST_F(ParallelTest, SuccessCountZeroSucceedsRightAfterTheFirstChild) {
  load("<Parallel success_count=\"0\"><Busy name=\"A\" cycles=\"-1\"/>" + say("B") + "</Parallel>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "A");
  EXPECT_EQ(probes_["A"].halts, 1);
}

TEST_F(ParallelTest, SuccessCountAboveChildCountIsAnError) {
  load("<Parallel success_count=\"3\"><AlwaysSuccess/><AlwaysSuccess/></Parallel>");
  EXPECT_THROW(tree_.tickOnce(), Error);
}

TEST_F(ParallelTest, FailureCountAboveChildCountIsAnError) {
  load("<Parallel failure_count=\"3\"><AlwaysSuccess/><AlwaysSuccess/></Parallel>");
  EXPECT_THROW(tree_.tickOnce(), Error);
}

TEST_F(ParallelTest, SkippedChildrenCountAsSuccessForNegativeSuccessCount) {
  load("<Parallel><AlwaysSuccess _skipIf=\"true\"/><Busy name=\"A\" cycles=\"1\"/></Parallel>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
}

TEST_F(ParallelTest, SkippedChildrenDoNotCountForPositiveSuccessCountAndAreRechecked) {
  board_->set("n", Value(0));
  load(
      "<Parallel success_count=\"2\"><AlwaysSuccess _skipIf=\"n += 1; true\"/>"
      "<Busy name=\"A\" cycles=\"1\"/></Parallel>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(num("n"), 3);  // the skipped child's precondition runs on every tick
}

TEST_F(ParallelTest, AllChildrenSkippedWithDefaultSuccessCountSucceeds) {
  load("<Parallel><AlwaysSuccess _skipIf=\"true\"/><AlwaysFailure _skipIf=\"true\"/></Parallel>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
}

TEST_F(ParallelTest, AllChildrenSkippedWithPositiveSuccessCountIsSkipped) {
  load(
      "<Parallel success_count=\"1\"><AlwaysSuccess _skipIf=\"true\"/>"
      "<AlwaysFailure _skipIf=\"true\"/></Parallel>");
  EXPECT_EQ(tree_.tickOnce(), kSkipped);
}

TEST_F(ParallelTest, StartsAfreshAfterFinishing) {
  board_->set("a", Value(0));
  load("<Parallel><Script code=\"a += 1\"/><Busy name=\"B\" cycles=\"1\"/></Parallel>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(num("a"), 1);
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(num("a"), 2);
}

TEST_F(ParallelTest, HaltForgetsCompletedChildren) {
  board_->set("a", Value(0));
  load("<Parallel><Script code=\"a += 1\"/><Busy name=\"B\" cycles=\"-1\"/></Parallel>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  tree_.haltTree();
  EXPECT_EQ(probes_["B"].halts, 1);
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(num("a"), 2);
  EXPECT_EQ(probes_["B"].starts, 2);
}

// ---- ParallelAll ----------------------------------------------------------------------------

using ParallelAllTest = ControlTest;

TEST_F(ParallelAllTest, WaitsForEveryChildEvenAfterAFailure) {
  load("<ParallelAll><AlwaysFailure/><Busy name=\"B\" cycles=\"2\"/></ParallelAll>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(probes_["B"].ticks, 3);
  EXPECT_EQ(probes_["B"].halts, 0);
}

TEST_F(ParallelAllTest, SucceedsWhenFailuresStayBelowMaxFailures) {
  load(
      "<ParallelAll max_failures=\"2\"><AlwaysFailure/><AlwaysSuccess/>"
      "<Busy name=\"B\" cycles=\"1\"/></ParallelAll>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
}

TEST_F(ParallelAllTest, FailsWhenFailuresReachMaxFailures) {
  load(
      "<ParallelAll max_failures=\"2\"><AlwaysFailure/><AlwaysFailure/><AlwaysSuccess/>"
      "</ParallelAll>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
}

TEST_F(ParallelAllTest, NegativeMaxFailuresCountsFromTheChildren) {
  // Three children: -1 needs three failures, -2 needs two.
  load(
      "<ParallelAll max_failures=\"-1\"><AlwaysFailure/><AlwaysFailure/><AlwaysSuccess/>"
      "</ParallelAll>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  load(
      "<ParallelAll max_failures=\"-2\"><AlwaysFailure/><AlwaysFailure/><AlwaysSuccess/>"
      "</ParallelAll>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
}

TEST_F(ParallelAllTest, CompletedChildrenAreNotTickedAgain) {
  board_->set("a", Value(0));
  load("<ParallelAll><Script code=\"a += 1\"/><Busy name=\"B\" cycles=\"2\"/></ParallelAll>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(num("a"), 1);
}

TEST_F(ParallelAllTest, SkippedChildrenCountAsDoneButNotAsFailures) {
  load("<ParallelAll><AlwaysFailure _skipIf=\"true\"/><AlwaysSuccess/></ParallelAll>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
}

TEST_F(ParallelAllTest, SkippedChildIsCheckedAgainOnEveryTick) {
  board_->set("n", Value(0));
  load(
      "<ParallelAll><AlwaysSuccess _skipIf=\"n += 1; true\"/><Busy name=\"B\" cycles=\"1\"/>"
      "</ParallelAll>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(num("n"), 2);
}

TEST_F(ParallelAllTest, AllChildrenSkippedIsSkipped) {
  load(
      "<ParallelAll><AlwaysSuccess _skipIf=\"true\"/><AlwaysFailure _skipIf=\"true\"/>"
      "</ParallelAll>");
  EXPECT_EQ(tree_.tickOnce(), kSkipped);
}

TEST_F(ParallelAllTest, MaxFailuresZeroAlwaysFails) {
  load("<ParallelAll max_failures=\"0\"><AlwaysSuccess/><AlwaysSuccess/></ParallelAll>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
}

TEST_F(ParallelAllTest, MaxFailuresAboveChildCountIsAnError) {
  load("<ParallelAll max_failures=\"3\"><AlwaysSuccess/><AlwaysSuccess/></ParallelAll>");
  EXPECT_THROW(tree_.tickOnce(), Error);
}

TEST_F(ParallelAllTest, StartsAfreshAfterFinishing) {
  board_->set("a", Value(0));
  load("<ParallelAll><Script code=\"a += 1\"/><Busy name=\"B\" cycles=\"1\"/></ParallelAll>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(num("a"), 2);
}

}  // namespace
}  // namespace tactex::bt
