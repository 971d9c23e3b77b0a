// OnboardApp: wires config, CAN bus, DDS and the four threads of
// pecman-onboard together.
//
// Threads (declared once, in kThreads in app.cpp):
//
//   name            body                   scheduling                 wakes on
//   pecman-canrx    CanRxLoop::run         SCHED_FIFO can_rx_priority  epoll: bus fd, stop eventfd
//   pecman-ctrl     ControlLoop::run       SCHED_FIFO control_priority timerfd (abs. deadlines), wake eventfd
//   pecman-dds      DdsNode::run           SCHED_OTHER                 waitset (5 readers), publish deadline
//   pecman-percept  PerceptionNode::run    SCHED_OTHER                 waitset (scan, map)
//
// (SCHED_FIFO only with threads.realtime on/auto and the privilege; auto
// falls back to SCHED_OTHER with a log line.) The main thread only waits
// for signals (SIGINT/SIGTERM: stop; SIGUSR1: reset request), which every
// thread blocks. create() allocates everything: config-sized channels,
// ControlCore, tracker, DDS endpoints and outgoing samples; start() only
// spawns threads. stop() wakes all four at once (eventfds, guard
// conditions); join() returns when they have finished, normally within a
// few milliseconds.
#pragma once

#include <pthread.h>

#include <array>
#include <atomic>
#include <memory>
#include <optional>
#include <string>

#include "onboard/app/channels.hpp"
#include "onboard/app/config.hpp"
#include "onboard/app/control_loop.hpp"
#include "onboard/app/dds_node.hpp"
#include "onboard/app/log.hpp"
#include "onboard/drivers/can/can_bus.hpp"
#include "onboard/drivers/can/can_rx_loop.hpp"
#include "shared/msg/dds/participant.hpp"

namespace pecman::onboard::app {

class OnboardApp {
 public:
  /// notify_systemd: READY=1 after the first control tick, WATCHDOG=1 from it.
  static core::Result<std::unique_ptr<OnboardApp>> create(const OnboardConfig& c, const Logger& log,
                                                          bool notify_systemd = true);
  ~OnboardApp();
  OnboardApp(const OnboardApp&) = delete;
  OnboardApp& operator=(const OnboardApp&) = delete;

  /// Spawns the threads. Error if one cannot be created or (realtime: on)
  /// cannot get its priority; then nothing keeps running.
  core::Result<void> start();
  /// Any thread except a signal handler.
  void requestStop();
  void requestReset() { ch_.reset_requests.fetch_add(1, std::memory_order_acq_rel); }
  /// Waits for every thread; returns the first thread error, if any.
  core::Result<void> join();

  /// After join(): measurements for the exit summary.
  std::string summary() const;
  const LoopStats& loopStats() const { return control_->stats(); }

  struct ThreadSpec {
    const char* name;
    void (OnboardApp::*body)();
    bool realtime;
    int priority;
    std::size_t stack;
  };

 private:
  OnboardApp(const OnboardConfig& c, const Logger& log);
  void runCanRx();
  void runControl();
  void runDds();
  void runPerception();
  void fail(const char* thread, const std::string& what);

  OnboardConfig c_;
  const Logger& log_;
  Channels ch_;
  std::unique_ptr<can_driver::CanBus> bus_;
  std::unique_ptr<can_driver::CanRxLoop> rx_;
  std::unique_ptr<ControlLoop> control_;
  std::optional<dds::Participant> pp_;
  std::unique_ptr<DdsNode> dds_;
  std::unique_ptr<PerceptionNode> perception_;
  std::array<pthread_t, 4> threads_{};
  std::size_t started_ = 0;
  std::atomic<bool> failed_{false};
  std::string first_error_;
  std::atomic<bool> stopping_{false};
};

}  // namespace pecman::onboard::app
