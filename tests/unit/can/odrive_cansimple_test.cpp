#include "shared/can/odrive_cansimple.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace pecman::can::odrive {
namespace {

TEST(ODrive, IdLayout) {
  EXPECT_EQ(makeId(0, Cmd::kHeartbeat), 0x001u);
  EXPECT_EQ(makeId(1, Cmd::kSetInputVel), 0x02Du);
  EXPECT_EQ(makeId(3, Cmd::kClearErrors), 0x078u);
  EXPECT_EQ(makeId(63, Cmd::kGetEncoderEstimates), 0x7E9u);
  EXPECT_EQ(nodeOf(0x7E9), 63);
  EXPECT_EQ(cmdOf(0x7E9), 0x09);
}

TEST(ODrive, SetInputVelBytesAreLittleEndianFloats) {
  const CanFrame f = encode(SetInputVel{1, 1.0f, -2.0f});
  ASSERT_EQ(f.dlc, 8);
  // 1.0f = 0x3F800000, -2.0f = 0xC0000000
  const std::uint8_t expect[8] = {0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x00, 0xC0};
  EXPECT_EQ(std::memcmp(f.data.data(), expect, 8), 0);
  const auto back = decodeSetInputVel(f);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->vel, 1.0f);
  EXPECT_EQ(back->torque_ff, -2.0f);
  EXPECT_EQ(back->node, 1);
}

TEST(ODrive, RoundTripTable) {
  for (std::uint8_t node : {std::uint8_t{0}, std::uint8_t{1}, std::uint8_t{17}, std::uint8_t{63}}) {
    const Heartbeat hb{node, kErrorWatchdogExpired | kErrorMotorOverTemp, AxisState::kIdle, 3, true};
    EXPECT_EQ(decodeHeartbeat(encode(hb)), hb);
    EXPECT_EQ(encode(hb).data[4], 1);
    const SetAxisState sas{node, AxisState::kClosedLoopControl};
    EXPECT_EQ(decodeSetAxisState(encode(sas)), sas);
    EXPECT_EQ(encode(sas).data[0], 8);
    const SetControllerMode scm{node, ControlMode::kVelocity, InputMode::kVelRamp};
    EXPECT_EQ(decodeSetControllerMode(encode(scm)), scm);
    EXPECT_EQ(decodeEstop(encode(Estop{node})), Estop{node});
    EXPECT_EQ(decodeClearErrors(encode(ClearErrors{node})), ClearErrors{node});
    const auto ee = decodeEncoderEstimates(encode(EncoderEstimates{node, 123.5f, -4.25f}));
    ASSERT_TRUE(ee.has_value());
    EXPECT_EQ(ee->pos, 123.5f);
    EXPECT_EQ(ee->vel, -4.25f);
  }
}

TEST(ODrive, NanSurvivesDecodingForTheConsumerToJudge) {
  const auto back = decodeEncoderEstimates(encode(EncoderEstimates{0, NAN, 1.0f}));
  ASSERT_TRUE(back.has_value());
  EXPECT_TRUE(std::isnan(back->pos));
}

TEST(ODrive, WrongDlcIsRejected) {
  CanFrame f = encode(SetInputVel{0, 1.0f, 0.0f});
  f.dlc = 4;
  EXPECT_FALSE(decodeSetInputVel(f).has_value());
  CanFrame e = encode(Estop{2});
  e.dlc = 1;  // firmware 0.6 may append a byte
  EXPECT_TRUE(decodeEstop(e).has_value());
  e.dlc = 2;
  EXPECT_FALSE(decodeEstop(e).has_value());
}

}  // namespace
}  // namespace pecman::can::odrive
