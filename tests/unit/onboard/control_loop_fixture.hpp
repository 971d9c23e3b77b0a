// Shared by the ControlLoop tests: an in-memory CAN bus that records what
// is sent (no allocation in send()) and a fixture that runs the loop on its
// own thread and feeds every source as the DDS and CAN threads would.
#pragma once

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

}  // namespace pecman::onboard::app
