// The mean of the last few readings of a signal: finger widening is judged on this so that a
// single noisy encoder reading cannot fake a contact or a jam.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace tactex::control::detail {

class RecentMean {
 public:
  explicit RecentMean(int size) : values_(static_cast<std::size_t>(std::max(size, 1)), 0.0) {}

  // Adds a value and returns the mean of the last `size` values (fewer at the start).
  double add(double value) {
    sum_ += value - values_[next_];
    values_[next_] = value;
    next_ = (next_ + 1) % values_.size();
    count_ = std::min(count_ + 1, values_.size());
    return sum_ / static_cast<double>(count_);
  }
  [[nodiscard]] bool full() const { return count_ == values_.size(); }

 private:
  std::vector<double> values_;
  std::size_t next_ = 0;
  std::size_t count_ = 0;
  double sum_ = 0.0;
};

}  // namespace tactex::control::detail
