// Channels: every lock-free hand-over between the onboard threads, created
// (and fully preallocated) before any thread starts.
//
//   writer thread   -> reader thread   what
//   dds             -> control         plan, pose, coord (Mailbox: latest wins),
//                                      central heartbeat time (atomic),
//                                      /<robot>/estop events (SpscRing: none lost)
//   dds             -> perception      pose (its own Mailbox)
//   perception      -> control         scan (stop-zone check), obstacles
//   can-rx          -> control         received frames (RxRing, SpscRing)
//   control         -> dds             StatusSnapshot after every tick
//   main (signals)  -> control         reset requests (atomic counter)
// Writers that want the control loop to react before its next tick
// (/estop, scans, obstacles, and can-rx for EStop frames from other nodes)
// also poke `wake` (an eventfd; one write(2), never blocks).
#pragma once

#include <atomic>
#include <cstdint>

#include "onboard/app/config.hpp"
#include "onboard/app/mailbox.hpp"
#include "onboard/app/slots.hpp"
#include "onboard/core/spsc_ring.hpp"
#include "onboard/drivers/can/can_rx_loop.hpp"

namespace pecman::onboard::app {

/// An eventfd used as a wake-up counter. notify() from any thread.
class WakeFd {
 public:
  WakeFd();
  ~WakeFd();
  WakeFd(const WakeFd&) = delete;
  WakeFd& operator=(const WakeFd&) = delete;
  bool ok() const { return fd_ >= 0; }
  int fd() const { return fd_; }
  void notify() const;
  /// Clears pending notifications (non-blocking).
  void drain() const;

 private:
  int fd_;
};

struct Channels {
  explicit Channels(const OnboardConfig& c);

  Mailbox<PlanSlot> plan;
  Mailbox<PoseSlot> pose;
  Mailbox<PoseSlot> perception_pose;
  Mailbox<CoordSlot> coord;
  Mailbox<ScanSlot> scan;
  Mailbox<ObstacleSlot> obstacles;
  std::atomic<double> central_t{kNever};
  SpscRing<ExternalEvent, 64> external;
  std::atomic<std::uint32_t> reset_requests{0};
  Mailbox<StatusSnapshot> status;
  can_driver::RxRing can_rx;
  WakeFd wake;
  std::atomic<std::uint64_t> external_dropped{0};
};

}  // namespace pecman::onboard::app
