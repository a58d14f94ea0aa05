// Options that describe themselves. An options struct lists its user-settable fields once, with
// name, unit, valid range and a description; behaviour-tree ports, command-line flags and
// validation are all derived from that one list, so a bad value gets the same message wherever
// it was set:
//
//   ScoringOptions.slab_width = -0.002 m, expected > 0
//
// Names are the field names (snake_case). A command line writes them with dashes
// (--slab-width); a tree writes them as port names (slab_width="0.004").
#pragma once

#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace tactex::robot {

// Thrown for a value outside its parameter's range, text that does not parse as the
// parameter's type, or an unknown parameter name. The message names the owner, the parameter,
// the value with its unit and what was expected.
class InvalidParameter : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// A closed, open or half-open interval of allowed values. The factories leave unbounded ends
// open, so an infinite value is refused unless a range includes it explicitly
// (closed(0, inf) does).
struct ValueRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = false;
  bool max_inclusive = false;

  static ValueRange any() { return {}; }
  static ValueRange positive() { return {0.0, kInfinity, false, false}; }
  static ValueRange nonNegative() { return {0.0, kInfinity, true, false}; }
  static ValueRange atLeast(double low) { return {low, kInfinity, true, false}; }
  static ValueRange above(double low) { return {low, kInfinity, false, false}; }
  static ValueRange closed(double low, double high) { return {low, high, true, true}; }
  static ValueRange leftOpen(double low, double high) { return {low, high, false, true}; }
  static ValueRange open(double low, double high) { return {low, high, false, false}; }

  // False for NaN and for infinities unless the range reaches them.
  [[nodiscard]] bool contains(double value) const;
  // "> 0", "in [0, 1]", "in (0, 0.05]", ">= 1", "any finite value".
  [[nodiscard]] std::string describe() const;

 private:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();
};

enum class ParameterKind { kReal, kInteger, kBoolean, kChoice };

// What a port or a flag needs to know about one parameter.
struct ParameterInfo {
  std::string name;
  ParameterKind kind = ParameterKind::kReal;
  std::string unit;  // "m", "rad", "s", "m/s", ... or "" when dimensionless
  std::string description;
  std::string default_text;          // the value in a default-constructed options struct
  std::string range_text;            // ValueRange::describe(), or "one of: a, b, c"
  ValueRange range;                  // numeric kinds
  std::vector<std::string> choices;  // kChoice

  // "section width along the insertion axis [m], > 0": for port descriptions and --help.
  [[nodiscard]] std::string summary() const;
};

// Formats a real value the way defaults and messages show it (shortest round-trip text).
[[nodiscard]] std::string formatParameterValue(double value);

namespace parameter_detail {
[[noreturn]] void throwUnknown(const std::string& owner, const std::string& name,
                               const std::vector<std::string>& known);
std::string joinChoices(const std::vector<std::string>& choices);
double parseReal(const std::string& owner, const std::string& name, const std::string& text);
int parseInteger(const std::string& owner, const std::string& name, const std::string& text);
bool parseBoolean(const std::string& owner, const std::string& name, const std::string& text);
void checkReal(const std::string& owner, const std::string& name, const std::string& unit,
               const ValueRange& range, double value);
void checkChoice(const std::string& owner, const std::string& name,
                 const std::vector<std::string>& choices, const std::string& value);
}  // namespace parameter_detail

// The parameters of one options type. Built once (typically a function-local static behind
// `Options::parameters()`); copying a list is safe, its entries hold no pointer to it.
template <typename Options>
class ParameterList {
 public:
  // Reaches the field inside an options value. Reads go through the same accessor on a
  // const_cast value and never write, so one accessor serves reading and writing.
  template <typename T>
  using Accessor = std::function<T&(Options&)>;

  // `owner` names the options in messages ("ScoringOptions").
  explicit ParameterList(std::string owner) : owner_(std::move(owner)) {}

  ParameterList& real(std::string name, double Options::*field, std::string unit, ValueRange range,
                      std::string description) {
    return real(std::move(name), memberAccessor(field), std::move(unit), range,
                std::move(description));
  }
  ParameterList& real(std::string name, Accessor<double> field, std::string unit, ValueRange range,
                      std::string description) {
    Entry entry = makeEntry(std::move(name), ParameterKind::kReal, std::move(unit), range,
                            std::move(description));
    entry.get = [field](const Options& options) {
      return formatParameterValue(field(const_cast<Options&>(options)));
    };
    entry.check = [owner = owner_, field, name = entry.info.name, unit = entry.info.unit,
                   range](const Options& options) {
      parameter_detail::checkReal(owner, name, unit, range, field(const_cast<Options&>(options)));
    };
    entry.set = [owner = owner_, field, name = entry.info.name, unit = entry.info.unit, range](
                    Options& options, const std::string& text) {
      const double value = parameter_detail::parseReal(owner, name, text);
      parameter_detail::checkReal(owner, name, unit, range, value);
      field(options) = value;
    };
    return add(std::move(entry));
  }

