#pragma once
// Actuation latency: commands issued at one tick take effect at a later tick;
// until then the previous command stays in force.

#include <climits>
#include <cstdint>
#include <deque>
#include <stdexcept>
#include <utility>

namespace sb::match {

/// A queue of values that become current at their apply tick.
template <typename T>
class LatencyQueue {
 public:
  /// `initial` is in force until the first pushed value applies.
  explicit LatencyQueue(T initial = T{}) : current_(std::move(initial)) {}

  /// Schedules `value` to take effect at `apply_tick` (non-decreasing).
  void Push(std::int64_t apply_tick, T value) {
    if (apply_tick < last_push_) {
      throw std::invalid_argument("LatencyQueue: apply ticks must not decrease");
    }
    last_push_ = apply_tick;
    pending_.emplace_back(apply_tick, std::move(value));
  }

  /// The value in force at `tick` (ticks must not decrease between calls).
  const T& At(std::int64_t tick) {
    while (!pending_.empty() && pending_.front().first <= tick) {
      current_ = std::move(pending_.front().second);
      pending_.pop_front();
    }
    return current_;
  }

  /// Values scheduled but not yet in force.
  std::size_t pending() const { return pending_.size(); }

  /// Drops everything scheduled and sets the value in force.
  void Reset(T value) {
    pending_.clear();
    last_push_ = INT64_MIN;
    current_ = std::move(value);
  }

 private:
  T current_;
  std::int64_t last_push_ = INT64_MIN;
  std::deque<std::pair<std::int64_t, T>> pending_;
};

}  // namespace sb::match
