// Leaves: AlwaysSuccess/AlwaysFailure, Script, ScriptCondition, SetBlackboard, UnsetBlackboard
// and Sleep.
#include <gtest/gtest.h>

#include <chrono>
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
