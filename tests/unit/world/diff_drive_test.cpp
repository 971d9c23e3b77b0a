// Differential-drive integration from encoder frames (both CAN profiles).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "shared/can/native_protocol.hpp"
#include "shared/can/odrive_cansimple.hpp"
#include "tools/motor-sim/motor_sim.hpp"
#include "tools/world/diff_drive.hpp"

namespace pecman::world {
namespace {

constexpr double kWheelR = 0.1;
constexpr double kTrack = 0.5;

core::Pose2 drive(WheelOdometry& odo, core::Pose2 pose) {
  const WheelDelta d = odo.takeDelta();
  const BodyDelta b = wheelsToBody(d.left, d.right, kWheelR, kTrack);
  return integrateArc(pose, b.ds, b.dtheta);
}

can::CanFrame nativeEncoder(std::uint8_t node, double left_rad, double right_rad, std::int32_t base) {
  const auto raw = [&](double rad) {
    const auto ticks = static_cast<std::int64_t>(std::llround(rad / can::native::kPosLsb)) + base;
    return static_cast<std::int32_t>(static_cast<std::uint32_t>(static_cast<std::uint64_t>(ticks)));
  };
  return can::native::encode(can::native::Encoder{node, raw(left_rad), raw(right_rad)});
}

TEST(IntegrateArc, StraightTurnInPlaceAndQuarterCircle) {
  core::Pose2 p = integrateArc(core::Pose2{1.0, 2.0, M_PI / 2}, 3.0, 0.0);
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, 5.0, 1e-12);
  p = integrateArc(core::Pose2{1.0, 2.0, 0.0}, 0.0, 1.0);
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, 2.0, 1e-12);
  EXPECT_NEAR(p.yaw, 1.0, 1e-12);
  p = integrateArc(core::Pose2{0.0, 0.0, 0.0}, M_PI / 2, M_PI / 2);  // radius 1, left turn
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, 1.0, 1e-12);
  EXPECT_NEAR(p.yaw, M_PI / 2, 1e-12);
  // Many small steps give the same arc.
  core::Pose2 q;
  for (int i = 0; i < 1000; ++i) q = integrateArc(q, M_PI / 2 / 1000, M_PI / 2 / 1000);
  EXPECT_NEAR(q.x, 1.0, 1e-9);
  EXPECT_NEAR(q.y, 1.0, 1e-9);
}

TEST(WheelsToBody, ForwardAndRotation) {
  const BodyDelta f = wheelsToBody(10.0, 10.0, kWheelR, kTrack);
  EXPECT_DOUBLE_EQ(f.ds, 1.0);
  EXPECT_DOUBLE_EQ(f.dtheta, 0.0);
  const BodyDelta r = wheelsToBody(-2.5, 2.5, kWheelR, kTrack);
  EXPECT_DOUBLE_EQ(r.ds, 0.0);
  EXPECT_DOUBLE_EQ(r.dtheta, 1.0);  // 0.1 * 5 / 0.5
}

TEST(WheelOdometry, NativeEncoderFramesAcrossTheWrap) {
  CanParams p;  // native, node 1
  WheelOdometry odo(p);
  // Counts start just below INT32_MAX so they wrap during the drive.
  const std::int32_t base = std::numeric_limits<std::int32_t>::max() - 20000;
  core::Pose2 pose{0.0, 0.0, 0.0};
  ASSERT_TRUE(odo.onFrame(nativeEncoder(1, 0.0, 0.0, base)));
  pose = drive(odo, pose);
  EXPECT_EQ(pose.x, 0.0);  // the first frame only references
  for (int k = 1; k <= 100; ++k) {  // 10 rad on both wheels: 1 m straight
    ASSERT_TRUE(odo.onFrame(nativeEncoder(1, 0.1 * k, 0.1 * k, base)));
    pose = drive(odo, pose);
  }
  EXPECT_NEAR(pose.x, 1.0, 1e-6);
  EXPECT_NEAR(pose.y, 0.0, 1e-9);
  for (int k = 1; k <= 50; ++k) {  // then turn in place: left -2.5 rad, right +2.5 rad -> +1 rad
    ASSERT_TRUE(odo.onFrame(nativeEncoder(1, 10.0 - 0.05 * k, 10.0 + 0.05 * k, base)));
    pose = drive(odo, pose);
  }
  EXPECT_NEAR(pose.x, 1.0, 1e-6);
  EXPECT_NEAR(pose.yaw, 1.0, 1e-6);
  EXPECT_EQ(odo.resets(), 0u);
  // Frames of another node, or other messages, are ignored.
  EXPECT_FALSE(odo.onFrame(nativeEncoder(2, 50.0, 50.0, base)));
  EXPECT_FALSE(odo.onFrame(can::native::encode(can::native::WheelState{1, 1.0, 1.0, 0.0, 0.0})));
  EXPECT_EQ(drive(odo, pose).x, pose.x);
  EXPECT_EQ(odo.framesIgnored(), 2u);
}

