// ControlLoop (the control thread body) against an in-memory CAN bus:
// periodic commands, event-driven e-stops (external, timeout deadline),
// the reset rules, bus-down, shutdown, and no allocation while running.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <thread>
#include <vector>

#include <sys/eventfd.h>
#include <unistd.h>

#include "onboard/app/control_loop.hpp"
#include "tests/unit/perception/alloc_counter.hpp"

namespace pecman::onboard::app {
namespace {

namespace native = can::native;
using can_driver::monotonicSeconds;

// Records sent frames into a preallocated array (no allocation in send()).
class FakeBus final : public can_driver::CanBus {
 public:
  struct Sent {
    double t;
    can::CanFrame f;
  };
  FakeBus() : fd_(::eventfd(0, EFD_NONBLOCK)) {}
  ~FakeBus() override { ::close(fd_); }
  can_driver::SendStatus send(const can::CanFrame& f) override {
    if (down.load()) {
      health_down_ = true;
      return can_driver::SendStatus::kBusDown;
    }
    health_down_ = false;
    const std::size_t i = n_.load(std::memory_order_relaxed);
    if (i < sent_.size()) {
      sent_[i] = Sent{monotonicSeconds(), f};
      n_.store(i + 1, std::memory_order_release);
    }
    return can_driver::SendStatus::kOk;
  }
  can_driver::RecvStatus receive(can::CanFrame&) override { return can_driver::RecvStatus::kEmpty; }
  int fd() const override { return fd_; }
  can_driver::BusHealth health() const override {
    can_driver::BusHealth h;
    h.down = health_down_.load();
    return h;
  }
  const std::string& spec() const override { return spec_; }
  std::size_t count() const { return n_.load(std::memory_order_acquire); }
  const Sent& at(std::size_t i) const { return sent_[i]; }
  std::atomic<bool> down{false};

