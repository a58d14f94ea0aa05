// Conversions between port text, Value and C++ types. A user type becomes usable in ports by
// specializing TypeTraits<T> with name() and parse() (and optionally print()).
#pragma once

#include <cstdint>
#include <deque>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeindex>
#include <unordered_map>
#include <vector>

#include "tactex/executive/status.hpp"
#include "tactex/executive/value.hpp"

namespace tactex::bt {

// Names the scripts may use for integer constants (registered enums).
using EnumTable = std::unordered_map<std::string, std::int64_t>;

// A queue shared between the node that fills it and a Loop node that drains it.
template <typename T>
using SharedQueue = std::shared_ptr<std::deque<T>>;

std::vector<std::string_view> splitOnSemicolons(std::string_view text);
// The number a string stands for where a script uses it as one (BehaviorTree.CPP's rules):
// numeric text as parseNumber reads it, true and false as 1 and 0, or a registered enum name.
// Empty when the text is none of these.
Value numberFromText(std::string_view text, const EnumTable* enums);
bool parseBool(std::string_view text, bool& out);
NodeStatus parseNodeStatus(std::string_view text);

template <typename T, typename Enable = void>
struct TypeTraits {
  static constexpr bool kHasParser = false;
  static std::string name() { return typeid(T).name(); }
};

template <>
struct TypeTraits<std::string> {
  static constexpr bool kHasParser = true;
  static std::string name() { return "std::string"; }
  static std::string parse(std::string_view text) { return std::string(text); }
};

template <>
struct TypeTraits<bool> {
  static constexpr bool kHasParser = true;
  static std::string name() { return "bool"; }
  static bool parse(std::string_view text) {
    bool out = false;
    if (!parseBool(text, out)) {
      throw std::invalid_argument("'" + std::string(text) + "' is not a bool (true/false/1/0)");
    }
    return out;
  }
};

template <>
struct TypeTraits<NodeStatus> {
  static constexpr bool kHasParser = true;
  static std::string name() { return "NodeStatus"; }
  static NodeStatus parse(std::string_view text) { return parseNodeStatus(text); }
};

template <typename T>
struct TypeTraits<T, std::enable_if_t<std::is_arithmetic_v<T> && !std::is_same_v<T, bool>>> {
  static constexpr bool kHasParser = true;
  static std::string name() {
    if constexpr (std::is_floating_point_v<T>) return sizeof(T) == 4 ? "float" : "double";
    if constexpr (std::is_signed_v<T>) return sizeof(T) == 8 ? "int64_t" : "int";
    return sizeof(T) == 8 ? "uint64_t" : "unsigned";
  }
  static T parse(std::string_view text);
};

template <typename E>
struct TypeTraits<std::vector<E>> {
  static constexpr bool kHasParser = TypeTraits<E>::kHasParser;
  static std::string name() { return "std::vector<" + TypeTraits<E>::name() + ">"; }
  static std::vector<E> parse(std::string_view text) {
    std::vector<E> out;
    for (auto part : splitOnSemicolons(text))
      out.push_back(TypeTraits<E>::parse(part));
    return out;
  }
};

template <typename E>
struct TypeTraits<SharedQueue<E>> {
  static constexpr bool kHasParser = TypeTraits<E>::kHasParser;
  static std::string name() { return "SharedQueue<" + TypeTraits<E>::name() + ">"; }
  static SharedQueue<E> parse(std::string_view text) {
    auto queue = std::make_shared<std::deque<E>>();
    for (auto part : splitOnSemicolons(text))
      queue->push_back(TypeTraits<E>::parse(part));
    return queue;
  }
};

namespace detail {

[[noreturn]] void throwConversion(const Value& value, const std::string& wanted,
                                  const std::string& why);
std::int64_t checkedInt(const Value& value);

template <typename T, typename = void>
struct HasPrint : std::false_type {};
template <typename T>
struct HasPrint<T, std::void_t<decltype(TypeTraits<T>::print(std::declval<const T&>()))>>
    : std::true_type {};

template <typename T>
std::string printOpaque(const void* data) {
  return TypeTraits<T>::print(*static_cast<const T*>(data));
}

template <typename E>
std::string printVector(const void* data) {
  const auto& items = *static_cast<const std::vector<E>*>(data);
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += ';';
    out += Value(items[i]).toString();
  }
  return out;
}

// std::vector of numbers or strings: stored opaque, printed as "a;b;c".
template <typename T>
struct IsPrintableVector : std::false_type {};
template <typename E>
struct IsPrintableVector<std::vector<E>>
    : std::bool_constant<std::is_arithmetic_v<E> || std::is_same_v<E, std::string>> {
  using Element = E;
};

}  // namespace detail

// C++ value -> Value: numbers, bools and strings stay scripting-visible; everything else is
// stored opaque, with a text form when TypeTraits<T>::print exists.
template <typename T>
Value toValue(T value) {
  if constexpr (std::is_same_v<T, Value>) {
    return value;
  } else if constexpr (std::is_same_v<T, bool> || std::is_arithmetic_v<T> ||
                       std::is_convertible_v<T, std::string_view>) {
    return Value(value);
  } else if constexpr (std::is_same_v<T, NodeStatus>) {
    return Value(std::string(toString(value)));
  } else if constexpr (std::is_enum_v<T>) {
    return Value(static_cast<std::int64_t>(value));
  } else if constexpr (detail::HasPrint<T>::value) {
    return Value::opaque(std::move(value), &detail::printOpaque<T>);
  } else if constexpr (detail::IsPrintableVector<T>::value) {
    return Value::opaque(std::move(value),
                         &detail::printVector<typename detail::IsPrintableVector<T>::Element>);
  } else {
    return Value::opaque(std::move(value));
  }
}

// Value -> C++ value, throwing std::runtime_error with the value and the wanted type.
template <typename T>
T fromValue(const Value& value, const EnumTable* enums = nullptr) {
  if constexpr (std::is_same_v<T, Value>) {
    return value;
  } else if constexpr (std::is_same_v<T, std::string>) {
    return value.toString();
  } else if constexpr (std::is_same_v<T, bool>) {
    return value.toBool();
  } else if constexpr (std::is_floating_point_v<T>) {
    return static_cast<T>(value.toReal());
  } else if constexpr (std::is_same_v<T, NodeStatus>) {
    return parseNodeStatus(value.toString());
  } else if constexpr (std::is_integral_v<T> || std::is_enum_v<T>) {
    if (value.isString() && enums != nullptr) {
      auto it = enums->find(value.asStringUnchecked());
      if (it != enums->end()) return static_cast<T>(it->second);
    }
    const std::int64_t n = detail::checkedInt(value);
    if constexpr (std::is_integral_v<T>) {
      if (n < static_cast<std::int64_t>(std::numeric_limits<T>::min()) ||
          (n > 0 && static_cast<std::uint64_t>(n) > std::numeric_limits<T>::max())) {
        detail::throwConversion(value, TypeTraits<T>::name(), "out of range");
      }
    }
    return static_cast<T>(n);
  } else {
    if (const T* typed = value.opaquePtr<T>()) return *typed;
    if constexpr (TypeTraits<T>::kHasParser) {
      if (value.isString()) return TypeTraits<T>::parse(value.asStringUnchecked());
    }
    detail::throwConversion(value, TypeTraits<T>::name(), "no conversion");
  }
}

}  // namespace tactex::bt
