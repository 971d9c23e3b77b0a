#include "onboard/app/control_loop.hpp"

#include <sys/epoll.h>
#include <sys/timerfd.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <string>

#include "cross/sd_notify.hpp"

namespace pecman::onboard::app {
namespace {

constexpr double kDeadlineMargin = 100e-6;  // [s] wake this long after a timeout expires

timespec toTimespec(double t) {
  timespec ts;
  double s = std::floor(t);
  ts.tv_sec = static_cast<time_t>(s);
  ts.tv_nsec = static_cast<long>((t - s) * 1e9);
  if (ts.tv_nsec >= 1000000000L) {
    ++ts.tv_sec;
    ts.tv_nsec -= 1000000000L;
  }
  return ts;
}

}  // namespace

ControlLoop::ControlLoop(const OnboardConfig& c, Channels& ch, can_driver::CanBus& bus,
                         std::optional<std::chrono::microseconds> watchdog, bool notify_ready)
    : c_(c), ch_(ch), bus_(bus), core_(c.control), period_(1.0 / c.control.rate_hz),
      notify_ready_(notify_ready) {
  if (watchdog && watchdog->count() > 0) wd_period_ = 0.5e-6 * static_cast<double>(watchdog->count());
}

ControlLoop::~ControlLoop() {
  if (tfd_ >= 0) ::close(tfd_);
  if (epfd_ >= 0) ::close(epfd_);
}

void ControlLoop::stop() {
  stop_.store(true, std::memory_order_release);
  ch_.wake.notify();
}

bool ControlLoop::armTimer(double wake) {
  itimerspec its{};
  its.it_value = toTimespec(wake);
  return ::timerfd_settime(tfd_, TFD_TIMER_ABSTIME, &its, nullptr) == 0;
}

core::Result<void> ControlLoop::run() {
  tfd_ = ::timerfd_create(CLOCK_MONOTONIC, TFD_CLOEXEC | TFD_NONBLOCK);
  epfd_ = ::epoll_create1(EPOLL_CLOEXEC);
  if (tfd_ < 0 || epfd_ < 0) return core::makeError(std::string("control loop: timerfd/epoll: ") + std::strerror(errno));
  for (int fd : {tfd_, ch_.wake.fd()}) {
    epoll_event ev{};
    ev.events = EPOLLIN;
    ev.data.fd = fd;
    if (::epoll_ctl(epfd_, EPOLL_CTL_ADD, fd, &ev) < 0) {
      return core::makeError(std::string("control loop: epoll_ctl: ") + std::strerror(errno));
    }
  }
  double next_tick = can_driver::monotonicSeconds() + period_;
  double wake = next_tick;
  while (!stop_.load(std::memory_order_acquire)) {
    if (!armTimer(wake)) return core::makeError(std::string("control loop: timerfd_settime: ") + std::strerror(errno));
    epoll_event evs[2];
    const int n = ::epoll_wait(epfd_, evs, 2, -1);
    if (n < 0 && errno != EINTR) return core::makeError(std::string("control loop: epoll_wait: ") + std::strerror(errno));
    const double now = can_driver::monotonicSeconds();
    for (int i = 0; i < n; ++i) {
      if (evs[i].data.fd == ch_.wake.fd()) {
        ch_.wake.drain();
      } else {
        std::uint64_t expirations;
        [[maybe_unused]] const ssize_t r = ::read(tfd_, &expirations, sizeof expirations);
      }
    }
    if (stop_.load(std::memory_order_acquire)) break;
    drain(now);
    if (now >= next_tick) {
      stats_.lateness.add(now - next_tick);
      if (std::isfinite(last_tick_)) stats_.period_error.add(std::abs(now - last_tick_ - period_));
      last_tick_ = now;
      step(now, true);
      stats_.step_time.add(can_driver::monotonicSeconds() - now);
      next_tick += period_;
      if (next_tick <= now) {  // late by more than a period: skip, do not burst
        const double missed = std::floor((now - next_tick) / period_) + 1.0;
        stats_.overruns += static_cast<std::uint64_t>(missed);
        next_tick += missed * period_;
      }
      watchdog(now);
    } else if (core_.wantsEventStep(now)) {
      step(now, false);  // an e-stop or a harder stop between ticks: act now
    }
    wake = std::min(next_tick, core_.nextDeadline(now) + kDeadlineMargin);
  }
  // Leaving: command zero velocity (native: EStop assert) one last time.
  const double t_exit = can_driver::monotonicSeconds();
  core_.setExternalEStop(t_exit, true);
  const auto& out = core_.step(t_exit);
  for (const can::CanFrame& f : out.frames) (void)bus_.send(f);
  return {};
}

void ControlLoop::drain(double now) {
  can_driver::TimedFrame tf;
  while (ch_.can_rx.tryPop(tf)) core_.onCanFrame(tf.t, tf.frame);
  if (ch_.plan.refresh()) {
    const PlanSlot& p = ch_.plan.front();
    (void)core_.onPlan(p.t, p.points);  // same capacity as the follower: cannot fail on size
  }
  if (ch_.pose.refresh()) core_.onPose(ch_.pose.front().t, ch_.pose.front().pose);
  if (ch_.coord.refresh()) core_.onCoord(ch_.coord.front().t, ch_.coord.front().cmd);
  if (ch_.scan.refresh()) {
    scan_t_ = ch_.scan.front().t;
    core_.onScan(scan_t_, ch_.scan.front().scan);
  }
  if (ch_.obstacles.refresh()) {
    obstacles_t_ = ch_.obstacles.front().t;
    core_.onObstacles(obstacles_t_, ch_.obstacles.front().obstacles);
  }
  const double central = ch_.central_t.load(std::memory_order_acquire);
  if (central != last_central_) {
    last_central_ = central;
    core_.onCentralHeartbeat(central);
  }
  ExternalEvent e;
  while (ch_.external.tryPop(e)) {
    // Edge-latched in the core: a true followed by a false in the same drain
    // still latches at the event step after drain().
    core_.setExternalEStop(e.t, e.active);
    if (!e.active) {
      reset_pending_ = true;
      reset_since_ = now;
      ++snap_.reset_requests;
    }
  }
  const std::uint32_t resets = ch_.reset_requests.load(std::memory_order_acquire);
  if (resets != resets_seen_) {
    resets_seen_ = resets;
    reset_pending_ = true;
    reset_since_ = now;
    ++snap_.reset_requests;
  }
}

namespace {

// What keeps a reset from acting: every latching source that still holds and
// a late central or motor-controller heartbeat. Not a motor fault (the reset
// frames clear it), not an occupied stop zone and not a stale plan: those
// stops do not latch and stay in force after the reset (a robot latched
// beside a wall or a person would otherwise never be reset, since it cannot
// move while latched, and a restarted central may plan its first trees only
// after the reset).
std::uint32_t resetBlockers(const EStopState& st) {
  constexpr std::uint32_t kNotBlocking = kZoneReasons | kReasonPlanStale;
  return (st.current | (st.stopping & ~kNotBlocking)) & ~static_cast<std::uint32_t>(kReasonMotorFault);
}

}  // namespace

void ControlLoop::handleReset(double now) {
  if (!reset_pending_) return;
  const EStopState& st = core_.last().estop;
  const std::uint32_t current = resetBlockers(st);
  if (!st.latched) {
    snap_.reset = ResetResult::kNotLatched;
    reset_pending_ = false;
  } else if (now - reset_since_ > c_.reset_window) {
    snap_.reset = ResetResult::kExpired;
    snap_.reset_blocking = current != 0 ? current : core_.pendingReasons(now);
    reset_pending_ = false;
  } else if (std::isfinite(clear_since_) && now - clear_since_ >= c_.reset_clear_time) {
    const std::uint32_t blocking = core_.requestReset(now);
    snap_.reset_blocking = blocking;
    snap_.reset = blocking == 0 ? ResetResult::kDone : ResetResult::kPending;
    if (blocking == 0) reset_pending_ = false;
  } else {
    snap_.reset = ResetResult::kPending;
    snap_.reset_blocking = current;
  }
}

void ControlLoop::step(double now, bool periodic) {
  const can_driver::BusHealth h = bus_.health();
  core_.setBusState(h.down, h.bus_off);
  if (periodic) handleReset(now);
  const TickOutput& out = core_.step(now);
  for (const can::CanFrame& f : out.frames) {
    if (bus_.send(f) != can_driver::SendStatus::kOk) ++stats_.can_tx_errors;
  }
  if (periodic) {
    ++stats_.ticks;
  } else {
    ++stats_.event_steps;
  }
  afterStep(now, can_driver::monotonicSeconds());
}

double ControlLoop::triggerTime(std::uint32_t reason, double tick) const {
  const SupervisorInputs in = core_.supervisorInputs();
  const SupervisorParams& sp = c_.control.supervisor;
  const auto due = [&](double stamp, double timeout) {
    return std::isfinite(stamp) ? stamp + timeout : tick;
  };
  switch (reason) {
    case kReasonCentralLost: return due(in.central_t, sp.central_grace);
    case kReasonPoseStale: return due(in.pose_t, sp.pose_grace);
    case kReasonMotorLost: return due(in.motor_t, sp.motor_grace);
    case kReasonExternal: {  // arrival of the topic sample or CAN frame that asserted
      const double at = core_.external().triggerTime();
      return std::isfinite(at) ? at : tick;
    }
    case kReasonScanInZone: return std::isfinite(scan_t_) ? scan_t_ : tick;
    case kReasonObstacleInZone: return std::isfinite(obstacles_t_) ? obstacles_t_ : tick;
    default: return tick;  // bus down/off, motor fault: from detection
  }
}

void ControlLoop::afterStep(double now, double sent) {
  const TickOutput& out = core_.last();
  const EStopState& st = out.estop;
  if (st.latched && !prev_latched_) {
    const double lat = sent - triggerTime(st.first_reason, now);
    stats_.estop_latency.add(lat);
    ++stats_.estops;
    snap_.last_estop_latency = lat;
  }
  prev_latched_ = st.latched;
  if (resetBlockers(st) == 0) {
    if (!std::isfinite(clear_since_)) clear_since_ = now;
  } else {
    clear_since_ = kNever;
  }
  snap_.ticks = stats_.ticks;
  snap_.t = now;
  snap_.estop = st;
  snap_.follow = out.follow.status;
  snap_.cmd = out.cmd;
  snap_.wheels = out.wheels;
  snap_.motor_running = core_.motor().running;
  snap_.motor_fault_code = core_.motor().fault_code;
  snap_.overruns = stats_.overruns;
  snap_.can_tx_errors = stats_.can_tx_errors;
  snap_.event_steps = stats_.event_steps;
  snap_.can_estop_malformed = core_.external().malformedFrames();
  snap_.last_malformed_estop = core_.external().lastMalformed();
  ch_.status.back() = snap_;  // trivially copyable: no allocation
  ch_.status.publish();
}

void ControlLoop::watchdog(double now) {
  if (notify_ready_ && !ready_sent_) {
    (void)cross::sdNotify("READY=1");
    ready_sent_ = true;
  }
  if (wd_period_ > 0.0 && !(now < next_wd_)) {
    (void)cross::sdNotify("WATCHDOG=1");
    next_wd_ = now + wd_period_;
  }
}

}  // namespace pecman::onboard::app
