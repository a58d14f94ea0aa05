// Evaluation of compiled scripts, with BehaviorTree.CPP 4's operator rules: arithmetic gives
// reals, && and || evaluate both sides, comparisons chain, and assignments keep the kind of
// the entry they write.
//
// Every node has a numeric path (Number) next to the general one (Value): operands that are
// numbers never become Values, which keeps conditions free of variant copies.
#include "tactex/executive/script.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <mutex>
#include <new>
#include <stdexcept>
#include <string>
#include <utility>

#include "script_ast.hpp"
#include "script_parser.hpp"
#include "tactex/executive/blackboard.hpp"
#include "tactex/executive/errors.hpp"

namespace tactex::bt {
namespace detail {
namespace {

// A runtime failure at a known place in the script; Script::run adds the script text.
class EvalError : public std::runtime_error {
 public:
  EvalError(int column, const std::string& message)
      : std::runtime_error(message), column_(column) {}
  [[nodiscard]] int column() const { return column_; }

 private:
  int column_;
};

// A run that went past one of its ScriptLimits.
class LimitError : public EvalError {
 public:
  using EvalError::EvalError;
};

// Failures are rare: cold and out of line, their message building stays off the hot path.
[[noreturn, gnu::cold, gnu::noinline]] void fail(int column, const std::string& message) {
  throw EvalError(column, message);
}

// Booleans from typed ports count as the numbers 1 and 0, as BehaviorTree.CPP stores them.
bool isNumeric(const Value& value) {
  const Value::Kind kind = value.kind();
  return kind == Value::Kind::kInt || kind == Value::Kind::kReal || kind == Value::Kind::kBool;
}

// Precondition: isNumeric(value).
inline Number numberOf(const Value& value) {
  switch (value.kind()) {
    case Value::Kind::kInt:
      return Number::fromInt(value.asIntUnchecked());
    case Value::Kind::kBool:
      return Number::fromBool(value.asBoolUnchecked());
    default:
      return Number::fromReal(value.asRealUnchecked());
  }
}

// The Value behind an operand that arrived either as a Number or as a Value.
const Value& asValue(bool is_number, const Number& number, Value& other) {
  if (is_number) other = number.toValue();
  return other;
}

bool canConcatenate(const Value& value) {
  return value.isString() || isNumeric(value);
}

// Text for '..' and string '+=': ints print as integers, reals as "%f", booleans as 1/0 (they
// are numbers in scripts).
std::string textOf(const Value& value) {
  if (value.kind() == Value::Kind::kBool) return value.asBoolUnchecked() ? "1" : "0";
  return value.toString();
}

std::string textOf(const Number& number) {
  return textOf(number.toValue());
}

// The text of left followed by that of right ('..', '+' of strings, string '+='), counted
// against the run's limits before it is built, so a runaway script never allocates it.
std::string joinText(EvalContext& context, int column, const Value& left, const Value& right) {
  const std::string left_number = left.isString() ? std::string() : textOf(left);
  const std::string right_number = right.isString() ? std::string() : textOf(right);
  const std::string& left_text = left.isString() ? left.asStringUnchecked() : left_number;
  const std::string& right_text = right.isString() ? right.asStringUnchecked() : right_number;
  context.build(column, left_text.size() + right_text.size());
  std::string joined;
  joined.reserve(left_text.size() + right_text.size());
  joined += left_text;
  joined += right_text;
  return joined;
}

[[noreturn]] void failNotPermitted(int column, const char* symbol, const Value& left,
                                   const Value& right) {
  fail(column, std::string("operation not permitted: ") + left.typeName() + " " + symbol + " " +
                   right.typeName());
}

void requireInitialized(int column, const char* symbol, const Value& left, const Value& right) {
  if (left.empty()) {
    fail(column, std::string("the left operand of ") + symbol + " is not initialized");
  }
  if (right.empty()) {
    fail(column, std::string("the right operand of ") + symbol + " is not initialized");
  }
}

[[noreturn, gnu::cold, gnu::noinline]] void failInexact(int column, const char* what,
                                                        std::int64_t integer) {
  fail(column, std::string("loss of precision: ") + what + " " + std::to_string(integer) +
                   " is not exact as a real (integers beyond 2^53), and arithmetic works in reals");
}

// The real a numeric operand stands for. An integer that a double cannot hold exactly is
// refused, as BehaviorTree.CPP refuses it, rather than silently rounded.
inline double realOf(int column, const Number& number) {
  if (number.kind == Value::Kind::kInt && !isExactAsReal(number.integer)) {
    failInexact(column, "the integer", number.integer);
  }
  return number.real;
}

// An integer result (bit operators, enum constants) as the real that scripts compute with.
inline Number realFromInteger(int column, std::int64_t integer) {
  if (!isExactAsReal(integer)) failInexact(column, "the integer result", integer);
  return Number::fromReal(static_cast<double>(integer));
}

bool realFitsInt64(double real) {
  return real >= -9223372036854775808.0 && real < 9223372036854775808.0;  // false for NaN
}

[[noreturn, gnu::cold, gnu::noinline]] void failBitOperand(int column, const char* symbol,
                                                           const Number& number) {
  fail(column,
       std::string("operator ") + symbol + " needs integer operands, got " + textOf(number));
}

// & | ^ need whole numbers; a real like 3.0 is fine, 2.5 is not.
std::int64_t bitOperand(int column, const char* symbol, const Number& number) {
  if (number.kind != Value::Kind::kReal) return number.integer;
  if (!realFitsInt64(number.real) || std::trunc(number.real) != number.real) {
    failBitOperand(column, symbol, number);
  }
  return static_cast<std::int64_t>(number.real);
}

[[noreturn, gnu::cold, gnu::noinline]] void failLogicOperand(int column, const char* symbol,
                                                             const Number& number) {
  fail(column, std::string("operator ") + symbol +
                   " needs operands that are 0 or 1 (or non-negative reals), got " +
                   textOf(number));
}

// && and || accept what BehaviorTree.CPP can cast to bool: integers 0 and 1, reals >= 0.
bool logicOperand(int column, const char* symbol, const Number& number) {
  if (number.kind == Value::Kind::kReal) {
    if (!(number.real < 0.0)) return number.real != 0.0;
  } else if (number.integer == 0 || number.integer == 1) {
    return number.integer == 1;
  }
  failLogicOperand(column, symbol, number);
}

// The number a string stands for when it is compared with a number.
Number comparedNumber(int column, const std::string& text, const EnumTable* enums) {
  const Value number = numberFromText(text, enums);
  if (number.empty()) {
    fail(column, "cannot compare '" + text + "' with a number: it is not numeric");
  }
  return numberOf(number);
}

bool compareReals(CompareOp op, double left, double right) {
  switch (op) {
    // FLT_EPSILON, not DBL_EPSILON: BehaviorTree.CPP's tolerance, so 0.1 + 0.2 == 0.3.
    case CompareOp::kEqual:
      return std::abs(left - right) <= FLT_EPSILON;
    case CompareOp::kNotEqual:
      return std::abs(left - right) > FLT_EPSILON;
    case CompareOp::kLess:
      return left < right;
    case CompareOp::kLessEqual:
      return left <= right;
    case CompareOp::kGreater:
      return left > right;
    case CompareOp::kGreaterEqual:
      return left >= right;
  }
  return false;
}

template <typename T>
bool compareExactly(CompareOp op, const T& left, const T& right) {
  switch (op) {
    case CompareOp::kEqual:
      return left == right;
    case CompareOp::kNotEqual:
      return left != right;
    case CompareOp::kLess:
      return left < right;
    case CompareOp::kLessEqual:
      return left <= right;
    case CompareOp::kGreater:
      return left > right;
    case CompareOp::kGreaterEqual:
      return left >= right;
  }
  return false;
}

// Two integers compare exactly, so that large ones (nanosecond stamps, identifiers) need no
// conversion; for integers a double holds, that is the answer the tolerance gives too.
bool compareNumbers(int column, CompareOp op, const Number& left, const Number& right) {
  if (left.kind != Value::Kind::kReal && right.kind != Value::Kind::kReal) {
    return compareExactly(op, left.integer, right.integer);
  }
  return compareReals(op, realOf(column, left), realOf(column, right));
}

bool compareStrings(CompareOp op, const std::string& left, const std::string& right) {
  return compareExactly(op, left.compare(right), 0);
}

// The general comparison, for pairs that are not both numbers.
bool compareValues(int column, CompareOp op, const Value& left, const Value& right,
                   const EnumTable* enums) {
  requireInitialized(column, symbolOf(op), left, right);
  const bool left_numeric = isNumeric(left);
  const bool right_numeric = isNumeric(right);
  if (left_numeric && right_numeric) {
    return compareNumbers(column, op, numberOf(left), numberOf(right));
  }
  if (left.isString() && right.isString()) {
    return compareStrings(op, left.asStringUnchecked(), right.asStringUnchecked());
  }
  if (left.isString() && right_numeric) {
    return compareNumbers(column, op, comparedNumber(column, left.asStringUnchecked(), enums),
                          numberOf(right));
  }
  if (left_numeric && right.isString()) {
    return compareNumbers(column, op, numberOf(left),
                          comparedNumber(column, right.asStringUnchecked(), enums));
  }
  fail(column, std::string("cannot compare ") + left.typeName() + " " + symbolOf(op) + " " +
                   right.typeName());
}

bool isPresent(const Blackboard::Entry& entry) {
  std::lock_guard<std::mutex> lock(entry.mutex);
  return entry.present;
}

enum class ReadResult : std::uint8_t { kNumber, kOther, kAbsent };

// Reads the entry under its lock, numbers straight into number, anything else into other (a
// string's copy counted against the run's allocation limit). kAbsent when the entry was unset
// since it was cached.
ReadResult readEntry(EvalContext& context, int column, const Blackboard::Entry& entry,
                     Number& number, Value& other) {
  std::lock_guard<std::mutex> lock(entry.mutex);
  if (!entry.present) return ReadResult::kAbsent;
  const Value& value = entry.value;
  switch (value.kind()) {
    case Value::Kind::kInt:
      number = Number::fromInt(value.asIntUnchecked());
      return ReadResult::kNumber;
    case Value::Kind::kReal:
      number = Number::fromReal(value.asRealUnchecked());
      return ReadResult::kNumber;
    case Value::Kind::kBool:
      number = Number::fromBool(value.asBoolUnchecked());
      return ReadResult::kNumber;
    case Value::Kind::kString:
      context.allocate(column, value.asStringUnchecked().size());
      other = value;
      return ReadResult::kOther;
    default:
      other = value;
      return ReadResult::kOther;
  }
}

// A copy of the entry's value, counted like readEntry's.
Value readValue(EvalContext& context, int column, const Blackboard::Entry& entry) {
  std::lock_guard<std::mutex> lock(entry.mutex);
  if (entry.value.isString()) context.allocate(column, entry.value.asStringUnchecked().size());
  return entry.value;
}

int tallest(const std::vector<const Expr*>& nodes) {
  int height = 0;
  for (const Expr* node : nodes)
    height = std::max(height, node->height());
  return height;
}

}  // namespace

void failStepLimit(int column, const ScriptLimits& limits) {
  throw LimitError(column, "script limit reached: more than max_steps = " +
                               std::to_string(limits.max_steps) + " evaluation steps");
}

void failAllocationLimit(int column, std::size_t bytes, const ScriptLimits& limits) {
  throw LimitError(column, "script limit reached: a string of " + std::to_string(bytes) +
                               " bytes would take the run past max_allocated_bytes = " +
                               std::to_string(limits.max_allocated_bytes));
}

void failLengthLimit(int column, std::size_t length, const ScriptLimits& limits) {
  throw LimitError(column, "script limit reached: a string of " + std::to_string(length) +
                               " bytes would exceed max_string_length = " +
                               std::to_string(limits.max_string_length));
}

const char* symbolOf(UnaryOp op) {
  switch (op) {
    case UnaryOp::kNegate:
      return "-";
    case UnaryOp::kNot:
      return "!";
    case UnaryOp::kComplement:
      return "~";
  }
  return "?";
}

const char* symbolOf(BinaryOp op) {
  switch (op) {
    case BinaryOp::kAdd:
      return "+";
    case BinaryOp::kSubtract:
      return "-";
    case BinaryOp::kMultiply:
      return "*";
    case BinaryOp::kDivide:
      return "/";
    case BinaryOp::kConcat:
      return "..";
    case BinaryOp::kBitAnd:
      return "&";
    case BinaryOp::kBitOr:
      return "|";
    case BinaryOp::kBitXor:
      return "^";
    case BinaryOp::kLogicAnd:
      return "&&";
    case BinaryOp::kLogicOr:
      return "||";
  }
  return "?";
}

const char* symbolOf(CompareOp op) {
  switch (op) {
    case CompareOp::kEqual:
      return "==";
    case CompareOp::kNotEqual:
      return "!=";
    case CompareOp::kLess:
      return "<";
    case CompareOp::kLessEqual:
      return "<=";
    case CompareOp::kGreater:
      return ">";
    case CompareOp::kGreaterEqual:
      return ">=";
  }
  return "?";
}

const char* symbolOf(AssignOp op) {
  switch (op) {
    case AssignOp::kCreate:
      return ":=";
    case AssignOp::kAssign:
      return "=";
    case AssignOp::kAdd:
      return "+=";
    case AssignOp::kSubtract:
      return "-=";
    case AssignOp::kMultiply:
      return "*=";
    case AssignOp::kDivide:
      return "/=";
  }
  return "?";
}

// ---- Variable ----------------------------------------------------------------------------

void Variable::lookUpEnum(const EnumTable& enums) {
  const auto it = enums.find(name_);
  is_enum_ = it != enums.end();
  enum_value_ = is_enum_ ? it->second : 0;
  enums_ = &enums;
  enums_size_ = enums.size();
}

Blackboard::Entry* Variable::find(Blackboard& board) {
  if (board_ == &board && entry_ != nullptr && isPresent(*entry_)) return entry_;
  board_ = &board;
  entry_ = board.find(name_);
  return entry_;
}

Blackboard::Entry& Variable::ensure(Blackboard& board) {
  if (Blackboard::Entry* existing = find(board)) return *existing;
  entry_ = &board.ensure(name_);
  return *entry_;
}

// ---- Literals and names ------------------------------------------------------------------

LiteralExpr::LiteralExpr(int column, Value value) : Expr(column, 1), value_(std::move(value)) {
  is_number_ = isNumeric(value_);
  if (is_number_) number_ = numberOf(value_);
}

bool LiteralExpr::evaluateNode(EvalContext& context, Number& number, Value& other) const {
  if (is_number_) {
    number = number_;
    return true;
  }
  if (value_.isString()) context.allocate(column(), value_.asStringUnchecked().size());
  other = value_;
  return false;
}

bool NameExpr::evaluateNode(EvalContext& context, Number& number, Value& other) const {
  // Enum names win over blackboard entries, as in BehaviorTree.CPP.
  if (const std::int64_t* constant = variable_->enumValue(context.enums)) {
    number = realFromInteger(column(), *constant);
    return true;
  }
  if (const Blackboard::Entry* entry = variable_->cached(context.board)) {
    const ReadResult result = readEntry(context, column(), *entry, number, other);
    if (result != ReadResult::kAbsent) return result == ReadResult::kNumber;
  }
  const Blackboard::Entry* entry = variable_->find(context.board);
  if (entry == nullptr) failUndefined();
  const ReadResult result = readEntry(context, column(), *entry, number, other);
  if (result == ReadResult::kAbsent) other = Value();  // unset meanwhile: reads as empty
  return result == ReadResult::kNumber;
}

void NameExpr::failUndefined() const {
  fail(column(), "variable '" + variable_->name() + "' is not defined");
}

// ---- Operators ---------------------------------------------------------------------------

bool UnaryExpr::evaluateNode(EvalContext& context, Number& number, Value& /*other*/) const {
  if (operand_->evaluate(context, number, operand_other_)) {
    number = apply(number);
    return true;
  }
  if (isNumeric(operand_other_)) {
    number = apply(numberOf(operand_other_));
    return true;
  }
  const char* symbol = symbolOf(op_);
  const Value operand = std::exchange(operand_other_, Value());
  if (operand.empty()) {
    fail(column(), std::string("the operand of ") + symbol + " is not initialized");
  }
  fail(column(), std::string("operator ") + symbol + " cannot be applied to " + operand.typeName());
}

Number UnaryExpr::apply(const Number& operand) const {
  switch (op_) {
    case UnaryOp::kNegate:
      return Number::fromReal(-realOf(column(), operand));
    case UnaryOp::kNot:
      return Number::truth(operand.real == 0.0);
    case UnaryOp::kComplement:
      if (operand.kind != Value::Kind::kReal) return realFromInteger(column(), ~operand.integer);
      if (!realFitsInt64(operand.real)) {
        fail(column(), "number " + textOf(operand) + " is out of range for ~");
      }
      // The fraction is truncated first, like BehaviorTree.CPP: ~2.5 is ~2.
      return realFromInteger(column(), ~static_cast<std::int64_t>(operand.real));
  }
  return operand;
}

bool BinaryExpr::evaluateNode(EvalContext& context, Number& number, Value& other) const {
  // Both sides first, always: && and || do not short-circuit in BehaviorTree.CPP.
  Number left;
  Number right;
  const bool left_is_number = left_->evaluate(context, left, left_other_);
  const bool right_is_number = right_->evaluate(context, right, right_other_);
  if (left_is_number && right_is_number && op_ != BinaryOp::kConcat) {
    number = applyToNumbers(left, right);
    return true;
  }
  // Taken out of the members, which then hold nothing (no strings, no user data) between runs.
  Value left_value = std::exchange(left_other_, Value());
  Value right_value = std::exchange(right_other_, Value());
  other = applyToValues(context, asValue(left_is_number, left, left_value),
                        asValue(right_is_number, right, right_value));
  return false;
}

Number BinaryExpr::applyToNumbers(const Number& left, const Number& right) const {
  switch (op_) {
    case BinaryOp::kAdd:
      return Number::fromReal(realOf(column(), left) + realOf(column(), right));
    case BinaryOp::kSubtract:
      return Number::fromReal(realOf(column(), left) - realOf(column(), right));
    case BinaryOp::kMultiply:
      return Number::fromReal(realOf(column(), left) * realOf(column(), right));
    case BinaryOp::kDivide:  // 1/0 is inf, no error
      return Number::fromReal(realOf(column(), left) / realOf(column(), right));
    case BinaryOp::kBitAnd:
      return realFromInteger(column(),
                             bitOperand(column(), "&", left) & bitOperand(column(), "&", right));
    case BinaryOp::kBitOr:
      return realFromInteger(column(),
                             bitOperand(column(), "|", left) | bitOperand(column(), "|", right));
    case BinaryOp::kBitXor:
      return realFromInteger(column(),
                             bitOperand(column(), "^", left) ^ bitOperand(column(), "^", right));
    case BinaryOp::kLogicAnd: {
      const bool a = logicOperand(column(), "&&", left);
      const bool b = logicOperand(column(), "&&", right);
      return Number::truth(a && b);
    }
    case BinaryOp::kLogicOr: {
      const bool a = logicOperand(column(), "||", left);
      const bool b = logicOperand(column(), "||", right);
      return Number::truth(a || b);
    }
    case BinaryOp::kConcat:
      break;  // two numbers do not concatenate
  }
  failNotPermitted(column(), symbolOf(op_), left.toValue(), right.toValue());
}

Value BinaryExpr::applyToValues(EvalContext& context, const Value& left, const Value& right) const {
  const char* symbol = symbolOf(op_);
  requireInitialized(column(), symbol, left, right);
  if (isNumeric(left) && isNumeric(right) && op_ != BinaryOp::kConcat) {
    return applyToNumbers(numberOf(left), numberOf(right)).toValue();
  }
  if (op_ == BinaryOp::kAdd && left.isString() && right.isString()) {
    return Value(joinText(context, column(), left, right));
  }
  if (op_ == BinaryOp::kConcat && (left.isString() || right.isString()) && canConcatenate(left) &&
      canConcatenate(right)) {
    return Value(joinText(context, column(), left, right));
  }
  failNotPermitted(column(), symbol, left, right);
}

ComparisonExpr::ComparisonExpr(int column, std::vector<const Expr*> operands,
                               std::vector<CompareOp> ops, std::vector<int> op_columns)
    : Expr(column, tallest(operands) + 1),
      operands_(std::move(operands)),
      ops_(std::move(ops)),
      op_columns_(std::move(op_columns)) {}

bool ComparisonExpr::evaluateNode(EvalContext& context, Number& number, Value& /*other*/) const {
  number = Number::truth(holds(context));
  return true;
}

bool ComparisonExpr::holds(EvalContext& context) const {
  Number left;
  Number right;
  bool left_is_number = operands_.front()->evaluate(context, left, left_other_);
  for (std::size_t i = 0; i < ops_.size(); ++i) {
    const bool right_is_number = operands_[i + 1]->evaluate(context, right, right_other_);
    // The first false pair decides; later operands are not evaluated.
    if (left_is_number && right_is_number) {
      if (!compareNumbers(op_columns_[i], ops_[i], left, right)) return false;
      left = right;
      continue;
    }
    Value left_value = std::exchange(left_other_, Value());
    Value right_value = std::exchange(right_other_, Value());
    if (!compareValues(op_columns_[i], ops_[i], asValue(left_is_number, left, left_value),
                       asValue(right_is_number, right, right_value), context.enums)) {
      return false;
    }
    left_is_number = right_is_number;
    left = right;
    if (!right_is_number) left_other_ = std::move(right_value);
  }
  left_other_ = Value();
  return true;
}

bool TernaryExpr::evaluateNode(EvalContext& context, Number& number, Value& other) const {
  // Only the chosen branch runs.
  return (conditionHolds(context) ? if_true_ : if_false_)->evaluate(context, number, other);
}

bool TernaryExpr::conditionHolds(EvalContext& context) const {
  Number number;
  if (condition_->evaluate(context, number, condition_other_)) return number.real != 0.0;
  const Value condition = std::exchange(condition_other_, Value());
  if (isNumeric(condition)) return numberOf(condition).real != 0.0;
  if (condition.isString()) {
    // BehaviorTree.CPP reads a string condition as a number: '5' is true, 'abc' an error.
    const Value parsed = parseNumber(condition.asStringUnchecked());
    if (parsed.empty()) {
      fail(column(), "the condition of ?: is the string '" + condition.asStringUnchecked() +
                         "', which is not a number");
    }
    return numberOf(parsed).real != 0.0;
  }
  if (condition.empty()) fail(column(), "the condition of ?: is not initialized");
  fail(column(), "the condition of ?: cannot be " + condition.typeName());
}

// ---- Assignment --------------------------------------------------------------------------

bool AssignExpr::evaluateNode(EvalContext& context, Number& /*number*/, Value& other) const {
  // The entry first, then the value: 'x := x' on a new x sees an empty x, as upstream does.
  Blackboard::Entry& entry = targetEntry(context);
  Value operand = value_->value(context);
  if (operand.empty()) {
    fail(column(), std::string("the right operand of ") + symbolOf(op_) + " is not initialized");
  }
  if (op_ == AssignOp::kCreate || op_ == AssignOp::kAssign) {
    store(context, entry, std::move(operand));
  } else {
    store(context, entry, combine(context, entry, operand));
  }
  other = readValue(context, column(), entry);  // the value as stored, after any conversion
  return false;
}

Blackboard::Entry& AssignExpr::targetEntry(EvalContext& context) const {
  if (op_ == AssignOp::kCreate) return target_->ensure(context.board);
  Blackboard::Entry* entry = target_->find(context.board);
  if (entry == nullptr) {
    fail(column(), std::string("cannot apply '") + symbolOf(op_) + "' to '" + target_->name() +
                       "': there is no such entry (use ':=' to create it)");
  }
  return *entry;
}

// The new value of a compound assignment, before it is stored with the entry's kind.
Value AssignExpr::combine(EvalContext& context, const Blackboard::Entry& entry,
                          const Value& operand) const {
  const char* symbol = symbolOf(op_);
  const Value current = readValue(context, column(), entry);
  if (current.empty()) {
    fail(column(), std::string("the left operand of ") + symbol + " is not initialized");
  }
  if (isNumeric(operand)) {
    if (!isNumeric(current)) {
      fail(column(), std::string("operator ") + symbol + " needs a number in '" + target_->name() +
                         "', which holds " + current.typeName());
    }
    const double a = realOf(column(), numberOf(current));
    const double b = realOf(column(), numberOf(operand));
    switch (op_) {
      case AssignOp::kAdd:
        return Value(a + b);
      case AssignOp::kSubtract:
        return Value(a - b);
      case AssignOp::kMultiply:
        return Value(a * b);
      default:
        return Value(a / b);
    }
  }
  if (operand.isString() && op_ == AssignOp::kAdd && canConcatenate(current)) {
    return Value(joinText(context, column(), current, operand));
  }
  failNotPermitted(column(), symbol, current, operand);
}

void AssignExpr::store(EvalContext& context, Blackboard::Entry& entry, Value value) const {
  try {
    Blackboard::write(entry, std::move(value), context.enums);
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& error) {
    fail(column(), "cannot assign to '" + target_->name() + "': " + error.what());
  }
}

// ---- ScriptProgram -----------------------------------------------------------------------

Variable* ScriptProgram::variable(std::string_view name) {
  const auto found = variables_by_name_.find(name);
  if (found != variables_by_name_.end()) return found->second;
  Variable* variable = variables_.emplace_back(std::make_unique<Variable>(std::string(name))).get();
  variables_by_name_.emplace(variable->name(), variable);
  return variable;
}

Value ScriptProgram::run(Blackboard& board, const EnumTable* enums,
                         const ScriptLimits& limits) const {
  EvalContext context{board, enums, limits};
  Number discarded_number;
  for (std::size_t i = 0; i + 1 < statements_.size(); ++i) {
    statements_[i]->evaluate(context, discarded_number, discarded_);
  }
  discarded_ = Value();
  return statements_.back()->value(context);  // the parser never leaves a program empty
}

}  // namespace detail

// ---- Script ------------------------------------------------------------------------------

Script Script::compile(std::string_view code) {
  Script script;
  script.program_ = detail::parseScript(code);
  return script;
}

Value Script::run(Blackboard& blackboard, const EnumTable* enums,
                  const ScriptLimits& limits) const {
  if (program_ == nullptr) return {};
  try {
    return program_->run(blackboard, enums, limits);
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const detail::LimitError& error) {
    throw ScriptLimitError("script '" + program_->source() + "': column " +
                           std::to_string(error.column()) + ": " + error.what());
  } catch (const detail::EvalError& error) {
    throw RuntimeError("script '" + program_->source() + "': column " +
                       std::to_string(error.column()) + ": " + error.what());
  } catch (const std::exception& error) {
    throw RuntimeError("script '" + program_->source() + "': " + error.what());
  }
}

bool Script::truthy(const Value& result) {
  switch (result.kind()) {
    case Value::Kind::kBool:
      return result.asBoolUnchecked();
    case Value::Kind::kInt: {
      const std::int64_t integer = result.asIntUnchecked();
      if (integer != 0 && integer != 1) {
        throw RuntimeError("script result " + std::to_string(integer) +
                           " is not a condition: an integer result must be 0 or 1");
      }
      return integer == 1;
    }
    case Value::Kind::kReal: {
      const double real = result.asRealUnchecked();
      if (real < 0.0) {
        throw RuntimeError("script result " + result.toString() +
                           " is not a condition: a real result must not be negative");
      }
      return real != 0.0;
    }
    default:
      throw RuntimeError("script result of type " + result.typeName() +
                         " is not a condition: it must be a number");
  }
}

const std::string& Script::source() const {
  static const std::string kNoSource;
  return program_ == nullptr ? kNoSource : program_->source();
}

}  // namespace tactex::bt
