// Validation of an options struct where it is used (private header).
#pragma once

#include <string>

#include "tactex/robot/parameter_list.hpp"

namespace tactex::estimation::detail {

// The description of the first listed parameter of `options` out of its range, empty when
// none is: the one whose own value is refused when set again.
template <typename Options>
std::string refusedParameterDescription(const robot::ParameterList<Options>& list,
                                        const Options& options) {
  for (const robot::ParameterInfo& info : list.describe()) {
    Options copy = options;
    try {
      list.set(copy, info.name, list.get(options, info.name));
    } catch (const robot::InvalidParameter&) {
      return info.description;
    }
  }
  return {};
}

// options.validate(); a refusal is rethrown with who refused and, for a listed parameter,
// what it means in front of the list's own message, e.g.
//   FitScorerModel: slab width along the insertion axis (...): ScoringOptions.slab_width = 0 m,
//   expected > 0 m
template <typename Options>
void requireValidOptions(const std::string& context, const Options& options) {
  try {
    options.validate();
  } catch (const robot::InvalidParameter& refusal) {
    const std::string meaning = refusedParameterDescription(Options::parameters(), options);
    throw robot::InvalidParameter(context + ": " + (meaning.empty() ? "" : meaning + ": ") +
                                  refusal.what());
  }
}

}  // namespace tactex::estimation::detail
