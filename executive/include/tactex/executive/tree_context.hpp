// What all nodes of one tree share: the wake-up signal, the sleep requests that let the tick
// loop wait instead of spin, the status observers (loggers) and the limits of its scripts.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <vector>

#include "tactex/executive/script.hpp"
#include "tactex/executive/status.hpp"

namespace tactex::bt {

class TreeNode;

// A status transition, as loggers see it.
struct Transition {
  std::chrono::steady_clock::time_point time;
  const TreeNode* node;
  NodeStatus previous;
  NodeStatus current;
};

using TransitionObserver = std::function<void(const Transition&)>;

class TreeContext {
 public:
  using Clock = std::chrono::steady_clock;

  // Wake-up: a tick that emitted it is followed at once by another tick; a waiting tick loop
  // returns early.
  void emitWakeUp();
  // Returns true (and consumes the signal) if a wake-up came before the timeout.
  bool waitForWakeUp(Clock::duration timeout);
  bool consumeWakeUp() { return wake_up_.exchange(false, std::memory_order_acq_rel); }

  // Sleep requests collected during one tick; the tick loop reads and clears them.
  void requestWaitUntil(Clock::time_point deadline);
  void requestWaitForWakeUp() { wait_for_signal_.store(true, std::memory_order_relaxed); }
  // The time the loop may sleep until, or nullopt-like Clock::time_point::min() when no node
  // asked to wait (tick again at once).
  Clock::time_point takeWaitDeadline(Clock::duration max_wait);

  // Observers are called on the thread that changed the status.
  int addObserver(TransitionObserver observer);
  void removeObserver(int id);
  [[nodiscard]] bool hasObservers() const { return has_observers_.load(std::memory_order_acquire); }
  void notify(const Transition& transition);

  // The limits of every script this tree's nodes run. The factory sets its own when it builds
  // the tree; change them only while the tree is not ticking.
  void setScriptLimits(const ScriptLimits& limits) { script_limits_ = limits; }
  [[nodiscard]] const ScriptLimits& scriptLimits() const { return script_limits_; }

 private:
  std::atomic<bool> wake_up_{false};
  std::mutex wake_mutex_;
  std::condition_variable wake_cv_;

  std::atomic<std::int64_t> deadline_ns_{INT64_MAX};
  std::atomic<bool> wait_for_signal_{false};

  std::atomic<bool> has_observers_{false};
  std::mutex observers_mutex_;
  std::vector<std::pair<int, TransitionObserver>> observers_;
  int next_observer_id_ = 0;

  ScriptLimits script_limits_;
};

}  // namespace tactex::bt
