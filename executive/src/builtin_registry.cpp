#include "builtin_nodes.hpp"

namespace tactex::bt::detail {

void registerBuiltinNodes(Factory& factory) {
  registerBuiltinControls(factory);
  registerBuiltinDecorators(factory);
  registerBuiltinLeaves(factory);
}

}  // namespace tactex::bt::detail
