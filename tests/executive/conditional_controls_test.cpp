// IfThenElse, WhileDoElse and Switch2..Switch6: which branch runs, when the condition or the
// variable is looked at again, and which running branch is halted when the choice changes.
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "control_test_fixture.hpp"
#include "tactex/executive/blackboard.hpp"
#include "tactex/executive/factory.hpp"
#include "tactex/executive/tree.hpp"
#include "tactex/executive/tree_node.hpp"

namespace tactex::bt {

namespace {

using namespace test;  // NOLINT(google-build-using-namespace): the shared fixture

// A Switch<n> on `variable` whose case i child logs "i" and whose default child logs "D".
std::string switchXml(const std::string& variable, const std::vector<std::string>& cases) {
  const std::string tag = "Switch" + std::to_string(cases.size());
  std::string xml = "<" + tag + " variable=\"" + variable + "\"";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    xml += " case_" + std::to_string(i + 1) + "=\"" + cases[i] + "\"";
  }
  xml += ">";
  for (std::size_t i = 0; i < cases.size(); ++i)
    xml += say(std::to_string(i + 1));
  return xml + say("D") + "</" + tag + ">";
}

// ---- IfThenElse -----------------------------------------------------------------------------

using IfThenElseTest = ControlTest;

TEST_F(IfThenElseTest, RunsThenBranchAndReturnsItsStatus) {
  load("<IfThenElse><AlwaysSuccess/>" + sayFail("T") + say("E") + "</IfThenElse>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(log(), "T");
}

TEST_F(IfThenElseTest, RunsElseBranchWhenConditionFails) {
  load("<IfThenElse><AlwaysFailure/>" + sayFail("T") + say("E") + "</IfThenElse>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "E");
}

TEST_F(IfThenElseTest, WithoutElseFailsWhenConditionFails) {
  load("<IfThenElse><AlwaysFailure/>" + say("T") + "</IfThenElse>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(log(), "");
}

TEST_F(IfThenElseTest, WithoutElseTheFailedConditionIsNotResetSoItsPreconditionIsNotRechecked) {
  board_->set("skip", Value(0));
  load("<IfThenElse><AlwaysFailure _skipIf=\"skip == 1\"/>" + say("T") + "</IfThenElse>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  board_->set("skip", Value(1));
  EXPECT_EQ(tree_.tickOnce(), kFailure);  // the condition still holds FAILURE, so no _skipIf
}

TEST_F(IfThenElseTest, ConditionIsNotReevaluatedWhileBranchRuns) {
  board_->set("go", Value(1));
  load(
      "<IfThenElse><ScriptCondition code=\"log := log .. 'c'; go == 1\"/>"
      "<Busy name=\"T\" cycles=\"2\"/><Busy name=\"E\" cycles=\"2\"/></IfThenElse>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  board_->set("go", Value(0));
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "cTTT");
  EXPECT_EQ(probes_["E"].ticks, 0);
}

TEST_F(IfThenElseTest, RunningConditionIsReturnedAndResumed) {
  load("<IfThenElse><Busy name=\"C\" cycles=\"1\"/>" + say("T") + say("E") + "</IfThenElse>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(log(), "C");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "CCT");
}

TEST_F(IfThenElseTest, EvaluatesConditionAgainAfterFinishing) {
  board_->set("go", Value(1));
  load("<IfThenElse><ScriptCondition code=\"log := log .. 'c'; go == 1\"/>" + say("T") + say("E") +
       "</IfThenElse>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  board_->set("go", Value(0));
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "cTcE");
}

TEST_F(IfThenElseTest, HaltStopsTheBranchAndTheNextTickStartsWithTheCondition) {
  board_->set("go", Value(1));
  load(
      "<IfThenElse><ScriptCondition code=\"log := log .. 'c'; go == 1\"/>"
      "<Busy name=\"T\" cycles=\"-1\"/>" +
      say("E") + "</IfThenElse>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  tree_.haltTree();
  EXPECT_EQ(probes_["T"].halts, 1);
  board_->set("go", Value(0));
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "cTcE");
}

TEST_F(IfThenElseTest, SkippedConditionIsSkipped) {
  load("<IfThenElse><AlwaysSuccess _skipIf=\"true\"/>" + say("T") + say("E") + "</IfThenElse>");
  EXPECT_EQ(tree_.tickOnce(), kSkipped);
  EXPECT_EQ(log(), "");
}

// ---- WhileDoElse ----------------------------------------------------------------------------

using WhileDoElseTest = ControlTest;

constexpr const char* kWhileDoElseTree =
    "<WhileDoElse><ScriptCondition code=\"log := log .. 'c'; go == 1\"/>"
    "<Busy name=\"D\" cycles=\"-1\"/><Busy name=\"E\" cycles=\"-1\"/></WhileDoElse>";

TEST_F(WhileDoElseTest, ReevaluatesConditionEveryTickAndHaltsDoWhenItFails) {
  board_->set("go", Value(1));
  load(kWhileDoElseTree);
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(log(), "cDcD");
  board_->set("go", Value(0));
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(log(), "cDcDcE");
  EXPECT_EQ(probes_["D"].halts, 1);
}

TEST_F(WhileDoElseTest, ConditionHoldingAgainHaltsElseAndRestartsDo) {
  board_->set("go", Value(1));
  load(kWhileDoElseTree);
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  board_->set("go", Value(0));
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  board_->set("go", Value(1));
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(probes_["E"].halts, 1);
  EXPECT_EQ(probes_["D"].starts, 2);
  EXPECT_EQ(log(), "cDcEcD");
}

TEST_F(WhileDoElseTest, WithoutElseFailsAndHaltsDoWhenConditionFails) {
  board_->set("go", Value(1));
  load(
      "<WhileDoElse><ScriptCondition code=\"go == 1\"/><Busy name=\"D\" cycles=\"-1\"/>"
      "</WhileDoElse>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  board_->set("go", Value(0));
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(probes_["D"].halts, 1);
}

TEST_F(WhileDoElseTest, ReturnsTheBranchResultAndStartsOverAfterIt) {
  load("<WhileDoElse><AlwaysSuccess/><Busy name=\"D\" cycles=\"1\" result=\"FAILURE\"/>" +
       say("E") + "</WhileDoElse>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(probes_["D"].starts, 2);
  EXPECT_EQ(log(), "DDD");
}

TEST_F(WhileDoElseTest, RunningConditionIsReturnedWithoutTickingABranch) {
  load("<WhileDoElse><Busy name=\"C\" cycles=\"1\"/>" + say("D") + say("E") + "</WhileDoElse>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(log(), "C");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "CCD");
}

TEST_F(WhileDoElseTest, SkippedConditionIsSkipped) {
  load("<WhileDoElse><AlwaysSuccess _skipIf=\"true\"/>" + say("D") + say("E") + "</WhileDoElse>");
  EXPECT_EQ(tree_.tickOnce(), kSkipped);
  EXPECT_EQ(log(), "");
}

// ---- Switch ---------------------------------------------------------------------------------

using SwitchTest = ControlTest;

TEST_F(SwitchTest, MatchesAStringCase) {
  board_->set("v", Value("blue"));
  load(switchXml("{v}", {"red", "blue", "green"}));
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "2");
}

TEST_F(SwitchTest, RunsTheDefaultChildWhenNoCaseMatches) {
  board_->set("v", Value("pink"));
  load(switchXml("{v}", {"red", "blue", "green"}));
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "D");
}

TEST_F(SwitchTest, RunsTheDefaultChildWhenTheVariableIsMissing) {
  load(switchXml("{absent}", {"red", "blue"}));
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "D");
}

TEST_F(SwitchTest, FirstMatchingCaseWins) {
  load(switchXml("a", {"b", "a", "a"}));
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "2");
}

TEST_F(SwitchTest, CaseMayComeFromTheBlackboard) {
  board_->set("want", Value("x"));
  load(switchXml("x", {"y", "{want}"}));
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "2");
}

TEST_F(SwitchTest, IntegerEntryMatchesCaseText) {
  board_->set("v", Value(42));
  load(switchXml("{v}", {"41", "42", "43"}));
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "2");
}

TEST_F(SwitchTest, IntegersAreComparedByValue) {
  board_->set("v", Value(7));
  load(switchXml("{v}", {"5", "07", "7"}));
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "2");
}

TEST_F(SwitchTest, RealMatchesTheEqualRealCaseNotItsIntegerPart) {
  board_->set("v", Value(2.5));
  load(switchXml("{v}", {"2", "2.5", "3"}));
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "2");
}

TEST_F(SwitchTest, WholeRealFromADivisionMatchesTheIntegerCase) {
  load("<Sequence><Script code=\"v := 4 / 2\"/>" + switchXml("{v}", {"1", "2", "3"}) +
       "</Sequence>");
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  ASSERT_EQ(board_->get("v").kind(), Value::Kind::kReal);
  EXPECT_EQ(log(), "2");
}

TEST_F(SwitchTest, NumericTextMustBeAWholeNumber) {
  load(switchXml("42abc", {"42", "4"}));
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "D");
}

