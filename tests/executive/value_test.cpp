// Value: the kinds it holds, its conversions (BehaviorTree.CPP's Any rules), parseNumber, and the
// toValue/fromValue bridge to C++ types, including a user type through TypeTraits<T>.
#include "tactex/executive/value.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "tactex/executive/convert.hpp"
#include "tactex/executive/factory.hpp"
#include "tactex/executive/ports.hpp"
#include "tactex/executive/status.hpp"

namespace {

// A user type that ports can parse from "x;y" and print back.
struct Point2D {
  double x = 0.0;
  double y = 0.0;
};

// A user type with no text form at all.
struct Opaque {
  int secret = 0;
};

enum class Color : std::int8_t { kRed = 1, kGreen = 2, kBlue = 3 };

}  // namespace

namespace tactex::bt {

template <>
struct TypeTraits<Point2D> {
  static constexpr bool kHasParser = true;
  static std::string name() { return "Point2D"; }
  static Point2D parse(std::string_view text) {
    const auto parts = splitOnSemicolons(text);
    if (parts.size() != 2) throw std::invalid_argument("expected 'x;y'");
    return Point2D{TypeTraits<double>::parse(parts[0]), TypeTraits<double>::parse(parts[1])};
  }
  static std::string print(const Point2D& p) {
    return Value(p.x).toString() + ";" + Value(p.y).toString();
  }
};

}  // namespace tactex::bt

