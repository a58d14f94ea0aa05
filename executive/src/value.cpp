#include "tactex/executive/value.hpp"

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace tactex::bt {
namespace {

[[noreturn]] void fail(const Value& value, const char* wanted, const std::string& why) {
  std::string shown = value.kind() == Value::Kind::kString ? "'" + value.asStringUnchecked() + "'"
                                                           : value.typeName();
  throw std::runtime_error("cannot convert " + shown + " to " + wanted + ": " + why);
}

}  // namespace

Value parseNumber(std::string_view text) {
  // Whole text only: blanks around a number make it text (strtod would skip them).
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front())) != 0 ||
      std::isspace(static_cast<unsigned char>(text.back())) != 0) {
    return {};
  }
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  const bool negative = *begin == '-';
  const char* digits = (negative || *begin == '+') ? begin + 1 : begin;
  if (end - digits > 2 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X')) {
    std::int64_t hex = 0;
    auto [ptr, ec] = std::from_chars(digits + 2, end, hex, 16);
    if (ec != std::errc() || ptr != end) return {};
    return Value(negative ? -hex : hex);
  }
  std::int64_t integer = 0;
  auto [int_end, int_ec] = std::from_chars(begin + (*begin == '+' ? 1 : 0), end, integer);
  if (int_ec == std::errc() && int_end == end) return Value(integer);
  // strtod needs a terminated buffer; numbers are short.
  std::string buffer(text);
  char* parsed_end = nullptr;
  errno = 0;
  const double real = std::strtod(buffer.c_str(), &parsed_end);
  if (parsed_end != buffer.c_str() + buffer.size() || errno == ERANGE) return {};
  if (buffer.find_first_of("nNiI") != std::string::npos) return {};  // no "nan"/"inf" words
  return Value(real);
}

double Value::toReal() const {
  switch (kind()) {
    case Kind::kInt:
      if (!isExactAsReal(asIntUnchecked())) {
        fail(*this, "double",
             "loss of precision: a double cannot hold " + std::to_string(asIntUnchecked()) +
                 " exactly (integers beyond 2^53)");
      }
      return static_cast<double>(asIntUnchecked());
    case Kind::kReal:
      return asRealUnchecked();
    case Kind::kBool:
      return asBoolUnchecked() ? 1.0 : 0.0;
    case Kind::kString: {
      Value number = parseNumber(asStringUnchecked());
      if (number.empty()) fail(*this, "double", "not a number");
      return number.toReal();
    }
    default:
      fail(*this, "double", "not a number");
  }
}

std::int64_t Value::toInt() const {
  switch (kind()) {
    case Kind::kInt:
      return asIntUnchecked();
    case Kind::kReal: {
      const double real = asRealUnchecked();
      if (!std::isfinite(real) || std::trunc(real) != real || std::abs(real) > 9.2e18) {
        fail(*this, "int",
             "Invalid floating point to integer conversion of " + std::to_string(real));
      }
      return static_cast<std::int64_t>(real);
    }
    case Kind::kBool:
      return asBoolUnchecked() ? 1 : 0;
    case Kind::kString: {
      Value number = parseNumber(asStringUnchecked());
      if (number.empty()) fail(*this, "int", "not a number");
      return number.toInt();
    }
    default:
      fail(*this, "int", "not a number");
  }
}

bool Value::toBool() const {
  switch (kind()) {
    case Kind::kBool:
      return asBoolUnchecked();
    // BehaviorTree.CPP's casting rules: an integer must be 0 or 1, a real must not be negative.
    case Kind::kInt:
      if (asIntUnchecked() != 0 && asIntUnchecked() != 1) fail(*this, "bool", "not 0 or 1");
      return asIntUnchecked() == 1;
    case Kind::kReal:
      if (asRealUnchecked() < 0.0) fail(*this, "bool", "a negative real");
      return asRealUnchecked() != 0.0;
    case Kind::kString: {
      const std::string& s = asStringUnchecked();
      if (s == "true" || s == "True" || s == "TRUE" || s == "1") return true;
      if (s == "false" || s == "False" || s == "FALSE" || s == "0") return false;
      fail(*this, "bool", "expected true, false, 1 or 0");
    }
    default:
      fail(*this, "bool", "no boolean value");
  }
}

std::string Value::toString() const {
  switch (kind()) {
    case Kind::kEmpty:
      return {};
    case Kind::kBool:
      return asBoolUnchecked() ? "true" : "false";
    case Kind::kInt:
      return std::to_string(asIntUnchecked());
    case Kind::kReal:
      return std::to_string(asRealUnchecked());
    case Kind::kString:
      return asStringUnchecked();
    case Kind::kOpaque: {
      const OpaqueValue& opaque = asOpaqueUnchecked();
      if (opaque.to_string == nullptr) fail(*this, "std::string", "the type has no text form");
      return opaque.to_string(opaque.data.get());
    }
  }
  return {};
}

std::string Value::typeName() const {
  switch (kind()) {
    case Kind::kEmpty:
      return "empty";
    case Kind::kBool:
      return "bool";
    case Kind::kInt:
      return "int";
    case Kind::kReal:
      return "double";
    case Kind::kString:
      return "std::string";
    case Kind::kOpaque:
      return asOpaqueUnchecked().type.name();
  }
  return "unknown";
}

bool operator==(const Value& a, const Value& b) {
  if (a.kind() != b.kind()) return false;
  switch (a.kind()) {
    case Value::Kind::kEmpty:
      return true;
    case Value::Kind::kBool:
      return a.asBoolUnchecked() == b.asBoolUnchecked();
    case Value::Kind::kInt:
      return a.asIntUnchecked() == b.asIntUnchecked();
    case Value::Kind::kReal:
      return a.asRealUnchecked() == b.asRealUnchecked();
    case Value::Kind::kString:
      return a.asStringUnchecked() == b.asStringUnchecked();
    case Value::Kind::kOpaque:
      return a.asOpaqueUnchecked().data == b.asOpaqueUnchecked().data;
  }
  return false;
}

}  // namespace tactex::bt