TEST_F(SwitchTest, TextWithALeadingSpaceIsNotANumber) {
  board_->set("v", Value(" 42"));
  load(switchXml("{v}", {"42", "4"}));
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "D");
}

TEST_F(SwitchTest, TextWithAPlusSignIsNotANumber) {
  load(switchXml("+42", {"42", "4"}));
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "D");
}

TEST_F(SwitchTest, HexTextIsNotANumber) {
  load(switchXml("0x2A", {"42", "4"}));
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "D");
}

TEST_F(SwitchTest, EnumNameVariableMatchesItsNumber) {
  factory_.registerScriptingEnum("RED", 0);
  factory_.registerScriptingEnum("GREEN", 1);
  factory_.registerScriptingEnum("BLUE", 2);
  load(switchXml("BLUE", {"0", "1", "2"}));
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "3");
}

TEST_F(SwitchTest, NumberVariableMatchesAnEnumNameCase) {
  factory_.registerScriptingEnum("RED", 0);
  factory_.registerScriptingEnum("GREEN", 1);
  board_->set("v", Value(1));
  load(switchXml("{v}", {"RED", "GREEN"}));
  EXPECT_EQ(tree_.tickOnce(), kSuccess);
  EXPECT_EQ(log(), "2");
}

TEST_F(SwitchTest, ReturnsTheStatusOfTheChosenChild) {
  load("<Switch2 variable=\"b\" case_1=\"a\" case_2=\"b\">" + say("1") + sayFail("2") + say("D") +
       "</Switch2>");
  EXPECT_EQ(tree_.tickOnce(), kFailure);
  EXPECT_EQ(log(), "2");
}

