#include "json_output.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace tactex::cli {

std::string jsonString(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof(buffer), "\\u%04x", static_cast<unsigned>(c));
          out += buffer;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string jsonValue(const bt::Value& value) {
  using Kind = bt::Value::Kind;
  switch (value.kind()) {
    case Kind::kEmpty:
      return "null";
    case Kind::kBool:
      return value.asBoolUnchecked() ? "true" : "false";
    case Kind::kInt:
      return std::to_string(value.asIntUnchecked());
    case Kind::kReal: {
      const double real = value.asRealUnchecked();
      if (!std::isfinite(real)) return jsonString(std::to_string(real));  // JSON has no inf/nan
      // The shortest of %.15g..%.17g that reads back as the same double.
      char buffer[32];
      for (int digits = 15; digits <= 17; ++digits) {
        std::snprintf(buffer, sizeof(buffer), "%.*g", digits, real);
        if (std::strtod(buffer, nullptr) == real) break;
      }
      return buffer;
    }
    case Kind::kString:
      return jsonString(value.asStringUnchecked());
    case Kind::kOpaque:
      if (value.asOpaqueUnchecked().to_string == nullptr) {
        return jsonString("<" + value.typeName() + ">");
      }
      return jsonString(value.toString());
  }
  return "null";
}

std::string jsonBlackboard(bt::Blackboard& blackboard) {
  std::string out = "{";
  for (const std::string& key : blackboard.keys()) {
    if (out.size() > 1) out += ",";
    out += jsonString(key) + ":" + jsonValue(blackboard.get(key));
  }
  return out + "}";
}

}  // namespace tactex::cli
