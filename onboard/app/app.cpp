#include "onboard/app/app.hpp"

#include <sys/mman.h>

#include <cerrno>
#include <cstring>
#include <mutex>
#include <sstream>

#include "cross/sd_notify.hpp"
#include "onboard/app/heap.hpp"

namespace pecman::onboard::app {
namespace {

std::mutex g_error_mutex;

struct Trampoline {
  OnboardApp* app;
  void (OnboardApp::*body)();
};
std::array<Trampoline, 4> g_trampolines;  // one app per process

// Frames the control loop must see before its next tick (native profile):
// EStop frames from other nodes, malformed ones included.
bool urgentNativeFrame(const can::CanFrame& f) {
  const EStopFrameKind k = classifyEStopFrame(f);
  return k != EStopFrameKind::kNotEStop && k != EStopFrameKind::kOwn;
}

void* threadMain(void* arg) {
  auto* t = static_cast<Trampoline*>(arg);
  (t->app->*(t->body))();
  return nullptr;
}

}  // namespace

OnboardApp::OnboardApp(const OnboardConfig& c, const Logger& log) : c_(c), log_(log), ch_(c_) {}

OnboardApp::~OnboardApp() {
  if (started_ > 0 && !stopping_.load()) {
    requestStop();
    (void)join();
  }
}

core::Result<std::unique_ptr<OnboardApp>> OnboardApp::create(const OnboardConfig& c, const Logger& log,
                                                             bool notify_systemd) {
  std::unique_ptr<OnboardApp> a(new OnboardApp(c, log));
  if (!a->ch_.wake.ok()) return core::makeError(std::string("eventfd: ") + std::strerror(errno));
  auto bus = can_driver::openCanBus(a->c_.can_bus);
  if (!bus) return core::makeError("can.bus: " + bus.error().message);
  a->bus_ = std::move(*bus);
  can_driver::RxWake wake;
  if (a->c_.control.motor.profile == can::Profile::kNative) {
    wake = can_driver::RxWake{a->ch_.wake.fd(), &urgentNativeFrame};
  }
  auto rx = can_driver::CanRxLoop::create(*a->bus_, a->ch_.can_rx, wake);
  if (!rx) return rx.error();
  a->rx_ = std::move(*rx);
  std::optional<std::chrono::microseconds> wd;
  if (notify_systemd) {
    auto w = cross::watchdogInterval();
    if (w) {
      wd = *w;
    } else {
      log.warn("systemd watchdog: %s (no keep-alives)", w.error().message.c_str());
    }
  }
  a->control_ = std::make_unique<ControlLoop>(a->c_, a->ch_, *a->bus_, wd, notify_systemd);
  // Before Cyclone's threads allocate their receive buffers (heap.hpp).
  if (!fixMmapThreshold()) log.warn("mallopt(M_MMAP_THRESHOLD) refused: RSS may grow with DDS traffic");
  dds::ParticipantOptions po;
  po.domain_id = a->c_.domain_id;
  po.config = a->c_.dds_config;
  auto sec = dds::securityOptionsFrom(a->c_.dds_security);
  if (!sec) return sec.error();
  po.security = *sec;
  auto pp = dds::Participant::create(po);
  if (!pp) return core::makeError("DDS participant: " + pp.error().message);
  a->pp_.emplace(std::move(*pp));
  auto d = DdsNode::create(a->c_, *a->pp_, a->ch_, log);
  if (!d) return d.error();
  a->dds_ = std::move(*d);
  auto p = PerceptionNode::create(a->c_, *a->pp_, a->ch_, log);
  if (!p) return p.error();
  a->perception_ = std::move(*p);
  if (a->c_.lock_memory && ::mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    log.warn("threads.lock_memory: mlockall failed: %s (continuing unlocked)", std::strerror(errno));
  }
  return a;
}

core::Result<void> OnboardApp::start() {
  const bool rt = c_.realtime != Realtime::kOff;
  const ThreadSpec kThreads[] = {
      {"pecman-canrx", &OnboardApp::runCanRx, rt, c_.can_rx_priority, 256 * 1024},
      {"pecman-ctrl", &OnboardApp::runControl, rt, c_.control_priority, 256 * 1024},
      {"pecman-dds", &OnboardApp::runDds, false, 0, 1024 * 1024},
      {"pecman-percept", &OnboardApp::runPerception, false, 0, 1024 * 1024},
  };
  for (const ThreadSpec& s : kThreads) {
    g_trampolines[started_] = Trampoline{this, s.body};
    pthread_attr_t attr;
    pthread_attr_init(&attr);
    pthread_attr_setstacksize(&attr, s.stack);
    int rc = EPERM;
    if (s.realtime) {
      sched_param sp{};
      sp.sched_priority = s.priority;
      pthread_attr_setinheritsched(&attr, PTHREAD_EXPLICIT_SCHED);
      pthread_attr_setschedpolicy(&attr, SCHED_FIFO);
      pthread_attr_setschedparam(&attr, &sp);
      rc = pthread_create(&threads_[started_], &attr, threadMain, &g_trampolines[started_]);
      if (rc == EPERM && c_.realtime == Realtime::kAuto) {
        log_.info("%s: no permission for SCHED_FIFO %d, running SCHED_OTHER (threads.realtime: auto)",
                  s.name, s.priority);
        pthread_attr_setinheritsched(&attr, PTHREAD_INHERIT_SCHED);
      }
    }
    if (!s.realtime || (rc == EPERM && c_.realtime == Realtime::kAuto)) {
      rc = pthread_create(&threads_[started_], &attr, threadMain, &g_trampolines[started_]);
    }
    pthread_attr_destroy(&attr);
    if (rc != 0) {
      requestStop();
      (void)join();
      return core::makeError(std::string("starting thread ") + s.name + ": " + std::strerror(rc) +
                             (s.realtime ? " (SCHED_FIFO; set threads.realtime: auto or off)" : ""));
    }
    pthread_setname_np(threads_[started_], s.name);
    ++started_;
  }
  return {};
}

void OnboardApp::fail(const char* thread, const std::string& what) {
  {
    std::lock_guard<std::mutex> lock(g_error_mutex);
    if (first_error_.empty()) first_error_ = std::string(thread) + ": " + what;
  }
  log_.error("%s: %s", thread, what.c_str());
  failed_.store(true);
  requestStop();
}

void OnboardApp::runCanRx() {
  if (!rx_->run()) fail("pecman-canrx", std::string("epoll_wait: ") + std::strerror(errno));
}

void OnboardApp::runControl() {
  if (auto r = control_->run(); !r) fail("pecman-ctrl", r.error().message);
}

void OnboardApp::runDds() {
  if (auto r = dds_->run(); !r) fail("pecman-dds", r.error().message);
}

void OnboardApp::runPerception() {
  if (auto r = perception_->run(); !r) fail("pecman-percept", r.error().message);
}

void OnboardApp::requestStop() {
  stopping_.store(true);
  control_->stop();
  rx_->stop();
  dds_->requestStop();
  perception_->requestStop();
}

core::Result<void> OnboardApp::join() {
  for (std::size_t i = 0; i < started_; ++i) pthread_join(threads_[i], nullptr);
  started_ = 0;
  std::lock_guard<std::mutex> lock(g_error_mutex);
  if (!first_error_.empty()) return core::makeError(first_error_);
  return {};
}

std::string OnboardApp::summary() const {
  const LoopStats& s = control_->stats();
  const PerceptionStats& p = perception_->stats();
  const can_driver::BusHealth h = bus_->health();
  const DdsNode::Rejected bad = dds_->rejected();
  std::ostringstream o;
  o << "stats ticks=" << s.ticks << " event_steps=" << s.event_steps << " overruns=" << s.overruns
    << " estops=" << s.estops << " can_tx=" << h.tx_frames << " can_rx=" << h.rx_frames
    << " can_tx_errors=" << s.can_tx_errors << " rx_dropped=" << rx_->dropped()
    << " heartbeats=" << dds_->heartbeatsSent() << " scans=" << p.scans << " maps=" << p.maps
    << " walls=" << p.walls << " obstacle_msgs=" << p.obstacle_msgs << "\n"
    << "stats rejected plans=" << bad.plans << " poses=" << bad.poses << " coord=" << bad.coord
    << " central_beats=" << bad.central << " scans=" << perception_->rejectedScans()
    << " maps=" << perception_->rejectedMaps() << "\n"
    << "stats loop_lateness " << s.lateness.summary() << "\n"
    << "stats loop_period_error " << s.period_error.summary() << "\n"
    << "stats loop_step_time " << s.step_time.summary() << "\n"
    << "stats estop_latency " << s.estop_latency.summary();
  return o.str();
}

}  // namespace pecman::onboard::app
