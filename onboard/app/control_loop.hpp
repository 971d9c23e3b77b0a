// ControlLoop: the body of the onboard control thread.
//
// Design: epoll over a timerfd (CLOCK_MONOTONIC, absolute deadlines) and
// the channels' wake eventfd. The timer fires at the next periodic tick
// (control.rate_hz, default 50 Hz) or, if earlier, just after the moment a
// fresh source would go stale (ControlCore::nextDeadline + 100 us), so a
// lost central heartbeat trips the e-stop when its timeout expires, not up
// to one period later. Each wake drains every channel into the ControlCore
// (CAN frames, plan, pose, coord, scan, obstacles, heartbeat, /estop
// events, reset requests). A periodic tick always steps and sends its
// frames; between ticks the loop steps only when the inputs would trip an
// e-stop that is not active yet, start a controlled stop, or bring its
// scale to zero (ControlCore::wantsEventStep; event step: the frames go out
// at once). Missed ticks are skipped and counted (overruns), never
// caught up in a burst.
//
// Reset (documented in docs/ONBOARD.md): a request (/<robot>/estop false,
// SIGUSR1) stays pending for reset_window; it acts at the first tick at
// which every source has been clear for reset_clear_time (motor faults are
// cleared by the reset frames themselves). A request with nothing latched is
// a no-op.
//
// Real time: after construction nothing allocates; the loop only makes
// syscalls that do not block (epoll_wait, timerfd_settime, read, sends on
// a non-blocking bus, sd_notify's datagram). Time is CLOCK_MONOTONIC [s].
// Thread safety: run() on one thread; stop() from any; stats() only after
// run() returned.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <optional>

#include "onboard/app/channels.hpp"
#include "onboard/app/config.hpp"
#include "onboard/app/stats.hpp"
#include "onboard/core/control_core.hpp"
#include "onboard/drivers/can/can_bus.hpp"
#include "shared/core/result.hpp"

namespace pecman::onboard::app {

struct LoopStats {
  Histogram lateness;       ///< periodic tick: wake time - scheduled time
  Histogram period_error;   ///< |interval between periodic ticks - period|
  Histogram estop_latency;  ///< trigger -> zero-velocity frames handed to the bus
  Histogram step_time;      ///< drain + step + send, per periodic tick
  std::uint64_t ticks = 0;
  std::uint64_t event_steps = 0;
  std::uint64_t overruns = 0;
  std::uint64_t can_tx_errors = 0;
  std::uint64_t estops = 0;
};

class ControlLoop {
 public:
  /// watchdog: systemd's WatchdogSec (nullopt: none); keep-alives are sent
  /// every half of it. notify_ready: send READY=1 after the first tick.
  ControlLoop(const OnboardConfig& c, Channels& ch, can_driver::CanBus& bus,
              std::optional<std::chrono::microseconds> watchdog, bool notify_ready);
  ~ControlLoop();
  ControlLoop(const ControlLoop&) = delete;
  ControlLoop& operator=(const ControlLoop&) = delete;

  /// Runs until stop(). On the way out one final step with the e-stop
  /// asserted commands zero velocity. Errors: timerfd/epoll set-up.
  core::Result<void> run();
  void stop();

  const LoopStats& stats() const { return stats_; }
  const ControlCore& core() const { return core_; }

 private:
  void drain(double now);
  void step(double now, bool periodic);
  void handleReset(double now);
  void afterStep(double now, double sent);
  double triggerTime(std::uint32_t reason, double tick) const;
  void watchdog(double now);
  bool armTimer(double wake);

  const OnboardConfig& c_;
  Channels& ch_;
  can_driver::CanBus& bus_;
  ControlCore core_;
  LoopStats stats_;
  std::atomic<bool> stop_{false};
  int tfd_ = -1;
  int epfd_ = -1;
  double period_;
  // watchdog / readiness
  double wd_period_ = 0.0;  // 0 = none
  double next_wd_ = 0.0;
  bool notify_ready_;
  bool ready_sent_ = false;
  // inputs bookkeeping
  double last_central_ = kNever;
  std::uint32_t resets_seen_ = 0;
  double scan_t_ = kNever;
  double obstacles_t_ = kNever;
  // reset state
  bool reset_pending_ = false;
  double reset_since_ = kNever;
  double clear_since_ = kNever;
  bool prev_latched_ = false;
  // periodic bookkeeping
  double last_tick_ = kNever;
  StatusSnapshot snap_;
};

}  // namespace pecman::onboard::app
