// CanRxLoop: the body of the onboard CAN receive thread.
//
// Design: run() blocks in epoll_wait on the bus fd and an eventfd; every
// readable event drains the bus and pushes {receive time, frame} into a
// lock-free SPSC ring owned by the caller (the control loop pops it each
// tick). stop() (any thread) writes the eventfd and run() returns. Receive
// time is CLOCK_MONOTONIC in seconds - the clock the control loop must use
// too. Nothing allocates after construction; a full ring drops the frame
// and counts it (dropped()). One run() at a time.
//
// Wake-up (RxWake): frames the consumer must act on before its next tick
// (the native EStop frame) are marked by the `urgent` predicate; after
// pushing a batch that held one, run() writes 1 to the `fd` eventfd (one
// non-blocking write(2)), so the control loop wakes at once instead of at
// its next period.
#pragma once

#include <atomic>
#include <cstdint>

#include "onboard/core/spsc_ring.hpp"
#include "onboard/drivers/can/can_bus.hpp"

namespace pecman::can_driver {

struct TimedFrame {
  double t = 0.0;  ///< CLOCK_MONOTONIC [s]
  can::CanFrame frame;
};

using RxRing = onboard::SpscRing<TimedFrame, 1024>;

/// Who to wake for which frames. fd < 0 or urgent == nullptr: nobody.
struct RxWake {
  int fd = -1;                                     ///< an eventfd owned by the caller
  bool (*urgent)(const can::CanFrame&) = nullptr;  ///< pure, called once per frame
};

/// CLOCK_MONOTONIC in seconds.
double monotonicSeconds();

class CanRxLoop {
 public:
  /// bus and ring must outlive the loop. Errors: epoll/eventfd creation.
  static core::Result<std::unique_ptr<CanRxLoop>> create(CanBus& bus, RxRing& ring,
                                                         RxWake wake = {});
  ~CanRxLoop();
  CanRxLoop(const CanRxLoop&) = delete;
  CanRxLoop& operator=(const CanRxLoop&) = delete;

  /// Receives until stop(). Returns false if epoll failed (errno in health).
  bool run();
  void stop();
  std::uint64_t received() const { return received_.load(std::memory_order_relaxed); }
  std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }
  std::uint64_t wakeups() const { return wakeups_.load(std::memory_order_relaxed); }

 private:
  CanRxLoop(CanBus& bus, RxRing& ring, RxWake wake, int epfd, int evfd);
  void drainBus();
  CanBus& bus_;
  RxRing& ring_;
  RxWake wake_;
  int epfd_;
  int evfd_;
  std::atomic<std::uint64_t> received_{0};
  std::atomic<std::uint64_t> dropped_{0};
  std::atomic<std::uint64_t> wakeups_{0};
};

}  // namespace pecman::can_driver