 private:
  int fd_;
  std::string spec_ = "fake:";
  std::array<Sent, 1 << 16> sent_{};
  std::atomic<std::size_t> n_{0};
  std::atomic<bool> health_down_{false};
};

class ControlLoopTest : public ::testing::Test {
 protected:
  ControlLoopTest() : cfg_(makeConfig()), ch_(cfg_), loop_(cfg_, ch_, bus_, std::nullopt, false) {
    for (int i = 0; i <= 100; ++i) path_.emplace_back(0.2 * i, 0.0);
  }
  static OnboardConfig makeConfig() {
    auto c = parseConfig("threads: {realtime: off}\n", "test");
    EXPECT_TRUE(c.ok());
    return *c;
  }
  ~ControlLoopTest() override {
    loop_.stop();
    if (thread_.joinable()) thread_.join();
  }
  void start() {
    thread_ = std::thread([this] { ok_ = loop_.run().ok(); });
  }
  // Feeds every source once (as the DDS and CAN threads would). Allocation-free.
  void feed(bool heartbeat = true) {
    const double t = monotonicSeconds();
    PlanSlot& p = ch_.plan.back();
    p.t = t;
    p.points.assign(path_.begin(), path_.end());
    ch_.plan.publish();
    ch_.pose.back() = PoseSlot{t, core::Pose2{}};
    ch_.pose.publish();
    if (heartbeat) ch_.central_t.store(t);
    can_driver::TimedFrame tf{t, native::encode(native::Heartbeat{1, native::NodeState::kRunning, native::FaultCode::kNone, 0, 0})};
    (void)ch_.can_rx.tryPush(tf);
  }
  // Runs feed() every 20 ms for `s` seconds (heartbeat optional).
  void feedFor(double s, bool heartbeat = true) {
    const double end = monotonicSeconds() + s;
    while (monotonicSeconds() < end) {
      feed(heartbeat);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  // Runs the loop, drives a little, then latches it with an external e-stop.
  void startLatchedByExternal() {
    start();
    feedFor(0.6);
    ASSERT_TRUE(ch_.external.tryPush(ExternalEvent{monotonicSeconds(), true}));
    ch_.wake.notify();
    feedFor(0.3);
  }
  StatusSnapshot status() {
    (void)ch_.status.refresh();
    return ch_.status.front();
  }
  // Index of the first EStop(assert) frame at or after `from`.
  std::size_t firstEStop(std::size_t from) const {
    for (std::size_t i = from; i < bus_.count(); ++i) {
      const auto e = native::decodeEStop(bus_.at(i).f);
      if (e && e->active) return i;
    }
    return bus_.count();
  }
  // After an external e-stop at or after `mark`: an EStop frame, no velocity
  // after it, latched for "external", taken in an event step (not at the
  // next tick). Returns the index of the EStop frame (count() if none).
  std::size_t expectExternalLatch(std::size_t mark, const char* what) {
    const std::size_t e = firstEStop(mark);
    EXPECT_LT(e, bus_.count()) << "no EStop frame after " << what;
    if (e >= bus_.count()) return e;
    EXPECT_EQ(forwardCommands(e), 0u) << "velocity commanded after the e-stop";
    const StatusSnapshot s = status();
    EXPECT_TRUE(s.estop.latched);
    EXPECT_EQ(s.estop.first_reason, static_cast<std::uint32_t>(kReasonExternal));
    EXPECT_GE(loop_.stats().event_steps, 1u);
    return e;
  }
  std::size_t forwardCommands(std::size_t from) const {
    std::size_t n = 0;
    for (std::size_t i = from; i < bus_.count(); ++i) {
      const auto w = native::decodeWheelCommand(bus_.at(i).f);
      if (w && w->mode == 1 && w->left > 0.1 && w->right > 0.1) ++n;
    }
    return n;
  }

  OnboardConfig cfg_;
  Channels ch_;
  FakeBus bus_;
  ControlLoop loop_;
  std::vector<core::Vec2> path_;
  std::thread thread_;
  std::atomic<bool> ok_{false};
};

TEST_F(ControlLoopTest, DrivesAtTheConfiguredRate) {
  start();
  feedFor(1.0);
  const StatusSnapshot s = status();
  EXPECT_FALSE(s.estop.active) << s.estop.text.data();
  EXPECT_GT(forwardCommands(0), 10u);
  loop_.stop();
  thread_.join();
  EXPECT_TRUE(ok_);
  const LoopStats& st = loop_.stats();
  EXPECT_GE(st.ticks, 35u);  // 50 Hz for 1 s (loose: shared CI cores)
  EXPECT_LE(st.ticks, 55u);
  std::printf("ticks %llu lateness %s\n", static_cast<unsigned long long>(st.ticks), st.lateness.summary().c_str());
}

TEST_F(ControlLoopTest, ExternalEStopStepsAtOnceAndStaysLatched) {
  start();
  feedFor(0.6);
  ASSERT_GT(forwardCommands(0), 0u);
  const std::size_t mark = bus_.count();
  const double t0 = monotonicSeconds();
  ASSERT_TRUE(ch_.external.tryPush(ExternalEvent{t0, true}));
  ch_.wake.notify();
  feedFor(0.5);
  const std::size_t e = expectExternalLatch(mark, "/estop true");
  ASSERT_LT(e, bus_.count());
  std::printf("external -> EStop frame %.3f ms\n", (bus_.at(e).t - t0) * 1e3);
}

TEST_F(ControlLoopTest, TrueThenFalseInOneDrainStillLatches) {
  start();
  feedFor(0.6);
  const double t = monotonicSeconds();
  ASSERT_TRUE(ch_.external.tryPush(ExternalEvent{t, true}));
  ASSERT_TRUE(ch_.external.tryPush(ExternalEvent{t, false}));
  ch_.wake.notify();
  feedFor(0.1);
  const StatusSnapshot s = status();
  EXPECT_EQ(s.estop.first_reason, static_cast<std::uint32_t>(kReasonExternal));
  EXPECT_GE(s.reset_requests, 1u);
}

// Issue 14 item 1 through the loop: an EStop assert and release from
// another node, both in the ring before the loop wakes (the CAN receive
// thread pokes `wake`), latch at once; the logged latency runs from the
// frame's arrival to the EStop frame on the bus.
TEST_F(ControlLoopTest, CanEStopAssertThenReleaseInOnePeriodLatchesAtOnce) {
  start();
  feedFor(0.6);
  ASSERT_GT(forwardCommands(0), 0u);
  const std::size_t mark = bus_.count();
  const double t0 = monotonicSeconds();
  ASSERT_TRUE(ch_.can_rx.tryPush(can_driver::TimedFrame{t0, native::encode(native::EStop{true, 5, 0})}));
  ASSERT_TRUE(ch_.can_rx.tryPush(can_driver::TimedFrame{t0, native::encode(native::EStop{false, 5, 0})}));
  ch_.wake.notify();
  feedFor(0.3);
  const std::size_t e = expectExternalLatch(mark, "assert + release");
  ASSERT_LT(e, bus_.count());
  const StatusSnapshot s = status();
  // Latency: arrival (t0) -> after the send; the EStop frame was sent in between.
  EXPECT_GE(s.last_estop_latency, bus_.at(e).t - t0);
  EXPECT_LT(s.last_estop_latency - (bus_.at(e).t - t0), 0.005);
  std::printf("CAN assert+release -> EStop frame %.3f ms, logged latency %.3f ms\n",
              (bus_.at(e).t - t0) * 1e3, s.last_estop_latency * 1e3);
}

// Malformed EStop frames reach the status snapshot (the DDS thread logs them).
TEST_F(ControlLoopTest, MalformedCanEStopIsCountedAndLatches) {
  start();
  feedFor(0.6);
  can::CanFrame f = native::encode(native::EStop{false, 5, 0});
  f.dlc = 8;
  ASSERT_TRUE(ch_.can_rx.tryPush(can_driver::TimedFrame{monotonicSeconds(), f}));
  ch_.wake.notify();
  feedFor(0.1);
  const StatusSnapshot s = status();
  EXPECT_TRUE(s.estop.latched);
  EXPECT_EQ(s.can_estop_malformed, 1u);
  EXPECT_EQ(s.last_malformed_estop.dlc, 8);
}

// Graded link loss, short gap: the wheels reach zero by central_timeout
// after the last heartbeat (the ramp starts no earlier than its own
// deadline), then the controllers get an EStop frame; no latch, and driving
// resumes by itself.
TEST_F(ControlLoopTest, CentralGapStopsByTheTimeoutAndResumes) {
  start();
  feedFor(0.6);
  const SupervisorParams& sp = cfg_.control.supervisor;
  const double last_hb = ch_.central_t.load();
  const std::size_t mark = bus_.count();
  feedFor(0.4, /*heartbeat=*/false);
  std::size_t z = bus_.count(), slow = bus_.count();
  double cruise = -1.0;  // the first wheel command of the gap
  for (std::size_t i = mark; i < bus_.count() && z == bus_.count(); ++i) {
    const auto w = native::decodeWheelCommand(bus_.at(i).f);
    if (!w) continue;
    if (cruise < 0.0) cruise = w->left;
    if (slow == bus_.count() && w->left < 0.99 * cruise) slow = i;
    if (w->left == 0.0 && w->right == 0.0) z = i;
  }
  ASSERT_GT(cruise, 1.0) << "not driving when the gap began";
  ASSERT_LT(slow, bus_.count());
  ASSERT_LT(z, bus_.count()) << "no zero wheel command during the gap";
  EXPECT_GE(bus_.at(slow).t, last_hb + sp.central_timeout - sp.central_stop_ramp) << "slowed down early";
  // The controllers get an EStop only once the command is zero (the host
  // does not latch; the release follows the heartbeats).
  std::size_t last_moving = mark;  // the last non-zero wheel command before z
  for (std::size_t i = mark; i < z; ++i) {
    const auto w = native::decodeWheelCommand(bus_.at(i).f);
    if (w && (w->left != 0.0 || w->right != 0.0)) last_moving = i;
  }
  const std::size_t e = firstEStop(mark);
  ASSERT_LT(e, bus_.count()) << "no EStop frame once the ramp reached zero";
  EXPECT_GT(e, last_moving) << "EStop frame before the ramp reached zero";
  EXPECT_LE(e, z + 1) << "no EStop frame with the first zero command";
  const double zero_after = bus_.at(z).t - last_hb;
  std::printf("central gap: first zero wheel command %.3f ms after the last heartbeat "
              "(bound %.0f ms), slowing from %.3f ms\n",
              zero_after * 1e3, sp.central_timeout * 1e3, (bus_.at(slow).t - last_hb) * 1e3);
  EXPECT_LE(zero_after, sp.central_timeout + 0.005);  // + wake-up slack on a loaded host
  EXPECT_FALSE(status().estop.latched);
  // Heartbeats back: drives again, no reset.
  const std::size_t after = bus_.count();
  feedFor(0.8);
  EXPECT_GT(forwardCommands(after), 5u);
  EXPECT_FALSE(status().estop.active) << status().estop.text.data();
}

// A loss longer than central_grace latches, never before the grace ends.
TEST_F(ControlLoopTest, CentralLossBeyondGraceLatchesAtItsDeadline) {
  start();
  feedFor(0.6);
  const double last_hb = ch_.central_t.load();
  const std::size_t mark = bus_.count();
  feedFor(cfg_.control.supervisor.central_grace + 0.3, /*heartbeat=*/false);
  // The controllers are e-stopped on the wire from the ramp's zero on (not
  // latched); the host latches only once the grace has expired.
  ASSERT_LT(firstEStop(mark), bus_.count());
  const double due = last_hb + cfg_.control.supervisor.central_grace;
  const StatusSnapshot s = status();
  ASSERT_TRUE(s.estop.latched);
  EXPECT_GE(s.estop.since, due) << "latched before the grace expired";
  EXPECT_EQ(s.estop.first_reason, static_cast<std::uint32_t>(kReasonCentralLost));
  std::printf("central lost -> latched %.3f ms after the grace deadline\n", (s.estop.since - due) * 1e3);
  // Heartbeats back: still latched, no velocity.
  const std::size_t after = bus_.count();
  feedFor(0.6);
  EXPECT_EQ(forwardCommands(after), 0u);
  EXPECT_TRUE(status().estop.latched);
}

TEST_F(ControlLoopTest, ResetActsOnlyAfterSourcesClearForTheClearTime) {
  startLatchedByExternal();
  ASSERT_TRUE(status().estop.latched);
  // Reset while the heartbeat is missing: pending, then expired.
  ch_.reset_requests.fetch_add(1);
  ASSERT_TRUE(ch_.external.tryPush(ExternalEvent{monotonicSeconds(), false}));
  feedFor(cfg_.reset_window + 0.3, /*heartbeat=*/false);
  StatusSnapshot s = status();
  EXPECT_TRUE(s.estop.latched);
  EXPECT_EQ(s.reset, ResetResult::kExpired);
  EXPECT_NE(s.reset_blocking & kReasonCentralLost, 0u);
  // Healthy again, then a reset: it acts after reset_clear_time.
  feedFor(0.3);
  const std::size_t mark = bus_.count();
  ch_.reset_requests.fetch_add(1);
  feedFor(cfg_.reset_clear_time + 0.5);
  s = status();
  EXPECT_FALSE(s.estop.active) << s.estop.text.data();
  EXPECT_EQ(s.reset, ResetResult::kDone);
  EXPECT_GT(forwardCommands(mark), 0u);
  // The release frame went out before driving resumed.
  bool release = false;
  for (std::size_t i = mark; i < bus_.count() && !release; ++i) {
    const auto e = native::decodeEStop(bus_.at(i).f);
    release = e && !e->active;
  }
  EXPECT_TRUE(release);
}

// A robot latched (here: external e-stop) next to something in its stop
// zone: the reset acts although the zone stays occupied (the zone stop does
// not latch and still holds the robot); before, the reset waited for the
// zone to clear, which a latched robot beside a wall never sees.
TEST_F(ControlLoopTest, ResetActsWhileTheZoneIsOccupiedAndTheZoneStillStops) {
  startLatchedByExternal();
  ASSERT_TRUE(status().estop.latched);
  ObstacleSlot& o = ch_.obstacles.back();
  o.t = monotonicSeconds();
  o.obstacles.assign(1, core::TrackedObstacle{});
  o.obstacles[0].pos = core::Vec2(0.9, 0.0);  // on the path, 0.9 m ahead
  o.obstacles[0].radius = 0.3;
  ch_.obstacles.publish();
  feedFor(0.3);
  ASSERT_NE(status().estop.stopping & kReasonObstacleInZone, 0u) << status().estop.text.data();
  const std::size_t mark = bus_.count();
  // /estop false: the release and a reset request.
  ASSERT_TRUE(ch_.external.tryPush(ExternalEvent{monotonicSeconds(), false}));
  ch_.wake.notify();
  feedFor(cfg_.reset_clear_time + 0.5);
  const StatusSnapshot s = status();
  EXPECT_EQ(s.reset, ResetResult::kDone) << s.estop.text.data();
  EXPECT_FALSE(s.estop.latched);
  EXPECT_NE(s.estop.stopping & kReasonObstacleInZone, 0u) << "the zone stop is still in force";
  EXPECT_EQ(forwardCommands(mark), 0u) << "drove towards the obstacle after the reset";
}

TEST_F(ControlLoopTest, BusDownLatchesAndFirstFramesAfterAreZero) {
  start();
  feedFor(0.6);
  bus_.down = true;
  feedFor(0.3);
  bus_.down = false;
  const std::size_t mark = bus_.count();
  feedFor(0.3);
  ASSERT_GT(bus_.count(), mark);
  const auto first = native::decodeEStop(bus_.at(mark).f);
  ASSERT_TRUE(first.has_value()) << "first frame after the bus came back is not EStop";
  EXPECT_TRUE(first->active);
  EXPECT_NE(first->reasons & kReasonBusDown, 0u);
  EXPECT_EQ(forwardCommands(mark), 0u);
}

TEST_F(ControlLoopTest, StopSendsZeroVelocityOnTheWayOut) {
  start();
  feedFor(0.6);
  loop_.stop();
  thread_.join();
  ASSERT_GT(bus_.count(), 0u);
  const std::size_t last = bus_.count() - 1;
  const auto w = native::decodeWheelCommand(bus_.at(last).f);
  ASSERT_TRUE(w.has_value());
  EXPECT_EQ(w->mode, 0);
  EXPECT_EQ(w->left, 0.0);
  EXPECT_LT(firstEStop(last - 1), bus_.count());
}

TEST_F(ControlLoopTest, RunningLoopDoesNotAllocate) {
  start();
  feedFor(0.6);  // warm up: armed, driving
  testing_alloc::reset();
  testing_alloc::start();
  const double end = monotonicSeconds() + 0.5;
  while (monotonicSeconds() < end) {  // feed() is allocation-free; so must the loop be
    feed();
    ::usleep(20000);
  }
  ASSERT_TRUE(ch_.external.tryPush(ExternalEvent{monotonicSeconds(), true}));  // e-stop path too
  ch_.wake.notify();
  ::usleep(100000);
  testing_alloc::stop();
  EXPECT_EQ(testing_alloc::count(), 0);
  EXPECT_TRUE(status().estop.latched);
}

}  // namespace
}  // namespace pecman::onboard::app