TEST(WheelOdometry, NativeControllerRestartReReferences) {
  WheelOdometry odo(CanParams{});
  ASSERT_TRUE(odo.onFrame(nativeEncoder(1, 500.0, 500.0, 0)));
  ASSERT_TRUE(odo.onFrame(nativeEncoder(1, 0.0, 0.0, 0)));  // encoder reset: a 500 rad "step"
  EXPECT_EQ(odo.resets(), 2u);
  const WheelDelta d = odo.takeDelta();
  EXPECT_EQ(d.left, 0.0);
  ASSERT_TRUE(odo.onFrame(nativeEncoder(1, 1.0, 1.0, 0)));
  EXPECT_NEAR(odo.takeDelta().left, 1.0, 1e-9);
}

TEST(WheelOdometry, OdriveEstimatesWithGearRatioAndMirroredRightMotor) {
  CanParams p;
  p.profile = can::Profile::kODrive;
  p.left_node = 4;
  p.right_node = 5;
  p.gear_ratio = 2.0;
  p.left_sign = 1;
  p.right_sign = -1;
  WheelOdometry odo(p);
  const auto est = [](std::uint8_t node, double rev) {
    return can::odrive::encode(can::odrive::EncoderEstimates{node, static_cast<float>(rev), 0.0f});
  };
  ASSERT_TRUE(odo.onFrame(est(4, 10.0)));
  ASSERT_TRUE(odo.onFrame(est(5, -3.0)));
  core::Pose2 pose = drive(odo, core::Pose2{});
  EXPECT_EQ(pose.x, 0.0);
  // One wheel revolution forward = 2 motor revolutions; the right motor turns negative.
  for (int k = 1; k <= 20; ++k) {
    ASSERT_TRUE(odo.onFrame(est(4, 10.0 + 0.1 * k)));
    ASSERT_TRUE(odo.onFrame(est(5, -3.0 - 0.1 * k)));
    pose = drive(odo, pose);
  }
  EXPECT_NEAR(pose.x, kWheelR * 2.0 * M_PI, 1e-5);
  EXPECT_NEAR(pose.yaw, 0.0, 1e-6);
  EXPECT_FALSE(odo.onFrame(est(6, 99.0)));
  EXPECT_FALSE(odo.onFrame(can::odrive::encode(can::odrive::EncoderEstimates{4, NAN, 0.0f})));
  EXPECT_FALSE(odo.onFrame(can::odrive::encode(can::odrive::Heartbeat{})));
}

// The frames pecman-motor-sim's core produces for commanded wheel speeds
// move the robot as the kinematics say (both profiles).
void motorSimDrives(can::Profile profile) {
  motorsim::MotorSimParams mp;
  mp.profile = profile;
  motorsim::MotorSim sim(mp);
  CanParams cp;
  cp.profile = profile;
  WheelOdometry odo(cp);
  const double wl = 4.0, wr = 6.0;  // rad/s: v = 0.5 m/s, w = 0.4 rad/s
  std::array<can::CanFrame, motorsim::MotorSim::kMaxFrames> out;
  core::Pose2 pose;
  const double dt = 0.002;
  for (int k = 0; k <= 2500; ++k) {  // 5 s
    const double t = k * dt;
    if (k % 10 == 0) {  // host commands every 20 ms
      if (profile == can::Profile::kNative) {
        sim.onFrame(t, can::native::encode(can::native::WheelCommand{1, wl, wr, 0, 1}));
      } else {
        if (k == 0) {
          for (std::uint8_t n = 0; n < 2; ++n) {
            sim.onFrame(t, can::odrive::encode(can::odrive::SetAxisState{n, can::odrive::AxisState::kClosedLoopControl}));
          }
        }
        sim.onFrame(t, can::odrive::encode(can::odrive::SetInputVel{0, static_cast<float>(wl / (2 * M_PI)), 0.0f}));
        sim.onFrame(t, can::odrive::encode(can::odrive::SetInputVel{1, static_cast<float>(-wr / (2 * M_PI)), 0.0f}));
      }
    }
    const std::size_t n = sim.step(t, out);
    for (std::size_t i = 0; i < n; ++i) odo.onFrame(out[i]);
    pose = drive(odo, pose);
  }
  // The wheels' true angles (the sim's state) give the exact arc, up to the
  // encoder resolution and the last frame's age.
  const BodyDelta truth = wheelsToBody(sim.left().pos, sim.right().pos, kWheelR, kTrack);
  EXPECT_NEAR(pose.yaw, core::Pose2::normalizeAngle(truth.dtheta), 0.01);
  const core::Pose2 expected = integrateArc(core::Pose2{}, truth.ds, truth.dtheta);
  EXPECT_NEAR(pose.x, expected.x, 0.02);
  EXPECT_NEAR(pose.y, expected.y, 0.02);
  EXPECT_GT(truth.ds, 2.3);  // ~0.5 m/s for 5 s minus the spin-up
}

TEST(WheelOdometry, MotorSimNativeFramesGiveTheArc) { motorSimDrives(can::Profile::kNative); }
TEST(WheelOdometry, MotorSimOdriveFramesGiveTheArc) { motorSimDrives(can::Profile::kODrive); }

}  // namespace
}  // namespace pecman::world
