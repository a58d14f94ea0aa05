// The script language: literals, precedence, evaluation order, assignment rules and errors.
#include "tactex/executive/script.hpp"

#include <gtest/gtest.h>

#include <string>

#include "tactex/executive/blackboard.hpp"
#include "tactex/executive/errors.hpp"

namespace tactex::bt {
namespace {

class ScriptTest : public ::testing::Test {
 protected:
  Value run(const std::string& code, const EnumTable* enums = nullptr) {
    return Script::compile(code).run(*board_, enums);
  }
  // The column a syntax error reports, or 0 when the code compiles.
  static int syntaxErrorColumn(const std::string& code) {
    try {
      Script::compile(code);
    } catch (const ScriptSyntaxError& error) {
      return error.column();
    }
    return 0;
  }
  static std::string syntaxErrorMessage(const std::string& code) {
    try {
      Script::compile(code);
    } catch (const ScriptSyntaxError& error) {
      return error.what();
    }
    return {};
  }
  std::string runtimeErrorMessage(const std::string& code) {
    try {
      run(code);
    } catch (const RuntimeError& error) {
      return error.what();
    }
    return {};
  }

  Blackboard::Ptr board_ = Blackboard::create();
};

TEST_F(ScriptTest, IntegerLiteralsAreInts) {
  const Value value = run("42");
  ASSERT_EQ(value.kind(), Value::Kind::kInt);
  EXPECT_EQ(value.asIntUnchecked(), 42);
}

TEST_F(ScriptTest, HexLiteralsAreInts) {
  const Value value = run("0x2A");
  ASSERT_EQ(value.kind(), Value::Kind::kInt);
  EXPECT_EQ(value.asIntUnchecked(), 42);
  EXPECT_EQ(run("0XfF").asIntUnchecked(), 255);
}

TEST_F(ScriptTest, FractionOrExponentMakesAReal) {
  const Value fraction = run("2.5");
  ASSERT_EQ(fraction.kind(), Value::Kind::kReal);
  EXPECT_DOUBLE_EQ(fraction.asRealUnchecked(), 2.5);
  const Value exponent = run("3e2");
  ASSERT_EQ(exponent.kind(), Value::Kind::kReal);
  EXPECT_DOUBLE_EQ(exponent.asRealUnchecked(), 300.0);
  EXPECT_DOUBLE_EQ(run("1.5E-1").asRealUnchecked(), 0.15);
}

TEST_F(ScriptTest, BooleanLiteralsAreRealOneAndZero) {
  EXPECT_EQ(run("true"), Value(1.0));
  EXPECT_EQ(run("false"), Value(0.0));
}

TEST_F(ScriptTest, StringLiteralsAreVerbatimWithoutEscapes) {
  EXPECT_EQ(run("'a \\n b'"), Value("a \\n b"));
  EXPECT_EQ(run("'true'"), Value("true"));
}

TEST_F(ScriptTest, ArithmeticAlwaysGivesReals) {
  EXPECT_EQ(run("5 / 2"), Value(2.5));
  EXPECT_EQ(run("2 + 3"), Value(5.0));
  EXPECT_EQ(run("-3"), Value(-3.0));
}

TEST_F(ScriptTest, MultiplicationBindsTighterThanAddition) {
  EXPECT_EQ(run("2 + 3 * 4"), Value(14.0));
  EXPECT_EQ(run("(2 + 3) * 4"), Value(20.0));
  EXPECT_EQ(run("10 - 4 - 3"), Value(3.0));  // left associative
  EXPECT_EQ(run("2 + 3 * 4 == 14"), Value(1.0));
}

TEST_F(ScriptTest, BitOperatorsBindLooserThanArithmetic) {
  board_->set("a", Value(5));
  board_->set("b", Value(2));
  EXPECT_EQ(run("(a & 4) | (b ^ 3)"), Value(5.0));
  EXPECT_EQ(run("(a & 4) | (b ^ 3) == 5"), Value(1.0));
  EXPECT_EQ(run("6 | 1 & 0"), Value(6.0));  // & before |: (6|1)&0 would be 0
  EXPECT_EQ(run("1 + 1 == 2 && 3 > 2"), Value(1.0));
  EXPECT_EQ(run("2 + 2 & 4"), Value(4.0));  // (2+2) & 4
}

TEST_F(ScriptTest, UnaryBindsTighterThanBinary) {
  EXPECT_EQ(run("-2 * 3"), Value(-6.0));
  EXPECT_EQ(run("!0 + 1"), Value(2.0));  // (!0) + 1, not !(0 + 1)
  EXPECT_EQ(run("--4"), Value(4.0));
}

TEST_F(ScriptTest, ComplementOfZeroIsMinusOne) {
  EXPECT_EQ(run("~0"), Value(-1.0));
  EXPECT_EQ(run("~2.5"), Value(-3.0));  // the fraction is truncated first
}

TEST_F(ScriptTest, BitOperatorsRejectFractions) {
  EXPECT_NE(runtimeErrorMessage("3 & 1.5").find("integer"), std::string::npos);
  EXPECT_EQ(run("3.0 & 1"), Value(1.0));
}

TEST_F(ScriptTest, LogicOperatorsNeedZeroOrOne) {
  EXPECT_EQ(run("1 && 0"), Value(0.0));
  EXPECT_EQ(run("0 || 1"), Value(1.0));
  EXPECT_THROW(run("2 && 1"), RuntimeError);
  EXPECT_THROW(run("-1.0 || 1"), RuntimeError);
  EXPECT_THROW(run("'a' && 1"), RuntimeError);
}

TEST_F(ScriptTest, ComparisonsChain) {
  board_->set("a", Value(3));
  EXPECT_EQ(run("1 < a <= 5"), Value(1.0));
  EXPECT_EQ(run("1 < a <= 2"), Value(0.0));
  EXPECT_EQ(run("4 < a <= 5"), Value(0.0));
  EXPECT_EQ(run("3 == a == 3.0"), Value(1.0));
}

TEST_F(ScriptTest, ChainStopsAtFirstFalsePair) {
  run("n := 0");
  EXPECT_EQ(run("5 < 1 < (n := 7)"), Value(0.0));
  EXPECT_EQ(board_->get("n"), Value(0));
  EXPECT_EQ(run("1 < 5 < (n := 7)"), Value(1.0));
  EXPECT_EQ(board_->get("n"), Value(7));
}

TEST_F(ScriptTest, EqualityUsesFloatEpsilon) {
  EXPECT_EQ(run("0.1 + 0.2 == 0.3"), Value(1.0));
  EXPECT_EQ(run("1.0 == 1.0000001"), Value(1.0));
  EXPECT_EQ(run("1.0 != 1.001"), Value(1.0));
}

TEST_F(ScriptTest, StringsCompareLexicographically) {
  EXPECT_EQ(run("'hello' < 'world'"), Value(1.0));
  EXPECT_EQ(run("'abc' == 'abc'"), Value(1.0));
  EXPECT_EQ(run("'b' <= 'a'"), Value(0.0));
}

TEST_F(ScriptTest, StringAgainstNumberParsesTheString) {
  board_->set("factor", Value("3"));
  EXPECT_EQ(run("factor == 3"), Value(1.0));
  EXPECT_EQ(run("2.5 < '3'"), Value(1.0));
  EXPECT_EQ(run("'true' == 1"), Value(1.0));
  EXPECT_THROW(run("'abc' == 3"), RuntimeError);
}

TEST_F(ScriptTest, LogicDoesNotShortCircuit) {
  run("left := 0; right := 0");
  EXPECT_EQ(run("(left := 1) == 0 && (right := 1) == 1"), Value(0.0));
  EXPECT_EQ(board_->get("right"), Value(1));
  run("right := 0");
  EXPECT_EQ(run("(left := 1) == 1 || (right := 1) == 1"), Value(1.0));
  EXPECT_EQ(board_->get("right"), Value(1));
}

TEST_F(ScriptTest, TernaryEvaluatesOnlyTheChosenBranch) {
  run("taken := 0; skipped := 0");
  EXPECT_EQ(run("1 > 0 ? (taken := 1) : (skipped := 1)"), Value(1));
  EXPECT_EQ(board_->get("taken"), Value(1));
  EXPECT_EQ(board_->get("skipped"), Value(0));
  EXPECT_EQ(run("1 ? 'yes' : never_defined"), Value("yes"));
  EXPECT_EQ(run("0 ? never_defined : 'no'"), Value("no"));
}

TEST_F(ScriptTest, TernaryElseBranchNests) {
  EXPECT_EQ(run("0 ? 'a' : 1 ? 'b' : 'c'"), Value("b"));
  EXPECT_EQ(run("0 ? 'a' : 0 ? 'b' : 'c'"), Value("c"));
  EXPECT_EQ(run("1 ? 'a' : 0 ? 'b' : 'c'"), Value("a"));
}

TEST_F(ScriptTest, ConcatenationFormatsNumbers) {
  EXPECT_EQ(run("'half:' .. 0.5"), Value("half:0.500000"));
  EXPECT_EQ(run("'n' .. 3"), Value("n3"));
  EXPECT_EQ(run("3 .. 'n'"), Value("3n"));
  EXPECT_EQ(run("65..'x'"), Value("65x"));
  EXPECT_EQ(run("'x' .. true"), Value("x1.000000"));
}

TEST_F(ScriptTest, PlusJoinsTwoStringsOnly) {
  EXPECT_EQ(run("'ab' + 'cd'"), Value("abcd"));
  const std::string message = runtimeErrorMessage("'ab' + 1");
  EXPECT_NE(message.find("operation not permitted"), std::string::npos) << message;
  EXPECT_NE(message.find("std::string + int"), std::string::npos) << message;
  EXPECT_THROW(run("1 .. 2"), RuntimeError);
  EXPECT_THROW(run("'a' - 'b'"), RuntimeError);
}

TEST_F(ScriptTest, BooleanEntriesActAsOneAndZero) {
  board_->setTyped("flag", true);
  EXPECT_EQ(run("flag == true"), Value(1.0));
  EXPECT_EQ(run("flag && 1"), Value(1.0));
  EXPECT_EQ(run("flag + 1"), Value(2.0));
  EXPECT_EQ(run("'f' .. flag"), Value("f1"));
}

TEST_F(ScriptTest, OpaqueValuesAreRejectedByOperators) {
  board_->set("pose", Value::opaque(std::string("opaque")));
  EXPECT_THROW(run("pose + 1"), RuntimeError);
  EXPECT_THROW(run("pose == 1"), RuntimeError);
  EXPECT_THROW(run("-pose"), RuntimeError);
}

TEST_F(ScriptTest, TernaryConditionIsAnyNonZeroNumber) {
  EXPECT_EQ(run("-1 ? 'a' : 'b'"), Value("a"));
  EXPECT_EQ(run("'0' ? 'a' : 'b'"), Value("b"));
  EXPECT_THROW(run("'abc' ? 'a' : 'b'"), RuntimeError);
}

TEST_F(ScriptTest, RuntimeErrorsNameTheColumn) {
  const std::string message = runtimeErrorMessage("x := 10; x /= 4");
  EXPECT_NE(message.find("column 12"), std::string::npos) << message;
}

TEST_F(ScriptTest, ValueOfScriptIsLastStatement) {
  EXPECT_EQ(run("a := 1; b := 2; a + b"), Value(3.0));
  EXPECT_EQ(run("a := 1 b := 5"), Value(5));  // ';' is optional
  EXPECT_EQ(run("a := 4;;"), Value(4));
  EXPECT_EQ(run("a := 1;\n b := a\n"), Value(1));
}

TEST_F(ScriptTest, CreateAssignmentStoresTheValueKind) {
  run("i := 3; r := 2.5; s := 'txt'");
  EXPECT_EQ(board_->get("i"), Value(3));
  EXPECT_EQ(board_->get("r"), Value(2.5));
  EXPECT_EQ(board_->get("s"), Value("txt"));
}

TEST_F(ScriptTest, IntEntryStaysIntUnderCompoundAssignment) {
  EXPECT_EQ(run("x := 10; x += 1"), Value(11));
  EXPECT_EQ(board_->get("x"), Value(11));
  EXPECT_EQ(run("x *= 2"), Value(22));
  EXPECT_EQ(run("x = 4.0"), Value(4));
}

TEST_F(ScriptTest, FractionIntoIntEntryFails) {
  const std::string message = runtimeErrorMessage("x := 10; x /= 4");
  EXPECT_EQ(message.rfind("script 'x := 10; x /= 4': ", 0), 0u) << message;
  EXPECT_NE(message.find("Invalid floating point to integer conversion"), std::string::npos)
      << message;
  EXPECT_EQ(board_->get("x"), Value(10));
  EXPECT_THROW(run("x = 2.5"), RuntimeError);
}

TEST_F(ScriptTest, RealEntryTakesIntegersAsReals) {
  EXPECT_EQ(run("r := 1.5; r = 3"), Value(3.0));
  EXPECT_EQ(board_->get("r").kind(), Value::Kind::kReal);
}

TEST_F(ScriptTest, StringIntoNumberEntryIsParsed) {
  EXPECT_EQ(run("n := 1; n = '7'"), Value(7));
  EXPECT_THROW(run("n = 'seven'"), RuntimeError);
}

TEST_F(ScriptTest, IntegersADoubleCannotHoldAreRefusedNotRounded) {
  const std::string message = runtimeErrorMessage("9007199254740993 + 0");
  EXPECT_NE(message.find("column 18: loss of precision: the integer 9007199254740993"),
            std::string::npos)
      << message;
  EXPECT_EQ(run("9007199254740992 + 0"), Value(9007199254740992.0));        // 2^53
  EXPECT_EQ(run("4611686018427387904 * 1"), Value(4611686018427387904.0));  // 2^62 is exact
  EXPECT_THROW(run("-9007199254740993"), RuntimeError);
  EXPECT_THROW(run("9007199254740993 < 1.5"), RuntimeError);
  EXPECT_THROW(run("0x7FFFFFFFFFFFFFFF & 0x7FFFFFFFFFFFFFFF"), RuntimeError);
  EXPECT_THROW(run("~9007199254740992"), RuntimeError);  // -2^53 - 1
  EXPECT_EQ(run("~9007199254740993"), Value(-9007199254740994.0));
  EXPECT_THROW(run("r := 0.5; r = 9007199254740993"), RuntimeError);
  EXPECT_EQ(board_->get("r"), Value(0.5));
}

TEST_F(ScriptTest, LargeIntegersAreStoredAndComparedExactly) {
  EXPECT_EQ(run("x := 9007199254740993"), Value(std::int64_t{9007199254740993}));
  EXPECT_EQ(run("x == 9007199254740993"), Value(1.0));
  EXPECT_EQ(run("x == 9007199254740992"), Value(0.0));
  EXPECT_EQ(run("9007199254740992 < x <= 9223372036854775807"), Value(1.0));
  EXPECT_EQ(run("'9007199254740993' == x"), Value(1.0));
  EXPECT_THROW(run("x += 1"), RuntimeError);
  EXPECT_EQ(board_->get("x"), Value(std::int64_t{9007199254740993}));
}

TEST_F(ScriptTest, TrueAndFalseIntoNumberEntriesAreOneAndZero) {
  EXPECT_EQ(run("x := 1; x = 'true'"), Value(1));
  EXPECT_EQ(run("x = 'false'"), Value(0));
  EXPECT_EQ(board_->get("x"), Value(0));
  // 'true' is the real 1.0 in scripts, so b is a real entry.
  EXPECT_EQ(run("b := true; b = 'false'"), Value(0.0));
  EXPECT_EQ(run("b = 'true'"), Value(1.0));
  const std::string message = runtimeErrorMessage("x = 'yes'");
  EXPECT_NE(message.find("cannot store 'yes' in entry 'x', which holds a number"),
            std::string::npos)
      << message;
  EXPECT_EQ(board_->get("x"), Value(0));
}

TEST_F(ScriptTest, TextIntoABoolEntryIsTrueFalseOneOrZero) {
  board_->setTyped("flag", true);
  EXPECT_EQ(run("flag = 'false'"), Value(false));
  EXPECT_EQ(run("flag = 'TRUE'"), Value(true));
  EXPECT_EQ(run("flag = '0'"), Value(false));
  const std::string message = runtimeErrorMessage("flag = 'maybe'");
  EXPECT_NE(message.find("cannot store 'maybe' in entry 'flag', which holds a bool"),
            std::string::npos)
      << message;
  EXPECT_EQ(board_->get("flag"), Value(false));
}

TEST_F(ScriptTest, EnumNamesInTextIntoNumberEntriesAreTheirValues) {
  const EnumTable enums{{"RED", 1}, {"GREEN", 2}};
  EXPECT_EQ(run("c := 0; c = 'GREEN'", &enums), Value(2));
  EXPECT_EQ(run("r := 0.5; r = 'RED'", &enums), Value(1.0));
  EXPECT_THROW(run("c = 'BLUE'", &enums), RuntimeError);
  EXPECT_THROW(run("c = 'GREEN'"), RuntimeError);  // without the table it is only text
  EXPECT_EQ(board_->get("c"), Value(2));
}

TEST_F(ScriptTest, NumberIntoStringEntryFails) {
  EXPECT_THROW(run("s := 'hello'; s = 1.0"), RuntimeError);
  EXPECT_EQ(board_->get("s"), Value("hello"));
}

TEST_F(ScriptTest, PlusEqualsAppendsStrings) {
  EXPECT_EQ(run("s := 'ab'; s += 'cd'"), Value("abcd"));
  EXPECT_THROW(run("s += 1"), RuntimeError);
  EXPECT_THROW(run("s -= 'x'"), RuntimeError);
}

TEST_F(ScriptTest, TypedEmptyEntryParsesStrings) {
  board_->ensure("count", PortType::of<int>());
  EXPECT_EQ(run("count := '12'"), Value(12));
}

TEST_F(ScriptTest, AssignmentIsAnExpression) {
  run("sc := 0");
  EXPECT_EQ(run("(sc = 1) > 0"), Value(1.0));
  EXPECT_EQ(board_->get("sc"), Value(1));
  EXPECT_EQ(run("a := b := 3"), Value(3));
  EXPECT_EQ(board_->get("a"), Value(3));
  EXPECT_EQ(board_->get("b"), Value(3));
}

TEST_F(ScriptTest, AssignmentWritesBumpTheSequence) {
  run("x := 1");
  Blackboard::Entry* entry = board_->find("x");
  ASSERT_NE(entry, nullptr);
  const auto before = entry->sequence;
  run("x += 1");
  EXPECT_EQ(entry->sequence, before + 1);
}

TEST_F(ScriptTest, PlainAssignmentNeedsAnExistingEntry) {
  const std::string message = runtimeErrorMessage("missing = 1");
  EXPECT_NE(message.find("missing"), std::string::npos) << message;
  EXPECT_NE(message.find(":="), std::string::npos) << message;
  EXPECT_EQ(board_->find("missing"), nullptr);
  EXPECT_THROW(run("missing += 1"), RuntimeError);
}

TEST_F(ScriptTest, UndefinedVariableIsNamed) {
  const std::string message = runtimeErrorMessage("ghost + 1");
  EXPECT_EQ(message.rfind("script 'ghost + 1': ", 0), 0u) << message;
  EXPECT_NE(message.find("'ghost'"), std::string::npos) << message;
}

TEST_F(ScriptTest, EmptyEntryIsNotInitialized) {
  board_->ensure("blank");
  const std::string message = runtimeErrorMessage("blank + 1");
  EXPECT_NE(message.find("left operand of + is not initialized"), std::string::npos) << message;
  EXPECT_NE(runtimeErrorMessage("1 < blank").find("right operand of < is not initialized"),
            std::string::npos);
  // The target is created before the value is evaluated, so a new x reads as empty.
  EXPECT_NE(runtimeErrorMessage("y := y").find("right operand of := is not initialized"),
            std::string::npos);
}

TEST_F(ScriptTest, EnumNamesComeFirst) {
  const EnumTable enums{{"RED", 1}, {"GREEN", 2}};
  board_->set("GREEN", Value(99));
  EXPECT_EQ(run("GREEN", &enums), Value(2.0));
  EXPECT_EQ(run("c := RED; c == RED", &enums), Value(1.0));
  EXPECT_EQ(run("'GREEN' == GREEN", &enums), Value(1.0));  // a string names an enum
  EXPECT_EQ(run("GREEN"), Value(99));                      // without the table: the entry
}

TEST_F(ScriptTest, AtAddressesTheRootBlackboard) {
  Blackboard::Ptr child = Blackboard::create(board_);
  Script script = Script::compile("@counter := 5; @counter += 1; local := @counter");
  EXPECT_EQ(script.run(*child), Value(6));
  EXPECT_EQ(board_->get("counter"), Value(6));
  EXPECT_EQ(child->find("counter"), nullptr);  // no autoremap: only '@' reaches the root
  EXPECT_EQ(child->get("local"), Value(6));
  EXPECT_EQ(board_->find("local"), nullptr);
}

TEST_F(ScriptTest, CachedEntryFollowsTheBlackboard) {
  Script script = Script::compile("v");
  Blackboard::Ptr other = Blackboard::create();
  board_->set("v", Value(1));
  other->set("v", Value(2));
  EXPECT_EQ(script.run(*board_), Value(1));
  EXPECT_EQ(script.run(*other), Value(2));
  EXPECT_EQ(script.run(*board_), Value(1));
  board_->unset("v");
  EXPECT_THROW(script.run(*board_), RuntimeError);
  board_->set("v", Value(3));
  EXPECT_EQ(script.run(*board_), Value(3));
}

TEST_F(ScriptTest, TruthyRules) {
  EXPECT_TRUE(Script::truthy(Value(true)));
  EXPECT_FALSE(Script::truthy(Value(false)));
  EXPECT_TRUE(Script::truthy(Value(1)));
  EXPECT_FALSE(Script::truthy(Value(0)));
  EXPECT_THROW(Script::truthy(Value(2)), RuntimeError);
  EXPECT_TRUE(Script::truthy(Value(0.5)));
  EXPECT_FALSE(Script::truthy(Value(0.0)));
  EXPECT_THROW(Script::truthy(Value(-1.0)), RuntimeError);
  EXPECT_THROW(Script::truthy(Value("1")), RuntimeError);
  EXPECT_THROW(Script::truthy(Value()), RuntimeError);
}

TEST_F(ScriptTest, SyntaxErrorAtEndPointsPastTheText) {
  const std::string code = "a := (1 + ";
  EXPECT_EQ(syntaxErrorColumn(code), static_cast<int>(code.size()) + 1);
  EXPECT_NE(syntaxErrorMessage(code).find("expected operand, got end of script"),
            std::string::npos);
}

TEST_F(ScriptTest, SyntaxErrorsPointAtTheOffendingToken) {
  EXPECT_EQ(syntaxErrorColumn("a := 3 % 2"), 8);
  EXPECT_NE(syntaxErrorMessage("a := 3 % 2").find("'%'"), std::string::npos);
  EXPECT_EQ(syntaxErrorColumn("(1 + 2"), 7);
  EXPECT_NE(syntaxErrorMessage("(1 + 2").find("expected ')'"), std::string::npos);
  EXPECT_EQ(syntaxErrorColumn("; a := 1"), 1);
  EXPECT_EQ(syntaxErrorColumn("x := 'open"), 6);
  EXPECT_EQ(syntaxErrorColumn("a ? b c"), 7);
  EXPECT_EQ(syntaxErrorColumn("y := \"text\""), 6);
}

TEST_F(ScriptTest, MalformedNumbersAreSyntaxErrors) {
  EXPECT_EQ(syntaxErrorColumn("1 + 65."), 5);
  EXPECT_NE(syntaxErrorColumn("3foo"), 0);
  EXPECT_NE(syntaxErrorColumn("0x"), 0);
  EXPECT_NE(syntaxErrorColumn("0x100g"), 0);
  EXPECT_NE(syntaxErrorColumn("3e+"), 0);
  EXPECT_NE(syntaxErrorColumn("1.2.3"), 0);
  EXPECT_NE(syntaxErrorColumn("99999999999999999999"), 0);
}

TEST_F(ScriptTest, EmptyScriptIsASyntaxError) {
  EXPECT_NE(syntaxErrorMessage("").find("empty script"), std::string::npos);
  EXPECT_NE(syntaxErrorMessage(" \n\t ").find("empty script"), std::string::npos);
}

TEST_F(ScriptTest, AssignmentTargetMustBeAName) {
  EXPECT_NE(syntaxErrorColumn("'hello' = 'world'"), 0);
  EXPECT_NE(syntaxErrorColumn("x + y = 3"), 0);
  EXPECT_NE(syntaxErrorColumn("a ? b : c = 3"), 0);
}

TEST_F(ScriptTest, DeepNestingIsASyntaxErrorNotACrash) {
  EXPECT_NE(syntaxErrorColumn(std::string(100000, '(')), 0);
  EXPECT_NE(syntaxErrorColumn(std::string(100000, '-') + "1"), 0);
  std::string long_chain = "1";
  for (int i = 0; i < 100000; ++i)
    long_chain += "+1";
  EXPECT_NE(syntaxErrorColumn(long_chain), 0);
  std::string assignments;
  for (int i = 0; i < 100000; ++i)
    assignments += "a:=";
  EXPECT_NE(syntaxErrorColumn(assignments + "1"), 0);
  // Moderate nesting still works.
  EXPECT_EQ(run(std::string(50, '(') + "7" + std::string(50, ')')), Value(7));
}

TEST_F(ScriptTest, ArbitraryBytesOnlyEverThrowSyntaxErrors) {
  std::uint32_t state = 12345;
  for (int round = 0; round < 2000; ++round) {
    std::string code;
    const int length = 1 + round % 40;
    for (int i = 0; i < length; ++i) {
      state = state * 1664525u + 1013904223u;
      code += static_cast<char>(state >> 24);
    }
    try {
      Script::compile(code);
    } catch (const ScriptSyntaxError&) {
    } catch (...) {
      ADD_FAILURE() << "unexpected exception type for input of length " << code.size();
    }
  }
  SUCCEED();
}

TEST_F(ScriptTest, RuntimeErrorsStartWithTheScriptText) {
  const std::string message = runtimeErrorMessage("-'a'");
  EXPECT_EQ(message.rfind("script '-'a'': ", 0), 0u) << message;
}

TEST_F(ScriptTest, SourceIsKept) {
  EXPECT_EQ(Script::compile("a := 1").source(), "a := 1");
  EXPECT_TRUE(Script().empty());
  EXPECT_FALSE(Script::compile("1").empty());
}

}  // namespace
}  // namespace tactex::bt
