// Command-line flags derived from an options type's parameter list (robot::ParameterList): the
// parameter slab_width is the flag --slab-width; with a group prefix, SlipModel's fraction is
// --slip-fraction. A field added to the list becomes a flag without touching the command.
#pragma once

#include <algorithm>
#include <set>
#include <string>

#include "cli_args.hpp"
#include "tactex/robot/parameter_list.hpp"

namespace tactex::cli {

// "--slab-width" for slab_width; "--slip-noise-sigma" for noise_sigma with prefix "slip".
inline std::string flagOf(const std::string& parameter, const std::string& prefix = "") {
  std::string flag = "--" + (prefix.empty() ? parameter : prefix + "_" + parameter);
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

template <typename Options>
void addFlags(const robot::ParameterList<Options>& list, std::set<std::string>& flags,
              const std::string& prefix = "") {
  for (const std::string& name : list.names())
    flags.insert(flagOf(name, prefix));
}

// Sets every field whose flag the command line gives, through the parameter list; a refused
// value is a UsageError naming the flag, the field, the value and its range.
template <typename Options>
void setFromFlags(const ParsedArgs& parsed, const robot::ParameterList<Options>& list,
                  Options& options, const std::string& prefix = "") {
  for (const std::string& name : list.names()) {
    const std::string flag = flagOf(name, prefix);
    if (const auto text = parsed.value(flag)) {
      try {
        list.set(options, name, *text);
      } catch (const robot::InvalidParameter& refusal) {
        throw UsageError(flag + ": " + refusal.what());
      }
    }
  }
}

// Default options with the command line's flags applied.
template <typename Options>
Options optionsFrom(const ParsedArgs& parsed, const robot::ParameterList<Options>& list,
                    const std::string& prefix = "") {
  Options options;
  setFromFlags(parsed, list, options, prefix);
  return options;
}

// `words` wrapped to lines of at most `width` characters, each starting with `indent`.
inline std::string wrapped(const std::string& words, const std::string& indent, std::size_t width) {
  std::string text;
  std::string line = indent;
  std::size_t start = 0;
  while (start < words.size()) {
    std::size_t end = words.find(' ', start);
    if (end == std::string::npos) end = words.size();
    const std::string word = words.substr(start, end - start);
    if (line.size() > indent.size() && line.size() + 1 + word.size() > width) {
      text += line + "\n";
      line = indent;
    }
    line += (line.size() > indent.size() ? " " : "") + word;
    start = end + 1;
  }
  return text + line + "\n";
}

// Help for every parameter: the flag, then its meaning with unit, range and default.
template <typename Options>
std::string flagHelp(const robot::ParameterList<Options>& list, const std::string& prefix = "") {
  std::string text;
  for (const robot::ParameterInfo& info : list.describe()) {
    text += "  " + flagOf(info.name, prefix) + " VALUE\n" +
            wrapped(info.summary() + " (default " + info.default_text + ")", "      ", 92);
  }
  return text;
}

}  // namespace tactex::cli
