#include "tactex/executive/convert.hpp"

#include <charconv>
#include <stdexcept>

#include "tactex/executive/ports.hpp"

namespace tactex::bt {

std::vector<std::string_view> splitOnSemicolons(std::string_view text) {
  std::vector<std::string_view> parts;
  if (text.empty()) return parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(';', start);
    std::string_view part = text.substr(start, end == std::string_view::npos ? end : end - start);
    while (!part.empty() && part.front() == ' ')
      part.remove_prefix(1);
    while (!part.empty() && part.back() == ' ')
      part.remove_suffix(1);
    parts.push_back(part);
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  if (!parts.empty() && parts.back().empty()) parts.pop_back();  // "1;2;" has two items
  return parts;
}

Value numberFromText(std::string_view text, const EnumTable* enums) {
  Value number = parseNumber(text);
  if (!number.empty()) return number;
  if (text == "true") return Value(1);
  if (text == "false") return Value(0);
  if (enums != nullptr) {
    const auto it = enums->find(std::string(text));
    if (it != enums->end()) return Value(it->second);
  }
  return {};
}

bool parseBool(std::string_view text, bool& out) {
  if (text == "true" || text == "True" || text == "TRUE" || text == "1") {
    out = true;
    return true;
  }
  if (text == "false" || text == "False" || text == "FALSE" || text == "0") {
    out = false;
    return true;
  }
  return false;
}

NodeStatus parseNodeStatus(std::string_view text) {
  for (NodeStatus s : {NodeStatus::kIdle, NodeStatus::kRunning, NodeStatus::kSuccess,
                       NodeStatus::kFailure, NodeStatus::kSkipped}) {
    if (text == toString(s)) return s;
  }
  throw std::invalid_argument("'" + std::string(text) +
                              "' is not a status (IDLE, RUNNING, SUCCESS, FAILURE, SKIPPED)");
}

template <typename T>
T TypeTraits<T, std::enable_if_t<std::is_arithmetic_v<T> && !std::is_same_v<T, bool>>>::parse(
    std::string_view text) {
  Value number = parseNumber(text);
  if (number.empty()) {
    throw std::invalid_argument("'" + std::string(text) + "' is not a number (expected " + name() +
                                ")");
  }
  return fromValue<T>(number);
}

template struct TypeTraits<int>;
template struct TypeTraits<unsigned>;
template struct TypeTraits<long>;
template struct TypeTraits<unsigned long>;
template struct TypeTraits<long long>;
template struct TypeTraits<unsigned long long>;
template struct TypeTraits<short>;
template struct TypeTraits<unsigned short>;
template struct TypeTraits<double>;
template struct TypeTraits<float>;

namespace detail {

void throwConversion(const Value& value, const std::string& wanted, const std::string& why) {
  std::string shown = value.isString() ? "'" + value.asStringUnchecked() + "'" : value.typeName();
  throw std::runtime_error("cannot convert " + shown + " to " + wanted + ": " + why);
}

std::int64_t checkedInt(const Value& value) {
  return value.toInt();
}

}  // namespace detail

std::string_view toString(PortDirection direction) {
  switch (direction) {
    case PortDirection::kInput:
      return "input";
    case PortDirection::kOutput:
      return "output";
    case PortDirection::kInOut:
      return "inout";
  }
  return "unknown";
}

bool isBlackboardReference(std::string_view text, std::string_view* key) {
  while (!text.empty() && text.front() == ' ')
    text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ')
    text.remove_suffix(1);
  if (text.size() < 3 || text.front() != '{' || text.back() != '}') return false;
  if (key != nullptr) *key = text.substr(1, text.size() - 2);
  return true;
}

}  // namespace tactex::bt
