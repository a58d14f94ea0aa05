// The compiled form of a script: a tree of expression nodes owned by a ScriptProgram. Private
// to the executive; script_parser.cpp builds it and script.cpp evaluates it.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "tactex/executive/blackboard.hpp"
#include "tactex/executive/convert.hpp"
#include "tactex/executive/script.hpp"
#include "tactex/executive/value.hpp"

namespace tactex::bt::detail {

enum class UnaryOp : std::uint8_t { kNegate, kNot, kComplement };
enum class BinaryOp : std::uint8_t {
  kAdd,
  kSubtract,
  kMultiply,
  kDivide,
  kConcat,
  kBitAnd,
  kBitOr,
  kBitXor,
  kLogicAnd,
  kLogicOr,
};
enum class CompareOp : std::uint8_t {
  kEqual,
  kNotEqual,
  kLess,
  kLessEqual,
  kGreater,
  kGreaterEqual
};
enum class AssignOp : std::uint8_t { kCreate, kAssign, kAdd, kSubtract, kMultiply, kDivide };

const char* symbolOf(UnaryOp op);
const char* symbolOf(BinaryOp op);
const char* symbolOf(CompareOp op);
const char* symbolOf(AssignOp op);

// The errors Script::run reports as ScriptLimitError; out of line, off the hot path.
[[noreturn]] void failStepLimit(int column, const ScriptLimits& limits);
[[noreturn]] void failAllocationLimit(int column, std::size_t bytes, const ScriptLimits& limits);
[[noreturn]] void failLengthLimit(int column, std::size_t length, const ScriptLimits& limits);

// One run of a program: where it reads and writes, and what it has used of its limits.
struct EvalContext {
  Blackboard& board;
  const EnumTable* enums;
  const ScriptLimits& limits;
  std::uint64_t steps = 0;
  std::size_t allocated_bytes = 0;  // never above limits.max_allocated_bytes

  void countStep(int column) {
    if (++steps > limits.max_steps) failStepLimit(column, limits);
  }
  // Accounts for a string of this many bytes before it is created or copied.
  void allocate(int column, std::size_t bytes) {
    if (bytes > limits.max_allocated_bytes - allocated_bytes) {
      failAllocationLimit(column, bytes, limits);
    }
    allocated_bytes += bytes;
  }
  // Accounts for a string the script builds (concatenation), checked before it exists.
  void build(int column, std::size_t length) {
    if (length > limits.max_string_length) failLengthLimit(column, length, limits);
    allocate(column, length);
  }
};

// A name used by the script. Every mention of the same name shares one Variable, so the
// blackboard lookup (hashing, remapping, the walk to the root for '@') happens once per
// blackboard instead of once per evaluation.
class Variable {
 public:
  explicit Variable(std::string name) : name_(std::move(name)) {}

  [[nodiscard]] const std::string& name() const { return name_; }

  // The enum constant with this name, or nullptr. Enum tables are filled while the factory
  // registers types and are frozen afterwards, so the answer is kept per table (the size
  // guards against a table that still grows).
  const std::int64_t* enumValue(const EnumTable* enums) {
    if (enums == nullptr || enums->empty()) return nullptr;
    if (enums != enums_ || enums->size() != enums_size_) lookUpEnum(*enums);
    return is_enum_ ? &enum_value_ : nullptr;
  }

  // The entry cached for this blackboard, or nullptr when it must be looked up again. The
  // caller checks entry->present under the entry's lock.
  [[nodiscard]] Blackboard::Entry* cached(const Blackboard& board) const {
    return board_ == &board ? entry_ : nullptr;
  }
  // Looks the entry up (Blackboard::find) and caches the result; nullptr when it is missing.
  Blackboard::Entry* find(Blackboard& board);
  // Like find, but creates a missing entry (Blackboard::ensure), for ':='.
  Blackboard::Entry& ensure(Blackboard& board);

 private:
  void lookUpEnum(const EnumTable& enums);

