// A dynamically typed value as held by blackboard entries and produced by scripts.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <typeindex>
#include <typeinfo>
#include <utility>
#include <variant>

namespace tactex::bt {

// A value of a user type (Eigen vectors, poses, beliefs...). Immutable once stored, so that
// readers on other threads can share it without copying.
struct OpaqueValue {
  std::shared_ptr<const void> data;
  std::type_index type = std::type_index(typeid(void));
  std::string (*to_string)(const void*) = nullptr;  // null when the type has no text form
};

// Scripts see numbers and strings; typed ports add booleans and opaque user types. Integers
// and reals are kept apart because BehaviorTree.CPP keeps an entry that holds an integer an
// integer (x /= 4 on x := 10 is an error there, and so here).
class Value {
 public:
  enum class Kind : std::uint8_t { kEmpty, kBool, kInt, kReal, kString, kOpaque };

  Value() = default;
  Value(bool v) : data_(v) {}  // NOLINT(google-explicit-constructor)
  Value(int v) : data_(static_cast<std::int64_t>(v)) {}
  Value(long v) : data_(static_cast<std::int64_t>(v)) {}
  Value(long long v) : data_(static_cast<std::int64_t>(v)) {}
  Value(unsigned v) : data_(static_cast<std::int64_t>(v)) {}
  Value(unsigned long v) : data_(static_cast<std::int64_t>(v)) {}
  Value(unsigned long long v) : data_(static_cast<std::int64_t>(v)) {}
  Value(double v) : data_(v) {}
  Value(float v) : data_(static_cast<double>(v)) {}
  Value(std::string v) : data_(std::move(v)) {}
  Value(std::string_view v) : data_(std::string(v)) {}
  Value(const char* v) : data_(std::string(v)) {}
  Value(OpaqueValue v) : data_(std::move(v)) {}

  template <typename T>
  static Value opaque(T value, std::string (*to_string)(const void*) = nullptr) {
    return Value(OpaqueValue{std::make_shared<const T>(std::move(value)), typeid(T), to_string});
  }

  [[nodiscard]] Kind kind() const { return static_cast<Kind>(data_.index()); }
  [[nodiscard]] bool empty() const { return kind() == Kind::kEmpty; }
  [[nodiscard]] bool isNumber() const { return kind() == Kind::kInt || kind() == Kind::kReal; }
  [[nodiscard]] bool isString() const { return kind() == Kind::kString; }

  [[nodiscard]] bool asBoolUnchecked() const { return std::get<bool>(data_); }
  [[nodiscard]] std::int64_t asIntUnchecked() const { return std::get<std::int64_t>(data_); }
  [[nodiscard]] double asRealUnchecked() const { return std::get<double>(data_); }
  [[nodiscard]] const std::string& asStringUnchecked() const {
    return std::get<std::string>(data_);
  }
  [[nodiscard]] const OpaqueValue& asOpaqueUnchecked() const {
    return std::get<OpaqueValue>(data_);
  }

  // Conversions with BehaviorTree.CPP's rules; each throws std::runtime_error naming the value
  // and the wanted type when the conversion is not possible.
  [[nodiscard]] double toReal() const;       // an integer must be exact as a real (isExactAsReal)
  [[nodiscard]] std::int64_t toInt() const;  // a real must be integral
  [[nodiscard]] bool toBool() const;
  [[nodiscard]] std::string toString() const;  // reals as "%f" (2.500000), like std::to_string

  // The type name used in error messages: "int", "double", "bool", "std::string" or the user
  // type's name.
  [[nodiscard]] std::string typeName() const;

  template <typename T>
  [[nodiscard]] const T* opaquePtr() const {
    const auto* opaque = std::get_if<OpaqueValue>(&data_);
    if (opaque == nullptr || opaque->type != std::type_index(typeid(T))) return nullptr;
    return static_cast<const T*>(opaque->data.get());
  }

  friend bool operator==(const Value& a, const Value& b);

 private:
  std::variant<std::monostate, bool, std::int64_t, double, std::string, OpaqueValue> data_;
};

// Whether a double holds this integer exactly: every integer up to 2^53 in magnitude, beyond
// that only some (2^60 is one, 2^53 + 1 is not). Conversions to a real refuse the others, as
// BehaviorTree.CPP does, instead of rounding them. Inline: scripts ask it of every operand.
inline bool isExactAsReal(std::int64_t integer) {
  constexpr std::int64_t kAllExact = std::int64_t{1} << 53;
  if (integer >= -kAllExact && integer <= kAllExact) return true;
  const double real = static_cast<double>(integer);
  // 2^63, where INT64_MAX rounds to, is the one result that does not convert back.
  return real < 9223372036854775808.0 && static_cast<std::int64_t>(real) == integer;
}

// Parses a whole string as a number the way scripts and Switch cases do: integers (decimal or
// 0x hex) stay integers, anything else with a decimal point or exponent becomes a real. Returns
// an empty Value when the text is not entirely a number.
Value parseNumber(std::string_view text);

}  // namespace tactex::bt
