#include "tactex/robot/parameter_list.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace tactex::robot {
namespace {

std::string quoted(const std::string& text) {
  return "'" + text + "'";
}

std::string withUnit(const std::string& value, const std::string& unit) {
  return unit.empty() ? value : value + " " + unit;
}

}  // namespace

bool ValueRange::contains(double value) const {
  if (std::isnan(value)) return false;
  const bool above_min = min_inclusive ? value >= min : value > min;
  const bool below_max = max_inclusive ? value <= max : value < max;
  return above_min && below_max;
}

std::string ValueRange::describe() const {
  const bool low = std::isfinite(min);
  const bool high = std::isfinite(max);
  if (!low && !high) return "any finite value";
  if (low && !high) {
    return (min_inclusive ? ">= " : "> ") + formatParameterValue(min);
  }
  if (!low) return (max_inclusive ? "<= " : "< ") + formatParameterValue(max);
  return std::string("in ") + (min_inclusive ? "[" : "(") + formatParameterValue(min) + ", " +
         formatParameterValue(max) + (max_inclusive ? "]" : ")");
}

std::string ParameterInfo::summary() const {
  std::string text = description;
  if (!unit.empty()) text += " [" + unit + "]";
  if (!range_text.empty() && range_text != "any finite value") text += ", " + range_text;
  return text;
}

std::string formatParameterValue(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

namespace parameter_detail {

void throwUnknown(const std::string& owner, const std::string& name,
                  const std::vector<std::string>& known) {
  throw InvalidParameter(owner + ": unknown parameter " + quoted(name) +
                         "; known: " + joinChoices(known));
}

std::string joinChoices(const std::vector<std::string>& choices) {
  std::string text;
  for (const std::string& choice : choices) {
    if (!text.empty()) text += ", ";
    text += choice;
  }
  return text;
}

double parseReal(const std::string& owner, const std::string& name, const std::string& text) {
  // strtod rather than from_chars: it also reads "inf" and hexadecimal floats, which a user
  // may type, and the whole text must be consumed either way.
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || errno == ERANGE) {
    throw InvalidParameter(owner + "." + name + " = " + quoted(text) + ", expected a number");
  }
  return value;
}

int parseInteger(const std::string& owner, const std::string& name, const std::string& text) {
  int value = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size()) {
    throw InvalidParameter(owner + "." + name + " = " + quoted(text) + ", expected a whole number");
  }
  return value;
}

bool parseBoolean(const std::string& owner, const std::string& name, const std::string& text) {
  if (text == "true" || text == "1") return true;
  if (text == "false" || text == "0") return false;
  throw InvalidParameter(owner + "." + name + " = " + quoted(text) + ", expected true or false");
}

void checkReal(const std::string& owner, const std::string& name, const std::string& unit,
               const ValueRange& range, double value) {
  if (range.contains(value)) return;
  throw InvalidParameter(owner + "." + name + " = " + withUnit(formatParameterValue(value), unit) +
                         ", expected " + withUnit(range.describe(), unit));
}

void checkChoice(const std::string& owner, const std::string& name,
                 const std::vector<std::string>& choices, const std::string& value) {
  for (const std::string& choice : choices) {
    if (choice == value) return;
  }
  throw InvalidParameter(owner + "." + name + " = " + quoted(value) +
                         ", expected one of: " + joinChoices(choices));
}

}  // namespace parameter_detail
}  // namespace tactex::robot