  std::string name_;
  // The pointers stay valid because a blackboard never frees its entries. A script compiled
  // once and run on blackboards that were freed and reallocated at the same address is the
  // one case this does not survive; scripts belong to one tree, as its blackboards do.
  const Blackboard* board_ = nullptr;
  Blackboard::Entry* entry_ = nullptr;
  const EnumTable* enums_ = nullptr;
  std::size_t enums_size_ = 0;
  bool is_enum_ = false;
  std::int64_t enum_value_ = 0;
};

// A numeric result, passed between nodes without building a Value: conditions such as
// "x < 1000 && y > 1.0" then run without variant copies. Ints, reals and booleans stay
// apart because the operators treat them differently (&& accepts the int 1 but not 2).
struct Number {
  Value::Kind kind = Value::Kind::kReal;  // kInt, kReal or kBool
  std::int64_t integer = 0;               // kInt; kBool as 0 or 1
  double real = 0.0;                      // every kind, as a double

  static Number fromReal(double value) { return {Value::Kind::kReal, 0, value}; }
  static Number fromInt(std::int64_t value) {
    return {Value::Kind::kInt, value, static_cast<double>(value)};
  }
  static Number fromBool(bool value) {
    return {Value::Kind::kBool, value ? 1 : 0, value ? 1.0 : 0.0};
  }
  static Number truth(bool value) { return fromReal(value ? 1.0 : 0.0); }  // 1.0 / 0.0

  [[nodiscard]] Value toValue() const {
    if (kind == Value::Kind::kInt) return Value(integer);
    if (kind == Value::Kind::kBool) return Value(integer != 0);
    return Value(real);
  }
};

class Expr {
 public:
  Expr(int column, int height) : column_(column), height_(height) {}
  Expr(const Expr&) = delete;
  Expr& operator=(const Expr&) = delete;
  virtual ~Expr() = default;

  // Evaluates the node once, a step against ScriptLimits::max_steps. Returns true with the
  // result in number, or false with it in other (which may be any value, a number included,
  // when the node has no numeric path).
  bool evaluate(EvalContext& context, Number& number, Value& other) const {
    context.countStep(column_);
    return evaluateNode(context, number, other);
  }
  // The result as a Value.
  Value value(EvalContext& context) const {
    Number number;
    Value other;
    return evaluate(context, number, other) ? number.toValue() : other;
  }

  // Where runtime errors about this node point: the operator (or the literal/name itself).
  [[nodiscard]] int column() const { return column_; }
  // Levels of nodes below and including this one; the parser bounds it because evaluation
  // recurses once per level.
  [[nodiscard]] int height() const { return height_; }

 private:
  virtual bool evaluateNode(EvalContext& context, Number& number, Value& other) const = 0;

  int column_;
  int height_;
};

class LiteralExpr final : public Expr {
 public:
  LiteralExpr(int column, Value value);

 private:
  bool evaluateNode(EvalContext& context, Number& number, Value& other) const override;

  Value value_;
  bool is_number_ = false;
  Number number_;
};

class NameExpr final : public Expr {
 public:
  NameExpr(int column, Variable* variable) : Expr(column, 1), variable_(variable) {}
  [[nodiscard]] Variable* variable() const { return variable_; }

 private:
  bool evaluateNode(EvalContext& context, Number& number, Value& other) const override;
  [[noreturn]] void failUndefined() const;

  Variable* variable_;
};

class UnaryExpr final : public Expr {
 public:
  UnaryExpr(int column, UnaryOp op, const Expr* operand)
      : Expr(column, operand->height() + 1), op_(op), operand_(operand) {}

 private:
  bool evaluateNode(EvalContext& context, Number& number, Value& other) const override;
  Number apply(const Number& operand) const;

  UnaryOp op_;
  const Expr* operand_;
  mutable Value operand_other_;  // see BinaryExpr
};

class BinaryExpr final : public Expr {
 public:
  BinaryExpr(int column, BinaryOp op, const Expr* left, const Expr* right)
      : Expr(column, std::max(left->height(), right->height()) + 1),
        op_(op),
        left_(left),
        right_(right) {}

