#include "json_output.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "tactex/executive/json.hpp"

namespace tactex::cli {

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
      if (!std::isfinite(real)) return bt::jsonQuote(std::to_string(real));  // JSON has no inf/nan
      // The shortest of %.15g..%.17g that reads back as the same double.
      char buffer[32];
      for (int digits = 15; digits <= 17; ++digits) {
        std::snprintf(buffer, sizeof(buffer), "%.*g", digits, real);
        if (std::strtod(buffer, nullptr) == real) break;
      }
      return buffer;
    }
    case Kind::kString:
      return bt::jsonQuote(value.asStringUnchecked());
    case Kind::kOpaque:
      if (value.asOpaqueUnchecked().to_string == nullptr) {
        return bt::jsonQuote("<" + value.typeName() + ">");
      }
      return bt::jsonQuote(value.toString());
  }
  return "null";
}

std::string jsonBlackboard(bt::Blackboard& blackboard) {
  std::string out = "{";
  for (const std::string& key : blackboard.keys()) {
    if (out.size() > 1) out += ",";
    out += bt::jsonQuote(key) + ":" + jsonValue(blackboard.get(key));
  }
  return out + "}";
}

}  // namespace tactex::cli
