// Mailbox<T>: latest-value handover from one writer thread to one reader
// thread (a triple buffer).
//
// Design: three preallocated slots. The writer fills back() and publish()es
// it (one atomic exchange with the shared "middle" index, marked fresh);
// the reader's refresh() swaps a fresh middle into its front slot (one
// exchange) and reads front(). Neither side ever waits, blocks or
// allocates; the writer may publish faster than the reader reads (older
// values are overwritten: latest wins, which is what pose, plan, scan and
// state snapshots want). T is copied three times at construction from a
// prototype; prepare each slot with initSlots() (std::vector copies do not keep
// capacity), fill it within capacity and nothing allocates afterwards.
// Exactly one writer thread (back/publish) and one reader thread
// (refresh/front); acquire/release orders the slot contents.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>

namespace pecman::onboard::app {

template <class T>
class Mailbox {
 public:
  explicit Mailbox(const T& prototype = T{}) : slots_{prototype, prototype, prototype} {}
  Mailbox(const Mailbox&) = delete;
  Mailbox& operator=(const Mailbox&) = delete;

  /// Writer: the slot to fill (its previous contents are an older value).
  T& back() { return slots_[back_]; }
  /// Writer: makes back() the newest value.
  void publish() {
    const unsigned prev = middle_.exchange(back_ | kFresh, std::memory_order_acq_rel);
    back_ = prev & kIndex;
    published_.fetch_add(1, std::memory_order_relaxed);
  }

  /// Reader: true if a newer value than front() was published (and front()
  /// now holds it).
  bool refresh() {
    if ((middle_.load(std::memory_order_acquire) & kFresh) == 0) return false;
    const unsigned prev = middle_.exchange(front_, std::memory_order_acq_rel);
    front_ = prev & kIndex;
    return true;
  }
  /// Reader: the newest value seen by the last refresh() (initially the prototype).
  const T& front() const { return slots_[front_]; }
  T& frontMutable() { return slots_[front_]; }

  /// Start-up only (before the threads run): f(T&) for each of the three
  /// slots, e.g. to reserve capacity (copying a T does not copy capacity).
  template <class F>
  void initSlots(F f) {
    for (T& s : slots_) f(s);
  }

  /// Number of publish() calls so far (any thread; statistics only).
  std::uint64_t published() const { return published_.load(std::memory_order_relaxed); }

 private:
  static constexpr unsigned kFresh = 4;
  static constexpr unsigned kIndex = 3;
  std::array<T, 3> slots_;
  alignas(64) std::atomic<unsigned> middle_{1};
  alignas(64) unsigned back_ = 0;   // writer only
  alignas(64) unsigned front_ = 2;  // reader only
  alignas(64) std::atomic<std::uint64_t> published_{0};
};

}  // namespace pecman::onboard::app