  ParameterList& integer(std::string name, int Options::*field, std::string unit, ValueRange range,
                         std::string description) {
    return integer(std::move(name), memberAccessor(field), std::move(unit), range,
                   std::move(description));
  }
  ParameterList& integer(std::string name, Accessor<int> field, std::string unit, ValueRange range,
                         std::string description) {
    Entry entry = makeEntry(std::move(name), ParameterKind::kInteger, std::move(unit), range,
                            std::move(description));
    entry.get = [field](const Options& options) {
      return std::to_string(field(const_cast<Options&>(options)));
    };
    entry.check = [owner = owner_, field, name = entry.info.name, unit = entry.info.unit,
                   range](const Options& options) {
      parameter_detail::checkReal(owner, name, unit, range, field(const_cast<Options&>(options)));
    };
    entry.set = [owner = owner_, field, name = entry.info.name, unit = entry.info.unit, range](
                    Options& options, const std::string& text) {
      const int value = parameter_detail::parseInteger(owner, name, text);
      parameter_detail::checkReal(owner, name, unit, range, value);
      field(options) = value;
    };
    return add(std::move(entry));
  }

  ParameterList& boolean(std::string name, bool Options::*field, std::string description) {
    return boolean(std::move(name), memberAccessor(field), std::move(description));
  }
  ParameterList& boolean(std::string name, Accessor<bool> field, std::string description) {
    Entry entry = makeEntry(std::move(name), ParameterKind::kBoolean, "", ValueRange::any(),
                            std::move(description));
    entry.info.range_text = "true or false";
    entry.get = [field](const Options& options) {
      return std::string(field(const_cast<Options&>(options)) ? "true" : "false");
    };
    entry.check = [](const Options&) {};
    entry.set = [owner = owner_, field, name = entry.info.name](Options& options,
                                                                const std::string& text) {
      field(options) = parameter_detail::parseBoolean(owner, name, text);
    };
    return add(std::move(entry));
  }

  ParameterList& choice(std::string name, std::string Options::*field,
                        const std::vector<std::string>& choices, std::string description) {
    return choice(std::move(name), memberAccessor(field), choices, std::move(description));
  }
  ParameterList& choice(std::string name, Accessor<std::string> field,
                        const std::vector<std::string>& choices, std::string description) {
    Entry entry = makeEntry(std::move(name), ParameterKind::kChoice, "", ValueRange::any(),
                            std::move(description));
    entry.info.choices = choices;
    entry.info.range_text = "one of: " + parameter_detail::joinChoices(choices);
    entry.get = [field](const Options& options) { return field(const_cast<Options&>(options)); };
    entry.check = [owner = owner_, field, name = entry.info.name, choices](const Options& options) {
      parameter_detail::checkChoice(owner, name, choices, field(const_cast<Options&>(options)));
    };
    entry.set = [owner = owner_, field, name = entry.info.name, choices](Options& options,
                                                                         const std::string& text) {
      parameter_detail::checkChoice(owner, name, choices, text);
      field(options) = text;
    };
    return add(std::move(entry));
  }

  [[nodiscard]] const std::string& owner() const { return owner_; }
  [[nodiscard]] bool contains(const std::string& name) const { return find(name) != nullptr; }
  [[nodiscard]] std::vector<std::string> names() const {
    std::vector<std::string> result;
    for (const Entry& entry : entries_)
      result.push_back(entry.info.name);
    return result;
  }

  // The parameters with their defaults (taken from a default-constructed Options).
  [[nodiscard]] std::vector<ParameterInfo> describe() const {
    std::vector<ParameterInfo> result;
    for (const Entry& entry : entries_)
      result.push_back(entry.info);
    return result;
  }
  [[nodiscard]] const ParameterInfo& info(const std::string& name) const {
    return require(name).info;
  }

  // Throws InvalidParameter for the first listed field out of its range.
  void validate(const Options& options) const {
    for (const Entry& entry : entries_)
      entry.check(options);
  }

  // Parses `text` as parameter `name`, checks its range and stores it; `options` is unchanged
  // when it throws InvalidParameter.
  void set(Options& options, const std::string& name, const std::string& text) const {
    require(name).set(options, text);
  }
  [[nodiscard]] std::string get(const Options& options, const std::string& name) const {
    return require(name).get(options);
  }

 private:
  struct Entry {
    ParameterInfo info;
    std::function<std::string(const Options&)> get;
    std::function<void(const Options&)> check;
    std::function<void(Options&, const std::string&)> set;
  };

  template <typename T>
  static Accessor<T> memberAccessor(T Options::*field) {
    return [field](Options& options) -> T& { return options.*field; };
  }

  Entry makeEntry(std::string name, ParameterKind kind, std::string unit, ValueRange range,
                  std::string description) const {
    if (contains(name)) {
      throw std::logic_error(owner_ + ": parameter '" + name + "' listed twice");
    }
    Entry entry;
    entry.info.name = std::move(name);
    entry.info.kind = kind;
    entry.info.unit = std::move(unit);
    entry.info.description = std::move(description);
    entry.info.range = range;
    entry.info.range_text = range.describe();
    return entry;
  }

  ParameterList& add(Entry entry) {
    Options defaults{};
    entry.info.default_text = entry.get(defaults);
    entries_.push_back(std::move(entry));
    return *this;
  }

  const Entry* find(const std::string& name) const {
    for (const Entry& entry : entries_) {
      if (entry.info.name == name) return &entry;
    }
    return nullptr;
  }
  const Entry& require(const std::string& name) const {
    const Entry* entry = find(name);
    if (entry == nullptr) parameter_detail::throwUnknown(owner_, name, names());
    return *entry;
  }

  std::string owner_;
  std::vector<Entry> entries_;
};

}  // namespace tactex::robot
