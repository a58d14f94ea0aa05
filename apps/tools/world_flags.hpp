// The simulated world's settings from the command line, shared by `sim roll` and `evaluate
// reconstruction`: the kinematic mismatch preset first, so that single fields given by their
// parameter-list flags refine it.
#pragma once

#include <string>

#include "cli_args.hpp"
#include "parameter_flags.hpp"
#include "tactex/sim/world_config.hpp"

namespace tactex::cli {

inline constexpr char kSlipFlagPrefix[] = "slip";

// --mismatch none|realistic, when given; a bad name is a UsageError listing the presets.
inline void applyMismatchPreset(const ParsedArgs& parsed, sim::WorldConfig& config) {
  const auto preset = parsed.value("--mismatch");
  if (!preset) return;
  try {
    config = config.withMismatch(*preset);
  } catch (const robot::InvalidParameter& refusal) {
    throw UsageError(std::string("--mismatch: ") + refusal.what());
  }
}

// Every WorldConfig field and SlipModel field (with the prefix --slip-) the command line gives.
inline void applyWorldFieldFlags(const ParsedArgs& parsed, sim::WorldConfig& config) {
  setFromFlags(parsed, sim::WorldConfig::parameters(), config);
  setFromFlags(parsed, sim::SlipModel::parameters(), config.slip, kSlipFlagPrefix);
}

}  // namespace tactex::cli
