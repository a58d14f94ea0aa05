// The states a behavior-tree node can be in, as in BehaviorTree.CPP 4.
#pragma once

#include <cstdint>
#include <string_view>

namespace tactex::bt {

enum class NodeStatus : std::uint8_t { kIdle = 0, kRunning, kSuccess, kFailure, kSkipped };

constexpr bool isCompleted(NodeStatus s) {
  return s == NodeStatus::kSuccess || s == NodeStatus::kFailure;
}
constexpr bool isActive(NodeStatus s) {
  return s != NodeStatus::kIdle && s != NodeStatus::kSkipped;
}

// "IDLE", "RUNNING", "SUCCESS", "FAILURE", "SKIPPED".
std::string_view toString(NodeStatus status);

}  // namespace tactex::bt
