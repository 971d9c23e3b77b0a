// ControlLoop: the central link (a late heartbeat stops and resumes, a lost
// one latches at its deadline) and the reset rules.
#include <gtest/gtest.h>

#include "tests/unit/onboard/control_loop_fixture.hpp"

namespace pecman::onboard::app {
namespace {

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

}  // namespace
}  // namespace pecman::onboard::app
