#include "cli_args.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace tactex::cli {

std::uint64_t ParsedArgs::count(const std::string& flag, std::uint64_t fallback) const {
  auto text = value(flag);
  if (!text) return fallback;
  std::uint64_t n = 0;
  auto [end, ec] = std::from_chars(text->data(), text->data() + text->size(), n);
  if (ec != std::errc() || end != text->data() + text->size()) {
    throw UsageError(flag + " expects a non-negative integer, got '" + *text + "'");
  }
  return n;
}

double ParsedArgs::real(const std::string& flag, double fallback) const {
  auto text = value(flag);
  if (!text) return fallback;
  char* end = nullptr;
  const double number = std::strtod(text->c_str(), &end);
  if (end == text->c_str() || *end != '\0' || !std::isfinite(number)) {
    throw UsageError(flag + " expects a finite number, got '" + *text + "'");
  }
  return number;
}

ParsedArgs parseArgs(const std::vector<std::string>& args, const std::set<std::string>& with_value,
                     const std::set<std::string>& without_value) {
  ParsedArgs parsed;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.size() < 2 || arg.compare(0, 2, "--") != 0) {
      parsed.positional.push_back(arg);
    } else if (with_value.count(arg) != 0) {
      if (i + 1 >= args.size()) throw UsageError(arg + " needs a value");
      parsed.values[arg].push_back(args[++i]);
    } else if (without_value.count(arg) != 0) {
      parsed.switches.insert(arg);
    } else {
      throw UsageError("unknown option " + arg);
    }
  }
  return parsed;
}

}  // namespace tactex::cli
