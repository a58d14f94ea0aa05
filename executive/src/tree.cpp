#include "tactex/executive/tree.hpp"

#include "tactex/executive/errors.hpp"

namespace tactex::bt {

Tree::Tree() : context_(std::make_unique<TreeContext>()) {}
Tree::Tree(Tree&&) noexcept = default;
Tree& Tree::operator=(Tree&& other) noexcept {
  if (this != &other) {
    haltTree();
    context_ = std::move(other.context_);
    enums_ = std::move(other.enums_);
    nodes_ = std::move(other.nodes_);
    subtrees_ = std::move(other.subtrees_);
    root_ = other.root_;
    other.root_ = nullptr;
    source_xml_ = std::move(other.source_xml_);
  }
  return *this;
}

Tree::~Tree() {
  haltTree();
}

const std::string& Tree::sourceXml() const {
  static const std::string kNone;
  return source_xml_ ? *source_xml_ : kNone;
}

const Blackboard::Ptr& Tree::rootBlackboard() const {
  if (subtrees_.empty()) throw RuntimeError("the tree is empty: it has no blackboard");
  return subtrees_.front().blackboard;
}

void Tree::haltTree() {
  if (root_ == nullptr) return;
  try {
    if (root_->status() == NodeStatus::kRunning) root_->haltNode();
    root_->resetStatus();
  } catch (...) {
    // Halting happens in destructors too; an _onHalted script error must not escape there.
  }
}

void Tree::visitNodes(const std::function<void(TreeNode&)>& visitor) const {
  for (const auto& node : nodes_)
    visitor(*node);
}

NodeStatus Tree::tickOnce() {
  return tickLoop(false, false, std::chrono::milliseconds(0), 0);
}
NodeStatus Tree::tickExactlyOnce() {
  return tickLoop(true, false, std::chrono::milliseconds(0), 0);
}
NodeStatus Tree::tickWhileRunning(std::chrono::milliseconds max_sleep, std::uint64_t max_ticks) {
  return tickLoop(false, true, max_sleep, max_ticks);
}

NodeStatus Tree::tickLoop(bool exactly_once, bool while_running,
                          std::chrono::milliseconds max_sleep, std::uint64_t max_ticks) {
  if (root_ == nullptr) throw RuntimeError("cannot tick an empty tree");
  NodeStatus status = NodeStatus::kIdle;
  std::uint64_t ticks = 0;
  auto budget_left = [&] { return max_ticks == 0 || ticks < max_ticks; };
  while (status == NodeStatus::kIdle || (while_running && status == NodeStatus::kRunning)) {
    if (!budget_left()) break;
    status = root_->executeTick();
    ++ticks;
    // A node that finished a step within this tick asked to be ticked again at once.
    while (!exactly_once && status == NodeStatus::kRunning && budget_left() &&
           context_->consumeWakeUp()) {
      status = root_->executeTick();
      ++ticks;
    }
    if (isCompleted(status)) root_->resetStatus();
    if (status != NodeStatus::kRunning) break;
    const auto deadline = context_->takeWaitDeadline(max_sleep);
    if (while_running && deadline != TreeContext::Clock::time_point::min()) {
      context_->waitForWakeUp(deadline - TreeContext::Clock::now());
    }
  }
  return status;
}

}  // namespace tactex::bt
