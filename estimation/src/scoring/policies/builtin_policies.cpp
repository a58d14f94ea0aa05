#include "builtin_policies.hpp"

namespace tactex::estimation::detail {

void registerBuiltinPolicies(PolicyRegistry& registry) {
  registerUcbPolicy(registry);
  registerExploitOnlyPolicy(registry);
  registerExploreOnlyPolicy(registry);
  registerRandomPolicy(registry);
}

}  // namespace tactex::estimation::detail
