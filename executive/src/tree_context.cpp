#include "tactex/executive/tree_context.hpp"

#include <algorithm>

namespace tactex::bt {

void TreeContext::emitWakeUp() {
  {
    std::lock_guard<std::mutex> lock(wake_mutex_);
    wake_up_.store(true, std::memory_order_release);
  }
  wake_cv_.notify_all();
}

bool TreeContext::waitForWakeUp(Clock::duration timeout) {
  if (consumeWakeUp()) return true;
  if (timeout <= Clock::duration::zero()) return false;
  std::unique_lock<std::mutex> lock(wake_mutex_);
  wake_cv_.wait_for(lock, timeout, [this] { return wake_up_.load(std::memory_order_acquire); });
  return consumeWakeUp();
}

void TreeContext::requestWaitUntil(Clock::time_point deadline) {
  const std::int64_t ns = deadline.time_since_epoch().count();
  std::int64_t current = deadline_ns_.load(std::memory_order_relaxed);
  while (ns < current &&
         !deadline_ns_.compare_exchange_weak(current, ns, std::memory_order_relaxed)) {
  }
}

TreeContext::Clock::time_point TreeContext::takeWaitDeadline(Clock::duration max_wait) {
  const std::int64_t ns = deadline_ns_.exchange(INT64_MAX, std::memory_order_relaxed);
  const bool wait_for_signal = wait_for_signal_.exchange(false, std::memory_order_relaxed);
  if (ns == INT64_MAX && !wait_for_signal) return Clock::time_point::min();
  const Clock::time_point latest = Clock::now() + max_wait;
  if (ns == INT64_MAX) return latest;
  return std::min(latest, Clock::time_point(Clock::duration(ns)));
}

int TreeContext::addObserver(TransitionObserver observer) {
  std::lock_guard<std::mutex> lock(observers_mutex_);
  observers_.emplace_back(next_observer_id_, std::move(observer));
  has_observers_.store(true, std::memory_order_release);
  return next_observer_id_++;
}

void TreeContext::removeObserver(int id) {
  std::lock_guard<std::mutex> lock(observers_mutex_);
  observers_.erase(std::remove_if(observers_.begin(), observers_.end(),
                                  [id](const auto& entry) { return entry.first == id; }),
                   observers_.end());
  has_observers_.store(!observers_.empty(), std::memory_order_release);
}

void TreeContext::notify(const Transition& transition) {
  std::lock_guard<std::mutex> lock(observers_mutex_);
  for (const auto& [id, observer] : observers_)
    observer(transition);
}

}  // namespace tactex::bt