 private:
  bool evaluateNode(EvalContext& context, Number& number, Value& other) const override;
  Number applyToNumbers(const Number& left, const Number& right) const;
  Value applyToValues(EvalContext& context, const Value& left, const Value& right) const;

  BinaryOp op_;
  const Expr* left_;
  const Expr* right_;
  // Where operands that are not numbers land. Members rather than locals so that the numeric
  // path never constructs or destroys a Value; safe because a program runs on one thread at a
  // time and a node is never re-entered while it evaluates.
  mutable Value left_other_;
  mutable Value right_other_;
};

// a < b <= c: operands.size() == ops.size() + 1; true when every adjacent pair holds.
class ComparisonExpr final : public Expr {
 public:
  ComparisonExpr(int column, std::vector<const Expr*> operands, std::vector<CompareOp> ops,
                 std::vector<int> op_columns);

 private:
  bool evaluateNode(EvalContext& context, Number& number, Value& other) const override;
  bool holds(EvalContext& context) const;

  std::vector<const Expr*> operands_;
  std::vector<CompareOp> ops_;
  std::vector<int> op_columns_;
  mutable Value left_other_;  // see BinaryExpr
  mutable Value right_other_;
};

class TernaryExpr final : public Expr {
 public:
  TernaryExpr(int column, const Expr* condition, const Expr* if_true, const Expr* if_false)
      : Expr(column, std::max({condition->height(), if_true->height(), if_false->height()}) + 1),
        condition_(condition),
        if_true_(if_true),
        if_false_(if_false) {}

 private:
  bool evaluateNode(EvalContext& context, Number& number, Value& other) const override;
  bool conditionHolds(EvalContext& context) const;

  const Expr* condition_;
  const Expr* if_true_;
  const Expr* if_false_;
  mutable Value condition_other_;  // see BinaryExpr
};

class AssignExpr final : public Expr {
 public:
  AssignExpr(int column, AssignOp op, Variable* target, const Expr* value)
      : Expr(column, value->height() + 1), op_(op), target_(target), value_(value) {}

 private:
  bool evaluateNode(EvalContext& context, Number& number, Value& other) const override;
  Blackboard::Entry& targetEntry(EvalContext& context) const;
  Value combine(EvalContext& context, const Blackboard::Entry& entry, const Value& operand) const;
  void store(EvalContext& context, Blackboard::Entry& entry, Value value) const;

  AssignOp op_;
  Variable* target_;
  const Expr* value_;
};

// A compiled script. Nodes refer to each other by plain pointers and are owned here, in flat
// lists, so destroying a long script never recurses.
class ScriptProgram {
 public:
  explicit ScriptProgram(std::string source) : source_(std::move(source)) {}
  ScriptProgram(const ScriptProgram&) = delete;
  ScriptProgram& operator=(const ScriptProgram&) = delete;

  [[nodiscard]] const std::string& source() const { return source_; }

  template <typename Node, typename... Args>
  const Node* add(Args&&... args) {
    auto node = std::make_unique<Node>(std::forward<Args>(args)...);
    const Node* raw = node.get();
    nodes_.push_back(std::move(node));
    return raw;
  }
  Variable* variable(std::string_view name);
  void addStatement(const Expr* statement) { statements_.push_back(statement); }

  // Evaluates the statements in order; the value of the last one. Throws std::exception
  // subclasses; Script::run turns them into RuntimeError.
  Value run(Blackboard& board, const EnumTable* enums, const ScriptLimits& limits) const;

 private:
  std::string source_;
  std::vector<std::unique_ptr<Expr>> nodes_;
  std::vector<std::unique_ptr<Variable>> variables_;
  // Keys view into the names of variables_, which never move.
  std::unordered_map<std::string_view, Variable*> variables_by_name_;
  std::vector<const Expr*> statements_;
  mutable Value discarded_;  // results of all but the last statement
};

}  // namespace tactex::bt::detail
