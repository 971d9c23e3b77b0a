// SpscRing<T, N>: a fixed-capacity single-producer single-consumer queue.
//
// Design: one producer thread calls tryPush, one consumer thread calls
// tryPop; head_ and tail_ are monotonically increasing counters on their own
// cache lines, published with release stores and read with acquire loads;
// each side caches the other's counter to avoid touching its line on every
// call. No allocation (storage is inline), no blocking: a full ring rejects
// the push (the caller counts the drop). Used between the CAN receive thread
// and the control loop. N must be a power of two.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>

namespace pecman::onboard {

template <class T, std::size_t N>
class SpscRing {
  static_assert(N >= 2 && (N & (N - 1)) == 0, "capacity must be a power of two");

 public:
  [[nodiscard]] bool tryPush(const T& v) {
    const std::uint64_t h = head_.load(std::memory_order_relaxed);
    if (h - tail_cache_ >= N) {
      tail_cache_ = tail_.load(std::memory_order_acquire);
      if (h - tail_cache_ >= N) return false;
    }
    slots_[h & (N - 1)] = v;
    head_.store(h + 1, std::memory_order_release);
    return true;
  }

  [[nodiscard]] bool tryPop(T& out) {
    const std::uint64_t t = tail_.load(std::memory_order_relaxed);
    if (t == head_cache_) {
      head_cache_ = head_.load(std::memory_order_acquire);
      if (t == head_cache_) return false;
    }
    out = slots_[t & (N - 1)];
    tail_.store(t + 1, std::memory_order_release);
    return true;
  }

  static constexpr std::size_t capacity() { return N; }

 private:
  alignas(64) std::atomic<std::uint64_t> head_{0};  // written by the producer
  alignas(64) std::uint64_t tail_cache_ = 0;         // producer's copy of tail_
  alignas(64) std::atomic<std::uint64_t> tail_{0};  // written by the consumer
  alignas(64) std::uint64_t head_cache_ = 0;         // consumer's copy of head_
  alignas(64) std::array<T, N> slots_{};
};

}  // namespace pecman::onboard
