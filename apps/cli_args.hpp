// A small, strict argument reader: every flag is declared; unknown flags are errors.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace tactex::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ParsedArgs {
  std::vector<std::string> positional;
  std::map<std::string, std::vector<std::string>> values;  // --flag VALUE (repeatable)
  std::set<std::string> switches;                          // --flag

  [[nodiscard]] bool has(const std::string& flag) const {
    return switches.count(flag) != 0 || values.count(flag) != 0;
  }
  [[nodiscard]] std::optional<std::string> value(const std::string& flag) const {
    auto it = values.find(flag);
    if (it == values.end()) return std::nullopt;
    return it->second.back();
  }
  [[nodiscard]] std::vector<std::string> all(const std::string& flag) const {
    auto it = values.find(flag);
    return it == values.end() ? std::vector<std::string>{} : it->second;
  }
  [[nodiscard]] std::uint64_t count(const std::string& flag, std::uint64_t fallback) const;
  // The flag's value as a finite number, or `fallback` when absent; UsageError names the flag
  // and the text otherwise.
  [[nodiscard]] double real(const std::string& flag, double fallback) const;
};

// with_value: flags that take a value; without_value: switches.
ParsedArgs parseArgs(const std::vector<std::string>& args, const std::set<std::string>& with_value,
                     const std::set<std::string>& without_value);

}  // namespace tactex::cli
