// Clock: the one way pure code measures elapsed time (for reports only).
//
// Pure cores never read a clock to decide anything; they may take a
// `const Clock*` to time their own work for metrics. Pass nullptr to switch
// timing off (reports then say 0), or a FakeClock in tests.
#pragma once

#include <chrono>
#include <cstdint>

namespace pecman::core {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual std::int64_t nowNanos() const = 0;
};

/// std::chrono::steady_clock.
class SteadyClock final : public Clock {
 public:
  std::int64_t nowNanos() const override {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
};

inline const Clock& steadyClock() {
  static const SteadyClock clock;
  return clock;
}

/// Measures the time between construction and elapsed() with an optional clock.
class Stopwatch {
 public:
  explicit Stopwatch(const Clock* clock) : clock_(clock), start_(clock ? clock->nowNanos() : 0) {}
  double elapsedMicros() const {
    return clock_ ? 1e-3 * static_cast<double>(clock_->nowNanos() - start_) : 0.0;
  }

 private:
  const Clock* clock_;
  std::int64_t start_;
};

}  // namespace pecman::core
