#include "onboard/core/control_core.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "tests/unit/perception/alloc_counter.hpp"

namespace pecman::onboard {
namespace {

namespace native = can::native;

bool hasEStopFrame(const TickOutput& out, bool active) {
  for (const can::CanFrame& f : out.frames) {
    const auto e = native::decodeEStop(f);
    if (e && e->active == active) return true;
  }
  return false;
}

class ControlCoreTest : public ::testing::Test {
 protected:
  ControlCoreTest() : core_(params()) {}
  static ControlParams params() {
    ControlParams p;
    EXPECT_TRUE(p.validate().ok());
    return p;
  }
  // Feeds every input fresh at time t (motor heartbeat running).
  void feed(double t) {
    core_.onPose(t, pose_);
    core_.onCentralHeartbeat(t);
    feedMotor(t);
  }
  void feedMotor(double t) {
    core_.onCanFrame(t, native::encode(native::Heartbeat{1, native::NodeState::kRunning,
                                                         native::FaultCode::kNone, 0, 0}));
  }
  // While following, one source goes silent (the motor controller's
  // heartbeat, or the pose): older than `timeout` a halt (zero, EStop frames,
  // not latched) that its return releases without a reset; older than
  // `grace` the latch, `reason` first.
  void gapHaltsThenLatches(bool pose_gap, double timeout, double grace, std::uint32_t reason) {
    startFollowing();
    std::vector<core::Vec2> path;
    for (int i = 0; i <= 50; ++i) path.emplace_back(0.1 * i, 0.0);
    const double t_last = t_;
    const auto tick = [&](double t, bool present) {
      (void)core_.onPlan(t, path);
      if (!pose_gap || present) core_.onPose(t, pose_);
      core_.onCentralHeartbeat(t);
      if (pose_gap || present) feedMotor(t);
      return core_.step(t);
    };
    double t = t_last + 0.005;  // off the feed grid: no tick at the boundary
    for (; t < t_last + 0.5 * (timeout + grace); t += 0.02) {
      const TickOutput& out = tick(t, false);
      EXPECT_FALSE(out.estop.active) << t;
      if (t - t_last > timeout + 1e-9) {
        EXPECT_EQ(out.estop.stopping, reason) << t;
        EXPECT_EQ(out.cmd.v, 0.0) << t;
        EXPECT_TRUE(hasEStopFrame(out, true)) << t;
      } else {
        EXPECT_GT(out.cmd.v, 0.3) << t;
      }
    }
    EXPECT_TRUE(hasEStopFrame(tick(t, true), false));  // back: released, no reset
    for (int i = 0; i < 50; ++i) tick(t += 0.02, true);
    EXPECT_GT(core_.last().cmd.v, 0.3);
    const double t_last2 = t;
    for (t += 0.005; t < t_last2 + grace + 0.1; t += 0.02) {
      const TickOutput& out = tick(t, false);
      EXPECT_EQ(out.estop.latched, t - t_last2 > grace) << t;
    }
    EXPECT_EQ(core_.last().estop.first_reason, reason);
  }
  void startFollowing() {
    std::vector<core::Vec2> path;
    for (int i = 0; i <= 50; ++i) path.emplace_back(0.1 * i, 0.0);
    ASSERT_TRUE(core_.onPlan(0.0, path).ok());
    for (int i = 0; i < 50; ++i) {
      t_ = 0.02 * i;
      core_.onPlan(t_, path).ok();
      feed(t_);
      core_.step(t_);
    }
  }
  ControlCore core_;
  core::Pose2 pose_;
  double t_ = 0.0;
};

TEST_F(ControlCoreTest, DrivesWhenHealthy) {
  startFollowing();
  const TickOutput& out = core_.last();
  EXPECT_FALSE(out.estop.active) << out.estop.text.data();
  EXPECT_GT(out.cmd.v, 0.3);
  ASSERT_FALSE(out.frames.empty());
  const auto cmd = native::decodeWheelCommand(out.frames[0]);
  ASSERT_TRUE(cmd.has_value());
  EXPECT_GT(cmd->left, 5.0);
  EXPECT_EQ(cmd->mode, 1);
}

// Graded link loss: a short heartbeat gap ramps the command to zero by
// central_timeout along the same arc, with no EStop frame and no latch, and
// driving resumes by itself when heartbeats return.
TEST_F(ControlCoreTest, CentralGapIsAControlledStopThatResumes) {
  startFollowing();
  const double v0 = core_.last().cmd.v;
  ASSERT_GT(v0, 0.3);
  const SupervisorParams& sp = params().supervisor;
  const double t_last = t_;  // last heartbeat
  double prev_v = v0;
  for (double t = t_last + 0.01; t < t_last + 0.4; t += 0.01) {
    core_.onPose(t, pose_);
    core_.onCanFrame(t, native::encode(native::Heartbeat{1, native::NodeState::kRunning,
                                                         native::FaultCode::kNone, 0, 0}));
    const TickOutput& out = core_.step(t);
    EXPECT_FALSE(out.estop.active) << t;
    EXPECT_FALSE(out.estop.latched) << t;
    // The controllers get an EStop (not latched here) only once the ramp is at zero.
    bool estop_frame = false;
    for (const can::CanFrame& f : out.frames) estop_frame |= native::decodeEStop(f).has_value();
    EXPECT_EQ(estop_frame, out.estop.link_scale <= 0.0) << t;
    EXPECT_LE(out.cmd.v, prev_v + 1e-12) << t;  // never speeds up during the gap
    prev_v = out.cmd.v;
    if (t - t_last >= sp.central_timeout) {
      EXPECT_EQ(out.cmd.v, 0.0) << t;
      EXPECT_EQ(out.wheels.left, 0.0) << t;
      EXPECT_EQ(out.wheels.right, 0.0) << t;
    } else if (t - t_last <= sp.central_timeout - sp.central_stop_ramp) {
      EXPECT_GT(out.cmd.v, 0.3) << t;
    }
  }
  // Heartbeats back: drives again with no reset, smoothly (limiter ramp).
  double t = t_last + 0.4;
  std::vector<core::Vec2> path;
  for (int i = 0; i <= 50; ++i) path.emplace_back(0.1 * i, 0.0);
  for (int i = 0; i < 50; ++i, t += 0.02) {
    (void)core_.onPlan(t, path);
    feed(t);
    const TickOutput& out = core_.step(t);
    EXPECT_FALSE(out.estop.active);
    if (i == 0) {  // the first tick with the link back releases the controllers
      bool released = false;
      for (const can::CanFrame& f : out.frames) {
        const auto e = native::decodeEStop(f);
        released |= e && !e->active;
      }
      EXPECT_TRUE(released);
    }
    EXPECT_LE(out.cmd.v, 0.8 * 0.02 * (i + 1) + 1e-9) << i;  // max_accel from zero
  }
  EXPECT_GT(core_.last().cmd.v, 0.3);
}

// A stale plan halts at once (zero in the very tick, no EStop frame, no
// latch) and the next plan resumes the robot without a reset (issue 21
// item 6; before, a restarted central's first plans came too late and every
// robot latched "plan stale").
TEST_F(ControlCoreTest, StalePlanHaltsAndTheNextPlanResumes) {
  startFollowing();
  ASSERT_GT(core_.last().cmd.v, 0.3);
  const double t_plan = t_;  // startFollowing's last plan
  const double stale_at = t_plan + params().supervisor.plan_timeout;
  double t = t_ + 0.01;  // off the plan's grid: no tick at the boundary
  for (; t < stale_at + 0.5; t += 0.02) {
    feed(t);
    const TickOutput& out = core_.step(t);
    EXPECT_FALSE(out.estop.active) << t;
    EXPECT_FALSE(hasEStopFrame(out, true)) << t;
    if (t > stale_at + 1e-9) {
      EXPECT_EQ(out.estop.stopping, static_cast<std::uint32_t>(kReasonPlanStale)) << t;
      EXPECT_EQ(out.cmd.v, 0.0) << t;
      EXPECT_EQ(out.wheels.left, 0.0) << t;
    } else {
      EXPECT_GT(out.cmd.v, 0.3) << t;
    }
  }
  std::vector<core::Vec2> path;
  for (int i = 0; i <= 50; ++i) path.emplace_back(0.1 * i, 0.0);
  for (int i = 0; i < 50; ++i, t += 0.02) {
    (void)core_.onPlan(t, path);
    feed(t);
    EXPECT_EQ(core_.step(t).estop.stopping, 0u);
  }
  EXPECT_GT(core_.last().cmd.v, 0.3);
}

// A motor-controller heartbeat gap shorter than motor_grace: zero and an
// EStop frame at once after motor_timeout (the controller may have missed
// commands), no latch, released with the first heartbeat back. Beyond
// motor_grace: the latch.
TEST_F(ControlCoreTest, MotorHeartbeatGapHaltsThenLatchesBeyondTheGrace) {
  const SupervisorParams& sp = params().supervisor;
  gapHaltsThenLatches(false, sp.motor_timeout, sp.motor_grace, kReasonMotorLost);
}

// The pose the same way (a 0.5-1 s stall of /tracked_pose on a loaded host
// latched before and needed a reset).
TEST_F(ControlCoreTest, PoseGapHaltsThenLatchesBeyondTheGrace) {
  const SupervisorParams& sp = params().supervisor;
  gapHaltsThenLatches(true, sp.pose_timeout, sp.pose_grace, kReasonPoseStale);
}

// A loss longer than central_grace latches: EStop frame first, needs a reset.
TEST_F(ControlCoreTest, CentralLossBeyondGraceLatches) {
  startFollowing();
  const SupervisorParams& sp = params().supervisor;
  const double t_last = t_;
  bool latched = false;
  const std::vector<core::Vec2> path{{0, 0}, {50, 0}};
  for (double t = t_last + 0.015; t < t_last + sp.central_grace + 0.1; t += 0.02) {  // off-grid
    (void)core_.onPlan(t, path);
    core_.onPose(t, pose_);
    core_.onCanFrame(t, native::encode(native::Heartbeat{1, native::NodeState::kRunning,
                                                         native::FaultCode::kNone, 0, 0}));
    const TickOutput& out = core_.step(t);
    if (t - t_last > sp.central_grace) {
      ASSERT_TRUE(out.estop.latched) << t;
      EXPECT_EQ(out.estop.first_reason, kReasonCentralLost);
      ASSERT_GE(out.frames.size(), 2u);
      EXPECT_TRUE(native::decodeEStop(out.frames[0])->active);
      EXPECT_EQ(native::decodeWheelCommand(out.frames[1])->left, 0.0);
      latched = true;
      break;
    }
    EXPECT_FALSE(out.estop.latched) << t;
  }
  ASSERT_TRUE(latched);
  // Resume heartbeat: still latched until reset.
  const double t2 = t_last + 1.3;
  feed(t2);
  core_.onPlan(t2, std::vector<core::Vec2>{{0, 0}, {5, 0}}).ok();
  EXPECT_TRUE(core_.step(t2).estop.active);
  EXPECT_EQ(core_.requestReset(t2 + 0.01), 0u);
  const TickOutput& out = core_.step(t2 + 0.02);
  EXPECT_FALSE(out.estop.active);
  ASSERT_GE(out.frames.size(), 3u);
  const auto release = native::decodeEStop(out.frames[0]);  // reset frames go first
  ASSERT_TRUE(release.has_value());
  EXPECT_FALSE(release->active);
}

// The loop wakes for the stop start, the zero point and the grace deadline.
TEST_F(ControlCoreTest, NextDeadlineCoversTheGradedCentralTimeline) {
  startFollowing();
  const SupervisorParams& sp = params().supervisor;
  // Other sources fresh far ahead; the central heartbeat is the earliest.
  const double t = t_ + 0.001;
  const double stop = t_ + sp.central_timeout - sp.central_stop_ramp;
  EXPECT_NEAR(core_.nextDeadline(t), stop, 1e-9);
  EXPECT_NEAR(core_.nextDeadline(stop + 1e-6), t_ + sp.central_timeout, 1e-9);
  EXPECT_FALSE(core_.wantsEventStep(stop - 1e-6));
  EXPECT_TRUE(core_.wantsEventStep(stop + 1e-6));  // a new stop reason
}

TEST_F(ControlCoreTest, ExternalEStopFrameFromAnotherNode) {
  startFollowing();
  core_.onCanFrame(t_, native::encode(native::EStop{true, 9, 0}));
  feed(t_ + 0.02);
  EXPECT_EQ(core_.step(t_ + 0.02).estop.first_reason, kReasonExternal);
}

// Issue 14 item 1: an assert and a release from another node within one
// control period (both frames before the next step) must still latch.
TEST_F(ControlCoreTest, CanEStopAssertThenReleaseBeforeTheStepLatches) {
  startFollowing();
  ASSERT_FALSE(core_.last().estop.active);
  core_.onCanFrame(t_ + 0.005, native::encode(native::EStop{true, 5, 2}));
  core_.onCanFrame(t_ + 0.005, native::encode(native::EStop{false, 5, 0}));
  feed(t_ + 0.02);
  const TickOutput& out = core_.step(t_ + 0.02);
  EXPECT_TRUE(out.estop.latched);
  EXPECT_EQ(out.estop.first_reason, kReasonExternal);
  ASSERT_GE(out.frames.size(), 2u);
  EXPECT_TRUE(native::decodeEStop(out.frames[0])->active);
  // Still latched on later ticks (the release is no reset) ...
  for (int i = 2; i <= 10; ++i) {
    feed(t_ + 0.02 * i);
    EXPECT_TRUE(core_.step(t_ + 0.02 * i).estop.latched) << i;
  }
  // ... until an explicit reset, which the release allows.
  EXPECT_EQ(core_.requestReset(t_ + 0.2), 0u);
  feed(t_ + 0.22);
  EXPECT_FALSE(core_.step(t_ + 0.22).estop.active);
}

// A frame on the EStop id whose flags carry only reserved bits (0x02) is
// malformed: treated as an assert, never as a release.
TEST_F(ControlCoreTest, CanEStopReservedFlagBitsAssert) {
  startFollowing();
  can::CanFrame f = native::encode(native::EStop{false, 5, 0});
  can::putU8(f, 0, 0x02);
  core_.onCanFrame(t_ + 0.005, f);
  feed(t_ + 0.02);
  EXPECT_EQ(core_.step(t_ + 0.02).estop.first_reason, kReasonExternal);
}

// A frame on the EStop id with the wrong dlc is malformed: treated as
// assert. A well-formed release afterwards lets the reset clear it.
TEST_F(ControlCoreTest, CanEStopWrongDlcAsserts) {
  startFollowing();
  double t = t_;
  for (int dlc : {0, 1, 3, 5, 8}) {
    can::CanFrame f = native::encode(native::EStop{false, 5, 0});
    f.dlc = static_cast<std::uint8_t>(dlc);
    core_.onCanFrame(t + 0.005, f);
    feed(t + 0.02);
    const TickOutput& out = core_.step(t + 0.02);
    EXPECT_TRUE(out.estop.latched) << "dlc " << dlc;
    EXPECT_EQ(out.estop.first_reason, kReasonExternal) << "dlc " << dlc;
    core_.onCanFrame(t + 0.03, native::encode(native::EStop{false, 5, 0}));
    feed(t + 0.04);
    core_.step(t + 0.04);
    EXPECT_EQ(core_.requestReset(t + 0.05), 0u) << "dlc " << dlc;
    feed(t + 0.06);
    EXPECT_FALSE(core_.step(t + 0.06).estop.active) << "dlc " << dlc;
    t += 0.06;
  }
}

TEST_F(ControlCoreTest, ScanInStopZone) {
  startFollowing();
  core::LaserScan scan;
  scan.angle_min = -0.1;
  scan.angle_increment = 0.05;
  scan.range_max = 10.0;
  scan.ranges.assign(5, 0.3f);
  core_.onScan(t_, scan);
  feed(t_ + 0.02);
  core_.onPlan(t_ + 0.02, std::vector<core::Vec2>{{0, 0}, {5, 0}}).ok();
  // A zone stop: zero at once, not latched (before: a latched e-stop).
  const TickOutput& out = core_.step(t_ + 0.02);
  EXPECT_FALSE(out.estop.latched);
  EXPECT_EQ(out.estop.stopping, static_cast<std::uint32_t>(kReasonScanInZone));
  EXPECT_EQ(out.cmd.v, 0.0);
}

TEST_F(ControlCoreTest, BusOffAndMotorFault) {
  startFollowing();
  core_.setBusState(false, true);
  feed(t_ + 0.02);
  core_.onPlan(t_ + 0.02, std::vector<core::Vec2>{{0, 0}, {5, 0}}).ok();
  EXPECT_EQ(core_.step(t_ + 0.02).estop.first_reason, kReasonBusOff);
  EXPECT_NE(core_.requestReset(t_ + 0.03) & kReasonBusOff, 0u);  // still bus-off: refused
}

// The control loop must not allocate after start-up: every input and the
// tick itself, over many ticks, with an e-stop and a reset in between.
TEST_F(ControlCoreTest, ControlLoopDoesNotAllocate) {
  startFollowing();
  std::vector<core::Vec2> path;
  for (int i = 0; i <= 100; ++i) path.emplace_back(0.05 * i, 0.0);
  core::LaserScan scan;
  scan.angle_min = -M_PI;
  scan.angle_increment = M_PI / 180;
  scan.range_max = 10.0;
  scan.ranges.assign(360, 3.0f);
  std::vector<core::TrackedObstacle> obstacles(3);
  for (auto& o : obstacles) o.pos = core::Vec2(10.0, 10.0);  // far away
  const can::CanFrame hb = native::encode(
      native::Heartbeat{1, native::NodeState::kRunning, native::FaultCode::kNone, 0, 0});
  std::size_t frames = 0;
  testing_alloc::reset();
  testing_alloc::start();
  for (int i = 1; i <= 200; ++i) {
    const double t = t_ + 0.02 * i;
    if (i % 25 == 0) (void)core_.onPlan(t, path);
    core_.onPose(t, pose_);
    if (i < 100 || i > 120) core_.onCentralHeartbeat(t);  // a gap: e-stop
    core_.onCanFrame(t, hb);
    if (i % 5 == 0) core_.onScan(t, scan);
    core_.onObstacles(t, obstacles);
    if (i == 150) (void)core_.requestReset(t);
    frames += core_.step(t).frames.size();
  }
  testing_alloc::stop();
  EXPECT_EQ(testing_alloc::count(), 0);
  EXPECT_GT(frames, 200u);
  EXPECT_FALSE(core_.last().estop.active);  // the reset worked
}

}  // namespace
}  // namespace pecman::onboard
