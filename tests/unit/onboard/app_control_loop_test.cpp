// ControlLoop (the control thread body) against an in-memory CAN bus:
// periodic commands, event-driven e-stops (external, CAN), bus-down,
// shutdown, and no allocation while running.
#include <gtest/gtest.h>

#include "tests/unit/onboard/control_loop_fixture.hpp"

namespace pecman::onboard::app {
namespace {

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
