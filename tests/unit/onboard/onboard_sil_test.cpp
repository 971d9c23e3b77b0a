// Software-in-the-loop: ControlCore (host) and MotorSim (controller) in one
// loop, frames passed directly, the robot pose integrated from the
// simulated wheel speeds. Checks start-up, following, e-stop on a lost
// central heartbeat (the wheels really stop), reset and arrival.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "onboard/core/control_core.hpp"
#include "tools/motor-sim/motor_sim.hpp"

namespace pecman::onboard {
namespace {

struct Outcome {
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
    if (t < 4.0 || t >= 4.5) core.onCentralHeartbeat(t);
    core.onPose(t, pose);
    if (std::abs(t - 5.0) < 1e-9) out.reset_ok = core.requestReset(t) == 0;
    const TickOutput& tick = core.step(t);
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
      if (std::abs(ts - 3.98) < 1e-9) out.speed_before = body.v;
      if (out.estop_t > 0.0 && std::abs(ts - (out.estop_t + 0.5)) < 1e-9) out.speed_after = std::abs(body.v);
    }
    out.motor_fault |= core.motor().fault;
  }
  out.final_pose = pose;
  return out;
}

void check(const Outcome& o) {
  EXPECT_GT(o.speed_before, 0.3);
  EXPECT_NEAR(o.estop_t, 4.0 + 0.16, 0.03);  // 150 ms timeout + one tick
  EXPECT_EQ(o.first_reason, kReasonCentralLost);
  EXPECT_LT(o.speed_after, 0.01);  // the wheels really stopped
  EXPECT_TRUE(o.reset_ok);
  EXPECT_TRUE(o.reached);
  EXPECT_GT(o.reached_t, 5.0);
  EXPECT_LT(core::dist(o.final_pose.position(), core::Vec2(2.0, 1.5)), 0.15);
  EXPECT_FALSE(o.motor_fault);
}

TEST(OnboardSil, NativeProfile) { check(runSil(can::Profile::kNative)); }
TEST(OnboardSil, ODriveProfile) { check(runSil(can::Profile::kODrive)); }

}  // namespace
}  // namespace pecman::onboard
