#include "onboard/core/motor_link.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <span>

namespace pecman::onboard {
namespace {

namespace native = can::native;
namespace odrive = can::odrive;

using Frames = std::array<can::CanFrame, MotorLink::kMaxFrames>;

TEST(MotorLinkNative, CommandsHeartbeatAndEStopOrder) {
  MotorLinkParams p;
  MotorLink link(p);
  Frames out;
  std::size_t n = link.commandFrames(0.0, WheelSpeeds{1.5, -2.0}, false, 0, out);
  ASSERT_EQ(n, 2u);  // wheel command + host heartbeat
  const auto cmd = native::decodeWheelCommand(out[0]);
  ASSERT_TRUE(cmd.has_value());
  EXPECT_EQ(cmd->node, 1);
  EXPECT_DOUBLE_EQ(cmd->left, 1.5);
  EXPECT_DOUBLE_EQ(cmd->right, -2.0);
  EXPECT_EQ(cmd->mode, 1);
  EXPECT_TRUE(native::decodeHeartbeat(out[1]).has_value());
  // Next tick (20 ms later): no heartbeat yet, seq advanced.
  n = link.commandFrames(0.02, WheelSpeeds{1.5, -2.0}, false, 0, out);
  ASSERT_EQ(n, 1u);
  EXPECT_EQ(native::decodeWheelCommand(out[0])->seq, cmd->seq + 1);
  // E-stop: the first frame is the EStop (lowest id), then zero velocity.
  n = link.commandFrames(0.04, WheelSpeeds{1.5, -2.0}, true, kReasonCentralLost, out);
  ASSERT_GE(n, 2u);
  const auto es = native::decodeEStop(out[0]);
  ASSERT_TRUE(es.has_value());
  EXPECT_TRUE(es->active);
  EXPECT_EQ(es->reasons, kReasonCentralLost);
  const auto zero = native::decodeWheelCommand(out[1]);
  ASSERT_TRUE(zero.has_value());
  EXPECT_EQ(zero->left, 0.0);
  EXPECT_EQ(zero->right, 0.0);
  EXPECT_EQ(zero->mode, 0);
  // Reset: release + clear faults.
  n = link.resetFrames(out);
  ASSERT_EQ(n, 2u);
  EXPECT_FALSE(native::decodeEStop(out[0])->active);
  EXPECT_EQ(native::decodeDriveControl(out[1])->command, native::DriveCommand::kClearFaults);
}

TEST(MotorLink, EStopEndingReleasesTheControllers) {
  Frames out;
  MotorLink nat{MotorLinkParams{}};
  nat.commandFrames(0.0, WheelSpeeds{}, true, kReasonPoseStale, out);  // start-up hold
  std::size_t n = nat.commandFrames(0.02, WheelSpeeds{1.0, 1.0}, false, 0, out);
  ASSERT_GE(n, 2u);
  const auto rel = native::decodeEStop(out[0]);
  ASSERT_TRUE(rel.has_value());
  EXPECT_FALSE(rel->active);
  EXPECT_EQ(native::decodeWheelCommand(out[1])->mode, 1);
  n = nat.commandFrames(0.04, WheelSpeeds{1.0, 1.0}, false, 0, out);
  EXPECT_FALSE(native::decodeEStop(out[0]).has_value());  // only once

  MotorLinkParams op;
  op.profile = can::Profile::kODrive;
  MotorLink odr(op);
  odr.commandFrames(0.0, WheelSpeeds{}, true, 0, out);  // SetInputVel(0) x2 + Estop x2
  n = odr.commandFrames(0.02, WheelSpeeds{}, false, 0, out);
  ASSERT_EQ(n, 8u);  // Clear_Errors x2, Set_Input_Vel x2, mode + closed loop x2
  EXPECT_TRUE(odrive::decodeClearErrors(out[0]).has_value());
  EXPECT_TRUE(odrive::decodeClearErrors(out[1]).has_value());
  EXPECT_EQ(odrive::decodeSetAxisState(out[7])->state, odrive::AxisState::kClosedLoopControl);
}

TEST(MotorLinkNative, FeedbackFromFrames) {
  MotorLink link{MotorLinkParams{}};
  EXPECT_EQ(link.feedback().heartbeat_t, kNever);
  link.onFrame(1.0, native::encode(native::Heartbeat{1, native::NodeState::kRunning,
                                                     native::FaultCode::kNone, 0, 0}));
  EXPECT_DOUBLE_EQ(link.feedback().heartbeat_t, 1.0);
  EXPECT_TRUE(link.feedback().running);
  link.onFrame(1.1, native::encode(native::Heartbeat{2, native::NodeState::kFault,
                                                     native::FaultCode::kOvercurrent, 0, 0}));
  EXPECT_FALSE(link.feedback().fault);  // another node
  EXPECT_EQ(link.feedback().frames_ignored, 1u);
  link.onFrame(1.2, native::encode(native::Fault{1, native::FaultCode::kOvercurrent, 0, 1500}));
  EXPECT_TRUE(link.feedback().fault);
  EXPECT_EQ(link.feedback().fault_code, 1u);
  // Encoder across the int32 wrap unwraps.
  link.onFrame(1.3, native::encode(native::Encoder{1, 2147483000, 0}));
  link.onFrame(1.31, native::encode(native::Encoder{1, -2147483000, 100}));
  EXPECT_NEAR(link.feedback().left_pos - 2147483000 * native::kPosLsb, 1296 * native::kPosLsb,
              1e-9);
  EXPECT_NEAR(link.feedback().right_pos, 100 * native::kPosLsb, 1e-12);
  link.onFrame(1.32, native::encode(native::WheelState{1, 3.0, -3.0, 0.5, 0.5}));
  EXPECT_NEAR(link.feedback().measured.left, 3.0, 1e-9);
}

TEST(MotorLinkODrive, ArmsThenCommandsBothAxesWithSignsAndGear) {
  MotorLinkParams p;
  p.profile = can::Profile::kODrive;
  p.gear_ratio = 10.0;
  MotorLink link(p);
  Frames out;
  std::size_t n = link.commandFrames(0.0, WheelSpeeds{2 * M_PI, 2 * M_PI}, false, 0, out);
  ASSERT_EQ(n, 6u);  // 2 x Set_Input_Vel, then 2 x (mode + closed loop)
  const auto l = odrive::decodeSetInputVel(out[0]);
  const auto r = odrive::decodeSetInputVel(out[1]);
  ASSERT_TRUE(l && r);
  EXPECT_EQ(l->node, 0);
  EXPECT_EQ(r->node, 1);
  EXPECT_FLOAT_EQ(l->vel, 10.0f);   // 1 wheel rev/s * gear 10
  EXPECT_FLOAT_EQ(r->vel, -10.0f);  // mirrored motor
  EXPECT_EQ(odrive::decodeSetControllerMode(out[2])->control, odrive::ControlMode::kVelocity);
  EXPECT_EQ(odrive::decodeSetAxisState(out[3])->state, odrive::AxisState::kClosedLoopControl);
  n = link.commandFrames(0.02, WheelSpeeds{}, false, 0, out);
  EXPECT_EQ(n, 2u);
}

TEST(MotorLinkODrive, HeartbeatsFaultsAndEStop) {
  MotorLinkParams p;
  p.profile = can::Profile::kODrive;
  MotorLink link(p);
  const auto hb = [](std::uint8_t node, std::uint32_t err, odrive::AxisState s) {
    return odrive::encode(odrive::Heartbeat{node, err, s, 0, false});
  };
  link.onFrame(1.0, hb(0, 0, odrive::AxisState::kClosedLoopControl));
  EXPECT_EQ(link.feedback().heartbeat_t, kNever);  // right axis never seen
  link.onFrame(1.05, hb(1, 0, odrive::AxisState::kClosedLoopControl));
  EXPECT_DOUBLE_EQ(link.feedback().heartbeat_t, 1.0);  // the oldest
  EXPECT_TRUE(link.feedback().running);
  link.onFrame(1.1, hb(1, odrive::kErrorEstopRequested, odrive::AxisState::kIdle));
  EXPECT_FALSE(link.feedback().fault);  // our own e-stop is not a fault
  link.onFrame(1.2, hb(0, odrive::kErrorDcBusOverCurrent, odrive::AxisState::kIdle));
  EXPECT_TRUE(link.feedback().fault);
  EXPECT_EQ(link.feedback().fault_code, odrive::kErrorDcBusOverCurrent);

  Frames out;
  link.commandFrames(1.21, WheelSpeeds{}, false, 0, out);  // consume the initial arming
  std::size_t n = link.commandFrames(1.22, WheelSpeeds{5.0, 5.0}, true, 0, out);
  ASSERT_EQ(n, 4u);
  EXPECT_EQ(odrive::decodeSetInputVel(out[0])->vel, 0.0f);  // zero velocity first
  EXPECT_EQ(odrive::decodeSetInputVel(out[1])->vel, 0.0f);
  EXPECT_TRUE(odrive::decodeEstop(out[2]).has_value());
  n = link.commandFrames(1.24, WheelSpeeds{}, true, 0, out);
  EXPECT_EQ(n, 2u);  // Estop only once per e-stop
  n = link.resetFrames(out);
  ASSERT_EQ(n, 2u);
  EXPECT_TRUE(odrive::decodeClearErrors(out[0]).has_value());
  EXPECT_FALSE(link.feedback().fault);
  n = link.commandFrames(1.26, WheelSpeeds{}, false, 0, out);
  EXPECT_EQ(n, 6u);  // re-armed after the reset
}

TEST(MotorLinkODrive, EncoderEstimatesAndNan) {
  MotorLinkParams p;
  p.profile = can::Profile::kODrive;
  p.gear_ratio = 2.0;
  MotorLink link(p);
  link.onFrame(0.5, odrive::encode(odrive::EncoderEstimates{1, 4.0f, -2.0f}));
  EXPECT_NEAR(link.feedback().measured.right, 2.0 * M_PI, 1e-6);  // -2 rev/s mirrored, / gear 2
  EXPECT_NEAR(link.feedback().right_pos, -4.0 * M_PI, 1e-6);
  EXPECT_DOUBLE_EQ(link.feedback().encoder_t, 0.5);
  link.onFrame(0.6, odrive::encode(odrive::EncoderEstimates{0, NAN, 0.0f}));
  EXPECT_TRUE(link.feedback().fault);
}

TEST(MotorLinkParams, Validation) {
  MotorLinkParams p;
  EXPECT_TRUE(p.validate().ok());
  p.odrive_right_node = p.odrive_left_node;
  EXPECT_FALSE(p.validate().ok());
  p = MotorLinkParams{};
  p.native_node = 0;
  ASSERT_FALSE(p.validate().ok());
  EXPECT_NE(p.validate().error().message.find("native_node"), std::string::npos);
}

}  // namespace
}  // namespace pecman::onboard
