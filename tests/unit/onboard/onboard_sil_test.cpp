// Software-in-the-loop: ControlCore (host) and MotorSim (controller) in one
// loop, frames passed directly, the robot pose integrated from the
// simulated wheel speeds. Checks start-up, following, a short central
// heartbeat gap (controlled stop: the wheels really stop, no latch, driving
// resumes by itself), a long one (latched e-stop), reset and arrival.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "onboard/core/control_core.hpp"
#include "tools/motor-sim/motor_sim.hpp"

namespace pecman::onboard {
namespace {

// Heartbeat gaps: [kGap1, kGap1 + 0.5) shorter than central_grace,
// [kGap2, kGap2 + 1.2) longer; reset at kReset.
constexpr double kGap1 = 2.0, kGap2 = 4.0, kReset = 5.5;

struct Outcome {
  bool gap_latched = false;       // latched during the short gap (must not)
  double gap_cmd_zero_t = -1.0;   // first tick commanding zero in the short gap
  double gap_zero_t = -1.0;       // body speed first < 0.01 in the short gap
  double gap_speed_before = 0.0;  // body speed at the last heartbeat before it
  double speed_resumed = 0.0;     // body speed 1 s after the short gap
  double estop_t = -1.0;
  std::uint32_t first_reason = 0;
  double speed_before = 0.0;      // body speed just before the e-stop
  double speed_after = 1.0;       // body speed 0.5 s after the e-stop
  bool reset_ok = false;
  bool reached = false;
  double reached_t = -1.0;
  core::Pose2 final_pose;
  bool motor_fault = false;
};

Outcome runSil(can::Profile profile) {
  ControlParams cp;
  cp.motor.profile = profile;
  motorsim::MotorSimParams sp;
  sp.profile = profile;
  ControlCore core(cp);
  motorsim::MotorSim sim(sp);
  const std::vector<core::Vec2> path{{0.0, 0.0}, {2.0, 0.0}, {2.0, 1.5}};
  core::Pose2 pose;
  Outcome out;
  std::array<can::CanFrame, motorsim::MotorSim::kMaxFrames> rx;
  const double dt = 0.02;
  for (int k = 0; k < 1000; ++k) {
    const double t = k * dt;
    if (k % 25 == 0) {
      EXPECT_TRUE(core.onPlan(t, path).ok());
    }
    const bool gap1 = t >= kGap1 - 1e-9 && t < kGap1 + 0.5 - 1e-9;
    const bool gap2 = t >= kGap2 - 1e-9 && t < kGap2 + 1.2 - 1e-9;
    if (!gap1 && !gap2) core.onCentralHeartbeat(t);
    core.onPose(t, pose);
    if (std::abs(t - kReset) < 1e-9) out.reset_ok = core.requestReset(t) == 0;
    const TickOutput& tick = core.step(t);
    if (gap1 && tick.estop.latched) out.gap_latched = true;
    if (gap1 && out.gap_cmd_zero_t < 0.0 && tick.wheels.left == 0.0 && tick.wheels.right == 0.0) {
      out.gap_cmd_zero_t = t;
    }
    if (tick.estop.latched && out.estop_t < 0.0) {
      out.estop_t = t;
      out.first_reason = tick.estop.first_reason;
    }
    if (tick.follow.status == FollowStatus::kGoalReached && !out.reached) {
      out.reached = true;
      out.reached_t = t;
    }
    for (const can::CanFrame& f : tick.frames) sim.onFrame(t, f);
    for (int s = 0; s < 4; ++s) {  // controller at 200 Hz
      const double ts = t + s * dt / 4;
      const std::size_t n = sim.step(ts, rx);
      for (std::size_t j = 0; j < n; ++j) core.onCanFrame(ts, rx[j]);
      const core::Twist2 body =
          fromWheels(WheelSpeeds{sim.left().vel, sim.right().vel}, cp.drive);
      pose.x += body.v * std::cos(pose.yaw) * dt / 4;
      pose.y += body.v * std::sin(pose.yaw) * dt / 4;
      pose.yaw = core::Pose2::normalizeAngle(pose.yaw + body.w * dt / 4);
      if (std::abs(ts - (kGap1 - dt)) < 1e-9) out.gap_speed_before = body.v;
      if (ts > kGap1 - dt && ts < kGap1 + 0.5 && out.gap_zero_t < 0.0 && std::abs(body.v) < 0.01) {
        out.gap_zero_t = ts;
      }
      if (std::abs(ts - (kGap1 + 1.5)) < 1e-9) out.speed_resumed = body.v;
      if (std::abs(ts - (kGap2 - dt)) < 1e-9) out.speed_before = body.v;
      if (out.estop_t > 0.0 && std::abs(ts - (out.estop_t + 0.5)) < 1e-9) out.speed_after = std::abs(body.v);
    }
    out.motor_fault |= core.motor().fault;
  }
  out.final_pose = pose;
  return out;
}

void check(const Outcome& o) {
  // Short gap: wheel commands are zero by 150 ms after the last heartbeat,
  // and then the controllers get an EStop (the host does not latch);
  // driving resumes unlatched when the heartbeats return.
  EXPECT_GT(o.gap_speed_before, 0.3);
  EXPECT_FALSE(o.gap_latched);
  const double last_hb = kGap1 - 0.02;
  ASSERT_GT(o.gap_cmd_zero_t, 0.0) << "no zero wheel command during the gap";
  EXPECT_LE(o.gap_cmd_zero_t - last_hb, 0.15 + 0.02 + 1e-9);  // 50 Hz ticks only, no event steps here
  ASSERT_GT(o.gap_zero_t, 0.0) << "the wheels did not stop during the gap";
  std::printf("SIL short gap: wheel commands zero %.0f ms, body speed < 0.01 m/s %.0f ms after the "
              "last heartbeat\n",
              (o.gap_cmd_zero_t - last_hb) * 1e3, (o.gap_zero_t - last_hb) * 1e3);
  EXPECT_LT(o.gap_zero_t - last_hb, 0.15 + 5 * 0.08);  // + 5 wheel time constants
  EXPECT_GT(o.speed_resumed, 0.3);
  // Long gap: latched once the heartbeat is older than central_grace.
  EXPECT_GT(o.speed_before, 0.3);
  EXPECT_NEAR(o.estop_t, kGap2 - 0.02 + 1.0 + 0.02, 0.03);  // grace 1 s + one tick
  EXPECT_EQ(o.first_reason, kReasonCentralLost);
  EXPECT_LT(o.speed_after, 0.01);  // the wheels really stopped
  EXPECT_TRUE(o.reset_ok);
  EXPECT_TRUE(o.reached);
  EXPECT_GT(o.reached_t, kReset);
  EXPECT_LT(core::dist(o.final_pose.position(), core::Vec2(2.0, 1.5)), 0.15);
  EXPECT_FALSE(o.motor_fault);
}

TEST(OnboardSil, NativeProfile) { check(runSil(can::Profile::kNative)); }
TEST(OnboardSil, ODriveProfile) { check(runSil(can::Profile::kODrive)); }

}  // namespace
}  // namespace pecman::onboard
