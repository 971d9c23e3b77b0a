// RejectCounter: counts the rejected samples of one topic and rate-limits
// their log lines. Pure (time passed in, any clock in seconds).
// Every rejection is counted; the first is logged, then at most one line per
// `period` seconds, which says how many were rejected so far (the counts are
// also in the exit stats). Thread safety: none (one DDS thread owns each).
#pragma once

#include <cstdint>

namespace pecman::onboard::app {

class RejectCounter {
 public:
  explicit RejectCounter(double period = 5.0) : period_(period) {}

  /// Counts one rejection at `now` [s]; true if this one should be logged.
  bool shouldLog(double now) {
    ++count_;
    if (count_ > 1 && now - last_log_ < period_) return false;
    last_log_ = now;
    return true;
  }
  std::uint64_t count() const { return count_; }

 private:
  double period_;
  double last_log_ = 0.0;
  std::uint64_t count_ = 0;
};

}  // namespace pecman::onboard::app