namespace tactex::bt {
namespace {

// ---- kinds -------------------------------------------------------------------------------

TEST(ValueKinds, ConstructorsPickTheKind) {
  EXPECT_TRUE(Value().empty());
  EXPECT_EQ(Value().kind(), Value::Kind::kEmpty);
  EXPECT_EQ(Value(true).kind(), Value::Kind::kBool);
  EXPECT_EQ(Value(7).kind(), Value::Kind::kInt);
  EXPECT_EQ(Value(7u).kind(), Value::Kind::kInt);
  EXPECT_EQ(Value(7LL).kind(), Value::Kind::kInt);
  EXPECT_EQ(Value(2.5).kind(), Value::Kind::kReal);
  EXPECT_EQ(Value(2.5f).kind(), Value::Kind::kReal);
  EXPECT_EQ(Value("text").kind(), Value::Kind::kString);
  EXPECT_EQ(Value(std::string("text")).kind(), Value::Kind::kString);
  EXPECT_EQ(Value(std::string_view("text")).kind(), Value::Kind::kString);
  EXPECT_TRUE(Value(3).isNumber());
  EXPECT_TRUE(Value(3.5).isNumber());
  EXPECT_FALSE(Value("3").isNumber());
  EXPECT_TRUE(Value("3").isString());
}

TEST(ValueKinds, TypeNamesUsedInMessages) {
  EXPECT_EQ(Value(1).typeName(), "int");
  EXPECT_EQ(Value(1.5).typeName(), "double");
  EXPECT_EQ(Value(false).typeName(), "bool");
  EXPECT_EQ(Value("s").typeName(), "std::string");
}

TEST(ValueKinds, EqualityComparesKindAndContent) {
  EXPECT_EQ(Value(3), Value(3));
  EXPECT_FALSE(Value(3) == Value(4));
  // An integer and a real are different values even when numerically equal.
  EXPECT_FALSE(Value(3) == Value(3.0));
  EXPECT_EQ(Value("a"), Value(std::string("a")));
  EXPECT_FALSE(Value("3") == Value(3));
  EXPECT_EQ(Value(), Value());
}

// ---- conversions -------------------------------------------------------------------------

TEST(ValueConversions, IntegralRealConvertsToInt) {
  EXPECT_EQ(Value(2.0).toInt(), 2);
  EXPECT_EQ(Value(-3.0).toInt(), -3);
  EXPECT_EQ(Value(0.0).toInt(), 0);
}

TEST(ValueConversions, FractionalRealToIntThrows) {
  EXPECT_THROW((void)Value(2.5).toInt(), std::runtime_error);
  EXPECT_THROW((void)Value(-0.1).toInt(), std::runtime_error);
}

TEST(ValueConversions, ConversionErrorNamesTheWantedType) {
  try {
    (void)Value("abc").toInt();
    FAIL() << "'abc' converted to an integer";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("abc"), std::string::npos) << message;
    EXPECT_NE(message.find("int"), std::string::npos) << message;
  }
}

TEST(ValueConversions, NonFiniteRealToIntThrows) {
  EXPECT_THROW((void)Value(1e300).toInt(), std::runtime_error);
}

TEST(ValueConversions, IntToReal) {
  EXPECT_DOUBLE_EQ(Value(3).toReal(), 3.0);
  EXPECT_DOUBLE_EQ(Value(-7).toReal(), -7.0);
  EXPECT_DOUBLE_EQ(Value(0.25).toReal(), 0.25);
}

TEST(ValueConversions, IntToRealRefusesLossOfPrecision) {
  constexpr std::int64_t kTwoTo53 = std::int64_t{1} << 53;
  EXPECT_DOUBLE_EQ(Value(kTwoTo53).toReal(), 9007199254740992.0);
  EXPECT_DOUBLE_EQ(Value(-kTwoTo53).toReal(), -9007199254740992.0);
  EXPECT_DOUBLE_EQ(Value(std::int64_t{1} << 62).toReal(), 4611686018427387904.0);
  EXPECT_DOUBLE_EQ(Value(INT64_MIN).toReal(), -9223372036854775808.0);
  try {
    static_cast<void>(Value(kTwoTo53 + 1).toReal());
    ADD_FAILURE() << "2^53 + 1 has no double";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("loss of precision"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("9007199254740993"), std::string::npos);
  }
  EXPECT_THROW(static_cast<void>(Value(INT64_MAX).toReal()), std::runtime_error);
  EXPECT_THROW(static_cast<void>(Value(-kTwoTo53 - 1).toReal()), std::runtime_error);
  EXPECT_TRUE(isExactAsReal(kTwoTo53 + 2));
  EXPECT_FALSE(isExactAsReal(kTwoTo53 + 3));
}

TEST(ValueConversions, NumericStringsConvertToNumbers) {
  EXPECT_EQ(Value("42").toInt(), 42);
  EXPECT_DOUBLE_EQ(Value("2.5").toReal(), 2.5);
  EXPECT_THROW((void)Value("abc").toReal(), std::runtime_error);
  EXPECT_THROW((void)Value("").toReal(), std::runtime_error);
}

TEST(ValueConversions, RealToStringUsesPercentF) {
  EXPECT_EQ(Value(2.5).toString(), "2.500000");
  EXPECT_EQ(Value(3.0).toString(), "3.000000");
  EXPECT_EQ(Value(-0.5).toString(), "-0.500000");
}

TEST(ValueConversions, IntAndStringToString) {
  EXPECT_EQ(Value(42).toString(), "42");
  EXPECT_EQ(Value(-7).toString(), "-7");
  EXPECT_EQ(Value("hello world").toString(), "hello world");
}

TEST(ValueConversions, EmptyValueIsNotANumber) {
  EXPECT_THROW((void)Value().toInt(), std::runtime_error);
  EXPECT_THROW((void)Value().toReal(), std::runtime_error);
  EXPECT_THROW((void)Value().toBool(), std::runtime_error);
}

TEST(ValueConversions, BoolFromStrings) {
  for (const char* text : {"true", "True", "TRUE", "1"})
    EXPECT_TRUE(Value(text).toBool()) << text;
  for (const char* text : {"false", "False", "FALSE", "0"}) {
    EXPECT_FALSE(Value(text).toBool()) << text;
  }
  EXPECT_THROW((void)Value("yes").toBool(), std::runtime_error);
  EXPECT_THROW((void)Value("").toBool(), std::runtime_error);
}

// BehaviorTree.CPP's number-to-bool rules: integers must be 0 or 1, a non-negative real
// truncates (0.5 is true), a negative number is rejected.
TEST(ValueConversions, BoolFromNumbersFollowsTheCastingRules) {
  EXPECT_TRUE(Value(1).toBool());
  EXPECT_FALSE(Value(0).toBool());
  EXPECT_TRUE(Value(0.5).toBool());
  EXPECT_FALSE(Value(0.0).toBool());
  EXPECT_THROW((void)Value(2).toBool(), std::runtime_error);
  EXPECT_THROW((void)Value(-1).toBool(), std::runtime_error);
  EXPECT_THROW((void)Value(-1.0).toBool(), std::runtime_error);
}

// ---- parseNumber -------------------------------------------------------------------------

TEST(ParseNumber, DecimalIntegerStaysInteger) {
  const Value v = parseNumber("42");
  ASSERT_EQ(v.kind(), Value::Kind::kInt);
  EXPECT_EQ(v.asIntUnchecked(), 42);
  const Value negative = parseNumber("-17");
  ASSERT_EQ(negative.kind(), Value::Kind::kInt);
  EXPECT_EQ(negative.asIntUnchecked(), -17);
}

TEST(ParseNumber, HexIsAnInteger) {
  const Value v = parseNumber("0x10");
  ASSERT_EQ(v.kind(), Value::Kind::kInt);
  EXPECT_EQ(v.asIntUnchecked(), 16);
  const Value upper = parseNumber("0XfF");
  ASSERT_EQ(upper.kind(), Value::Kind::kInt);
  EXPECT_EQ(upper.asIntUnchecked(), 255);
}

TEST(ParseNumber, ExponentMakesAReal) {
  const Value v = parseNumber("1e3");
  ASSERT_EQ(v.kind(), Value::Kind::kReal);
  EXPECT_DOUBLE_EQ(v.asRealUnchecked(), 1000.0);
  const Value negative_exponent = parseNumber("25e-1");
  ASSERT_EQ(negative_exponent.kind(), Value::Kind::kReal);
  EXPECT_DOUBLE_EQ(negative_exponent.asRealUnchecked(), 2.5);
}

TEST(ParseNumber, DecimalPointMakesAReal) {
  const Value v = parseNumber("2.5");
  ASSERT_EQ(v.kind(), Value::Kind::kReal);
  EXPECT_DOUBLE_EQ(v.asRealUnchecked(), 2.5);
  // A point with an integral value is still a real.
  const Value whole = parseNumber("3.0");
  ASSERT_EQ(whole.kind(), Value::Kind::kReal);
  EXPECT_DOUBLE_EQ(whole.asRealUnchecked(), 3.0);
}

// Port and Switch text is converted the way strtod/from_chars do (convertFromString<double>),
// which accept a trailing point: "2." is the real 2.0. (Only the script tokenizer rejects "65.".)
TEST(ParseNumber, TrailingPointIsAReal) {
  const Value v = parseNumber("2.");
  ASSERT_EQ(v.kind(), Value::Kind::kReal);
  EXPECT_DOUBLE_EQ(v.asRealUnchecked(), 2.0);
}

TEST(ParseNumber, NonNumbersGiveAnEmptyValue) {
  EXPECT_TRUE(parseNumber("abc").empty());
  EXPECT_TRUE(parseNumber("").empty());
  // The whole text must be a number.
  EXPECT_TRUE(parseNumber("12abc").empty());
  EXPECT_TRUE(parseNumber("1.5x").empty());
  EXPECT_TRUE(parseNumber("0x").empty());
  EXPECT_TRUE(parseNumber("0x1g").empty());
}

// ---- toValue / fromValue -----------------------------------------------------------------

TEST(ToValue, ScriptVisibleKinds) {
  EXPECT_EQ(toValue(42), Value(42));
  EXPECT_EQ(toValue(std::int64_t{1} << 40).asIntUnchecked(), std::int64_t{1} << 40);
  EXPECT_EQ(toValue(2.5), Value(2.5));
  EXPECT_EQ(toValue(true), Value(true));
  EXPECT_EQ(toValue(std::string("abc")), Value("abc"));
  EXPECT_EQ(toValue("lit").kind(), Value::Kind::kString);
  EXPECT_EQ(toValue(Value(9)), Value(9));
}

TEST(FromValue, Integers) {
  EXPECT_EQ(fromValue<int>(Value(42)), 42);
  EXPECT_EQ(fromValue<int>(Value(2.0)), 2);
  EXPECT_EQ(fromValue<int>(Value("17")), 17);
  EXPECT_EQ(fromValue<long>(Value("0x20")), 32);
  EXPECT_THROW(fromValue<int>(Value(2.5)), std::runtime_error);
  EXPECT_THROW(fromValue<int>(Value("seven")), std::runtime_error);
  EXPECT_THROW(fromValue<int>(Value()), std::runtime_error);
}

TEST(FromValue, IntegerRangeIsChecked) {
  EXPECT_THROW(fromValue<unsigned>(Value(-1)), std::runtime_error);
  EXPECT_THROW(fromValue<std::uint8_t>(Value(300)), std::runtime_error);
  EXPECT_EQ(fromValue<std::uint8_t>(Value(255)), 255);
  EXPECT_THROW(fromValue<int>(Value(std::int64_t{1} << 40)), std::runtime_error);
}

TEST(FromValue, Doubles) {
  EXPECT_DOUBLE_EQ(fromValue<double>(Value(2.5)), 2.5);
  EXPECT_DOUBLE_EQ(fromValue<double>(Value(3)), 3.0);
  EXPECT_DOUBLE_EQ(fromValue<double>(Value("1e-3")), 0.001);
  EXPECT_FLOAT_EQ(fromValue<float>(Value(0.25)), 0.25F);
  EXPECT_THROW(fromValue<double>(Value("x1")), std::runtime_error);
}

TEST(FromValue, Bools) {
  EXPECT_TRUE(fromValue<bool>(Value(true)));
  EXPECT_FALSE(fromValue<bool>(Value(false)));
  EXPECT_TRUE(fromValue<bool>(Value("true")));
  EXPECT_FALSE(fromValue<bool>(Value("0")));
  EXPECT_THROW(fromValue<bool>(Value("maybe")), std::runtime_error);
}

TEST(FromValue, Strings) {
  EXPECT_EQ(fromValue<std::string>(Value("abc")), "abc");
  EXPECT_EQ(fromValue<std::string>(Value(42)), "42");
  EXPECT_EQ(fromValue<std::string>(Value(2.5)), "2.500000");
}

TEST(FromValue, EnumsFromNumbersNamesAndDigits) {
  const EnumTable table{{"RED", 1}, {"GREEN", 2}, {"BLUE", 3}};
  EXPECT_EQ(toValue(Color::kGreen), Value(2));
  EXPECT_EQ(fromValue<Color>(Value(3)), Color::kBlue);
  EXPECT_EQ(fromValue<Color>(Value(1.0)), Color::kRed);
  EXPECT_EQ(fromValue<Color>(Value("GREEN"), &table), Color::kGreen);
  EXPECT_EQ(fromValue<Color>(Value("3"), &table), Color::kBlue);
  EXPECT_EQ(fromValue<Color>(Value("2")), Color::kGreen);
  EXPECT_THROW(fromValue<Color>(Value("PURPLE"), &table), std::runtime_error);
  // Without the table the name means nothing.
  EXPECT_THROW(fromValue<Color>(Value("GREEN")), std::runtime_error);
}

TEST(FromValue, NodeStatusAsText) {
  EXPECT_EQ(toValue(NodeStatus::kSuccess), Value("SUCCESS"));
  EXPECT_EQ(toValue(NodeStatus::kSkipped), Value("SKIPPED"));
  EXPECT_EQ(fromValue<NodeStatus>(Value("FAILURE")), NodeStatus::kFailure);
  EXPECT_EQ(fromValue<NodeStatus>(Value("RUNNING")), NodeStatus::kRunning);
  EXPECT_EQ(fromValue<NodeStatus>(toValue(NodeStatus::kIdle)), NodeStatus::kIdle);
  EXPECT_THROW(fromValue<NodeStatus>(Value("DONE")), std::exception);
  EXPECT_EQ(TypeTraits<NodeStatus>::parse("SKIPPED"), NodeStatus::kSkipped);
}

TEST(VectorValues, ParseFromSemicolonList) {
  const std::vector<double> parsed = TypeTraits<std::vector<double>>::parse("1;2;3");
  EXPECT_EQ(parsed, (std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_EQ(fromValue<std::vector<double>>(Value("1;2;3")), (std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_EQ(fromValue<std::vector<double>>(Value("0.5;-1e2")), (std::vector<double>{0.5, -100.0}));
  EXPECT_EQ(TypeTraits<std::vector<int>>::parse("4;5"), (std::vector<int>{4, 5}));
  EXPECT_THROW(TypeTraits<std::vector<int>>::parse("4;x"), std::exception);
}

TEST(VectorValues, EmptyTextAndTrailingSemicolon) {
  EXPECT_TRUE(TypeTraits<std::vector<double>>::parse("").empty());
  // A trailing ';' adds no element.
  EXPECT_EQ(TypeTraits<std::vector<int>>::parse("1;2;"), (std::vector<int>{1, 2}));
  // Empty parts in the middle are kept.
  EXPECT_EQ(TypeTraits<std::vector<std::string>>::parse("a;;b"),
            (std::vector<std::string>{"a", "", "b"}));
}

TEST(VectorValues, StoredOpaqueAndPrintedAsList) {
  const std::vector<double> numbers{1.0, 2.0, 3.0};
  const Value v = toValue(numbers);
  ASSERT_EQ(v.kind(), Value::Kind::kOpaque);
  const auto* stored = v.opaquePtr<std::vector<double>>();
  ASSERT_NE(stored, nullptr);
  if (stored != nullptr) {  // the branch keeps GCC's -Wnull-dereference quiet
    EXPECT_EQ(*stored, numbers);
  }
  EXPECT_EQ(v.opaquePtr<std::vector<int>>(), nullptr);
  EXPECT_EQ(fromValue<std::vector<double>>(v), numbers);
  EXPECT_EQ(toValue(std::vector<int>{1, 2, 3}).toString(), "1;2;3");
  EXPECT_EQ(toValue(std::vector<double>{1.5, 2.0}).toString(), "1.500000;2.000000");
  EXPECT_EQ(toValue(std::vector<std::string>{"a", "b"}).toString(), "a;b");
  EXPECT_EQ(TypeTraits<std::vector<double>>::name(), "std::vector<double>");
  // A number is not a vector.
  EXPECT_THROW(fromValue<std::vector<double>>(Value(5)), std::runtime_error);
}

// ---- a user type -------------------------------------------------------------------------

TEST(UserType, RoundTripThroughTypeTraits) {
  const Value v = toValue(Point2D{1.5, -2.0});
  ASSERT_EQ(v.kind(), Value::Kind::kOpaque);
  const Point2D* p = v.opaquePtr<Point2D>();
  ASSERT_NE(p, nullptr);
  EXPECT_DOUBLE_EQ(p->x, 1.5);
  EXPECT_DOUBLE_EQ(p->y, -2.0);
  EXPECT_EQ(v.toString(), "1.500000;-2.000000");
  const Point2D back = fromValue<Point2D>(v);
  EXPECT_DOUBLE_EQ(back.x, 1.5);
  EXPECT_DOUBLE_EQ(back.y, -2.0);
}

TEST(UserType, ParsedFromText) {
  const Point2D p = fromValue<Point2D>(Value("3;4.5"));
  EXPECT_DOUBLE_EQ(p.x, 3.0);
  EXPECT_DOUBLE_EQ(p.y, 4.5);
  EXPECT_THROW(fromValue<Point2D>(Value("3")), std::exception);
  EXPECT_THROW(fromValue<Point2D>(Value(3)), std::runtime_error);
}

TEST(UserType, PortTypeParsesLiterals) {
  const PortType type = PortType::of<Point2D>();
  EXPECT_EQ(type.name, "Point2D");
  EXPECT_FALSE(type.isAny());
  const Value v = type.parseLiteral("7;8");
  const Point2D* p = v.opaquePtr<Point2D>();
  ASSERT_NE(p, nullptr);
  EXPECT_DOUBLE_EQ(p->x, 7.0);
  EXPECT_DOUBLE_EQ(p->y, 8.0);
  EXPECT_THROW((void)type.parseLiteral("7"), std::exception);
}

TEST(UserType, TypeWithoutPrintHasNoTextForm) {
  const Value v = toValue(Opaque{5});
  ASSERT_EQ(v.kind(), Value::Kind::kOpaque);
  ASSERT_NE(v.opaquePtr<Opaque>(), nullptr);
  EXPECT_EQ(v.opaquePtr<Opaque>()->secret, 5);
  EXPECT_EQ(v.opaquePtr<Point2D>(), nullptr);
  EXPECT_THROW((void)v.toString(), std::runtime_error);
  EXPECT_EQ(fromValue<Opaque>(v).secret, 5);
  EXPECT_THROW(fromValue<Opaque>(Value("5")), std::runtime_error);
}

// A user-typed input port gets its XML literal through TypeTraits<T>::parse.
TEST(UserType, XmlLiteralReachesTheNode) {
  Factory factory;
  Point2D seen{};
  factory.registerSimpleAction("UsePoint",
                               [&seen](TreeNode& self) {
                                 seen = self.requireInput<Point2D>("where");
                                 return NodeStatus::kSuccess;
                               },
                               {InputPort<Point2D>("where")});
  factory.registerTreesFromText(R"(<root BTCPP_format="4">
  <BehaviorTree ID="Main"><UsePoint where="0.5;-4"/></BehaviorTree>
</root>)",
                                "point.xml");
  Tree tree = factory.createTree("Main");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
  EXPECT_DOUBLE_EQ(seen.x, 0.5);
  EXPECT_DOUBLE_EQ(seen.y, -4.0);
}

}  // namespace
}  // namespace tactex::bt
