// Numbers as the tools print them: fixed decimals, and a caller's text for a value that is
// missing or not finite (CSV cells, progress lines, report tables each say it their way).
#pragma once

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

namespace tactex::cli {

inline std::string fixedText(double value, int decimals, const std::string& not_finite) {
  if (!std::isfinite(value)) return not_finite;
  std::ostringstream text;
  text << std::fixed << std::setprecision(decimals) << value;
  return text.str();
}

}  // namespace tactex::cli