TEST_F(SwitchTest, SkippedChildMakesTheSwitchSkippedWithoutTryingTheDefault) {
  load("<Switch2 variable=\"a\" case_1=\"a\" case_2=\"b\"><AlwaysSuccess _skipIf=\"true\"/>" +
       say("2") + say("D") + "</Switch2>");
  EXPECT_EQ(tree_.tickOnce(), kSkipped);
  EXPECT_EQ(log(), "");
}

TEST_F(SwitchTest, RunningBranchKeepsRunningWhileItsCaseMatches) {
  board_->set("v", Value("a"));
  load(
      "<Switch2 variable=\"{v}\" case_1=\"a\" case_2=\"b\"><Busy name=\"A\" cycles=\"-1\"/>"
      "<Busy name=\"B\" cycles=\"-1\"/><Busy name=\"D\" cycles=\"-1\"/></Switch2>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(probes_["A"].ticks, 2);
  EXPECT_EQ(probes_["A"].starts, 1);
  EXPECT_EQ(probes_["A"].halts, 0);
}

TEST_F(SwitchTest, ChangedMatchHaltsTheRunningBranch) {
  board_->set("v", Value("a"));
  load(
      "<Switch2 variable=\"{v}\" case_1=\"a\" case_2=\"b\"><Busy name=\"A\" cycles=\"-1\"/>"
      "<Busy name=\"B\" cycles=\"-1\"/><Busy name=\"D\" cycles=\"-1\"/></Switch2>");
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  board_->set("v", Value("b"));
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(probes_["A"].halts, 1);
  EXPECT_EQ(probes_["B"].ticks, 1);
  board_->set("v", Value("zzz"));
  EXPECT_EQ(tree_.tickOnce(), kRunning);
  EXPECT_EQ(probes_["B"].halts, 1);
  EXPECT_EQ(log(), "ABD");
}

TEST_F(SwitchTest, EverySizeMatchesItsLastCaseAndHasADefault) {
  for (std::size_t n = 2; n <= 6; ++n) {
    SCOPED_TRACE("Switch" + std::to_string(n));
    std::vector<std::string> cases;
    for (std::size_t i = 1; i <= n; ++i)
      cases.push_back("c" + std::to_string(i));
    board_->set("log", Value(""));
    board_->set("v", Value("c" + std::to_string(n)));
    load(switchXml("{v}", cases));
    EXPECT_EQ(tree_.tickOnce(), kSuccess);
    board_->set("v", Value("none"));
    EXPECT_EQ(tree_.tickOnce(), kSuccess);
    EXPECT_EQ(log(), std::to_string(n) + "D");
  }
}

TEST_F(SwitchTest, WrongNumberOfChildrenIsRejected) {
  EXPECT_ANY_THROW({
    load("<Switch2 variable=\"a\" case_1=\"a\" case_2=\"b\">" + say("1") + say("2") + "</Switch2>");
    tree_.tickOnce();
  });
}

}  // namespace
}  // namespace tactex::bt
