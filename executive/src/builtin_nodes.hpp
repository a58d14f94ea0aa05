// Registration of the built-in node families (BehaviorTree.CPP 4 semantics).
#pragma once

#include <memory>
#include <string>

#include "tactex/executive/factory.hpp"

namespace tactex::bt::detail {

void registerBuiltinControls(Factory& factory);
void registerBuiltinDecorators(Factory& factory);
void registerBuiltinLeaves(Factory& factory);
void registerBuiltinNodes(Factory& factory);

}  // namespace tactex::bt::detail

namespace tactex::bt {

// The node that runs a <SubTree>: a decorator whose child is the subtree's root.
std::unique_ptr<TreeNode> makeSubTreeNode(const std::string& name, NodeConfig config,
                                          const std::string& subtree_id);

}  // namespace tactex::bt
