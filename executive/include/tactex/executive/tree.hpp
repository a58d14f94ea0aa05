// A built tree: owns its nodes, blackboards and context; ticks the root.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "tactex/executive/blackboard.hpp"
#include "tactex/executive/status.hpp"
#include "tactex/executive/tree_context.hpp"
#include "tactex/executive/tree_node.hpp"

namespace tactex::bt {

// One instance of a <BehaviorTree> inside a built tree (the main tree, or a SubTree use).
struct SubtreeInstance {
  std::string tree_id;
  std::string instance_path;  // "Main" for the main tree, "Main/Inner::3" for a SubTree
  Blackboard::Ptr blackboard;
};

class Tree {
 public:
  Tree();
  Tree(Tree&&) noexcept;
  Tree& operator=(Tree&&) noexcept;
  ~Tree();  // halts whatever is still running

  // Ticks the root once, then again at once as long as a node emitted a wake-up.
  NodeStatus tickOnce();
  // Ticks the root exactly once.
  NodeStatus tickExactlyOnce();
  // Ticks until the root is no longer RUNNING. Between ticks it sleeps only when a node asked
  // to wait (timers, threads), at most max_sleep at a time, and a wake-up cuts the sleep short.
  // max_ticks > 0 stops after that many root ticks even if still RUNNING.
  NodeStatus tickWhileRunning(std::chrono::milliseconds max_sleep = std::chrono::milliseconds(10),
                              std::uint64_t max_ticks = 0);
  void haltTree();

  [[nodiscard]] TreeNode* rootNode() const { return root_; }
  [[nodiscard]] const Blackboard::Ptr& rootBlackboard() const;
  [[nodiscard]] std::size_t nodeCount() const { return nodes_.size(); }
  // Every node, parents before children, in XML order.
  void visitNodes(const std::function<void(TreeNode&)>& visitor) const;
  [[nodiscard]] const std::vector<SubtreeInstance>& subtrees() const { return subtrees_; }
  [[nodiscard]] TreeContext& context() const { return *context_; }
  // The XML the tree was built from (all loaded documents), for loggers that record it.
  [[nodiscard]] const std::string& sourceXml() const;

 private:
  friend class TreeBuilder;
  NodeStatus tickLoop(bool exactly_once, bool while_running, std::chrono::milliseconds max_sleep,
                      std::uint64_t max_ticks);

  std::unique_ptr<TreeContext> context_;
  std::shared_ptr<const EnumTable> enums_;
  std::vector<std::unique_ptr<TreeNode>> nodes_;  // parents before children
  std::vector<SubtreeInstance> subtrees_;
  TreeNode* root_ = nullptr;
  std::shared_ptr<const std::string> source_xml_;
};

}  // namespace tactex::bt
