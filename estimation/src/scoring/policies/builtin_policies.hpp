// The built-in acquisition policies (private header): one file each, registered when the
// process-wide registry is first used.
#pragma once

#include "tactex/estimation/scoring/acquisition_policy.hpp"

namespace tactex::estimation::detail {

void registerUcbPolicy(PolicyRegistry& registry);
void registerExploitOnlyPolicy(PolicyRegistry& registry);
void registerExploreOnlyPolicy(PolicyRegistry& registry);
void registerRandomPolicy(PolicyRegistry& registry);

// All of the above, in that order (the order names are listed in).
void registerBuiltinPolicies(PolicyRegistry& registry);

}  // namespace tactex::estimation::detail
