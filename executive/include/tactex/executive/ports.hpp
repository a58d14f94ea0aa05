// Port declarations: what a node type reads and writes, with type, default and description.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <typeindex>
#include <utility>
#include <vector>

#include "tactex/executive/convert.hpp"
#include "tactex/executive/value.hpp"

namespace tactex::bt {

enum class PortDirection : std::uint8_t { kInput, kOutput, kInOut };
std::string_view toString(PortDirection direction);

// Marker for ports that accept any type (their literals stay strings).
struct AnyType {};

// The type side of a port: its C++ identity, its printable name, and how literal text from
// the XML becomes a Value of that type.
struct PortType {
  std::type_index type = std::type_index(typeid(AnyType));
  std::string name = "any";
  std::function<Value(std::string_view)> parse;  // empty for AnyType: keep the text

  [[nodiscard]] bool isAny() const { return type == std::type_index(typeid(AnyType)); }
  [[nodiscard]] bool isString() const { return type == std::type_index(typeid(std::string)); }
  // Turns literal text into a Value of this type, or throws std::exception saying why not.
  [[nodiscard]] Value parseLiteral(std::string_view text) const {
    return parse ? parse(text) : Value(std::string(text));
  }

  template <typename T>
  static PortType of() {
    PortType port_type;
    if constexpr (!std::is_same_v<T, AnyType>) {
      port_type.type = std::type_index(typeid(T));
      port_type.name = TypeTraits<T>::name();
      if constexpr (TypeTraits<T>::kHasParser) {
        port_type.parse = [](std::string_view text) { return toValue(TypeTraits<T>::parse(text)); };
      }
    }
    return port_type;
  }
};

struct PortInfo {
  std::string name;
  PortDirection direction = PortDirection::kInput;
  PortType type;
  std::optional<std::string> default_text;  // a literal or a "{key}" reference
  std::string description;
  bool required = false;  // a tree that leaves it unset is rejected when it is built
};

using PortList = std::vector<PortInfo>;

template <typename T = AnyType>
PortInfo makePort(PortDirection direction, std::string name, std::string description = {}) {
  return PortInfo{std::move(name), direction, PortType::of<T>(), std::nullopt,
                  std::move(description)};
}

template <typename T = AnyType>
PortInfo InputPort(std::string name, std::string description = {}) {
  return makePort<T>(PortDirection::kInput, std::move(name), std::move(description));
}

// An input port with a default, given as text (a literal of the port's type or "{key}").
template <typename T = AnyType>
PortInfo InputPort(std::string name, std::string default_text, std::string description) {
  PortInfo info = makePort<T>(PortDirection::kInput, std::move(name), std::move(description));
  info.default_text = std::move(default_text);
  return info;
}

template <typename T = AnyType>
PortInfo OutputPort(std::string name, std::string description = {}) {
  return makePort<T>(PortDirection::kOutput, std::move(name), std::move(description));
}

template <typename T = AnyType>
PortInfo BidirectionalPort(std::string name, std::string description = {}) {
  return makePort<T>(PortDirection::kInOut, std::move(name), std::move(description));
}

// Marks a port that every use of the node must set (there is no sensible default).
inline PortInfo Required(PortInfo port) {
  port.required = true;
  return port;
}

// True for "{key}" (a blackboard reference); strips the braces into key.
bool isBlackboardReference(std::string_view text, std::string_view* key = nullptr);

}  // namespace tactex::bt
