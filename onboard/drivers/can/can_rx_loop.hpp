// CanRxLoop: the body of the onboard CAN receive thread.
//
// Design: run() blocks in epoll_wait on the bus fd and an eventfd; every
// readable event drains the bus and pushes {receive time, frame} into a
// lock-free SPSC ring owned by the caller (the control loop pops it each
// tick). stop() (any thread) writes the eventfd and run() returns. Receive
// time is CLOCK_MONOTONIC in seconds - the clock the control loop must use
// too. Nothing allocates after construction; a full ring drops the frame
// and counts it (dropped()). One run() at a time.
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

/// CLOCK_MONOTONIC in seconds.
double monotonicSeconds();

class CanRxLoop {
 public:
  /// bus and ring must outlive the loop. Errors: epoll/eventfd creation.
  static core::Result<std::unique_ptr<CanRxLoop>> create(CanBus& bus, RxRing& ring);
  ~CanRxLoop();
  CanRxLoop(const CanRxLoop&) = delete;
  CanRxLoop& operator=(const CanRxLoop&) = delete;

  /// Receives until stop(). Returns false if epoll failed (errno in health).
  bool run();
  void stop();
  std::uint64_t received() const { return received_.load(std::memory_order_relaxed); }
  std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }

 private:
  CanRxLoop(CanBus& bus, RxRing& ring, int epfd, int evfd);
  CanBus& bus_;
  RxRing& ring_;
  int epfd_;
  int evfd_;
  std::atomic<std::uint64_t> received_{0};
  std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace pecman::can_driver
