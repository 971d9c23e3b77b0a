#include "shared/can/native_protocol.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace pecman::can::native {
namespace {

// Each row: a message, the exact frame the documented layout (docs/CAN.md)
// gives for it. Encoding must produce the frame; decoding the frame must
// give the message back.
struct Row {
  const char* name;
  CanFrame frame;
};

CanFrame bytes(std::uint32_t id, std::vector<std::uint8_t> d) {
  CanFrame f;
  f.id = id;
  f.dlc = static_cast<std::uint8_t>(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) f.data[i] = d[i];
  return f;
}

TEST(NativeProtocol, EStopLayout) {
  const EStop m{true, 0, 0x0102};
  EXPECT_EQ(encode(m), bytes(0x001, {0x01, 0x00, 0x02, 0x01}));
  EXPECT_EQ(decodeEStop(encode(m)), m);
  const EStop release{false, 3, 0};
  EXPECT_EQ(decodeEStop(encode(release)), release);
}

TEST(NativeProtocol, FixedLayoutsRoundTrip) {
  const DriveControl dc{5, DriveCommand::kClearFaults};
  EXPECT_EQ(encode(dc), bytes(0x025, {0x01, 0x00}));
  EXPECT_EQ(decodeDriveControl(encode(dc)), dc);

  const Fault fault{2, FaultCode::kOvercurrent, 1, -1234};
  EXPECT_EQ(encode(fault), bytes(0x082, {0x01, 0x01, 0x2E, 0xFB}));
  EXPECT_EQ(decodeFault(encode(fault)), fault);

  const Encoder enc{1, -5, 0x12345678};
  EXPECT_EQ(encode(enc), bytes(0x181, {0xFB, 0xFF, 0xFF, 0xFF, 0x78, 0x56, 0x34, 0x12}));
  EXPECT_EQ(decodeEncoder(encode(enc)), enc);

  const Heartbeat hb{1, NodeState::kFault, FaultCode::kOvertemperature, 200, kHeartbeatFlagEStop};
  EXPECT_EQ(encode(hb), bytes(0x701, {0x04, 0x04, 200, 0x02}));
  EXPECT_EQ(decodeHeartbeat(encode(hb)), hb);
}

TEST(NativeProtocol, WheelCommandScalingAndSaturation) {
  struct Case {
    double in;
    std::int16_t raw;
  };
  const Case cases[] = {{0.0, 0},        {1.0, 100},       {-2.345, -235}, {0.004, 0},
                        {0.006, 1},      {327.67, 32767},  {1e6, 32767},   {-1e6, -32768},
                        {NAN, 0},        {INFINITY, 32767}};
  for (const Case& c : cases) {
    WheelCommand m;
    m.node = 3;
    m.left = c.in;
    m.right = -c.in;
    m.seq = 42;
    const CanFrame f = encode(m);
    ASSERT_EQ(f.id, 0x103u);
    ASSERT_EQ(f.dlc, 6);
    EXPECT_EQ(getI16(f, 0), c.raw) << "left " << c.in;
    EXPECT_EQ(f.data[4], 42);
    const auto back = decodeWheelCommand(f);
    ASSERT_TRUE(back.has_value());
    EXPECT_DOUBLE_EQ(back->left, c.raw * kVelLsb);
    EXPECT_EQ(back->mode, 1);
  }
}

TEST(NativeProtocol, WheelStateRoundTripWithinResolution) {
  const WheelState m{7, 12.345, -0.01, 3.21, -9.99};
  const auto back = decodeWheelState(encode(m));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->node, 7);
  EXPECT_NEAR(back->left_vel, m.left_vel, kVelLsb / 2);
  EXPECT_NEAR(back->right_vel, m.right_vel, kVelLsb / 2);
  EXPECT_NEAR(back->left_current, m.left_current, kCurrentLsb / 2);
  EXPECT_NEAR(back->right_current, m.right_current, kCurrentLsb / 2);
}

TEST(NativeProtocol, DecodersRejectWrongIdDlcAndExtended) {
  CanFrame f = encode(Heartbeat{1, NodeState::kRunning, FaultCode::kNone, 0, 0});
  f.dlc = 3;
  EXPECT_FALSE(decodeHeartbeat(f).has_value());
  f.dlc = 4;
  f.extended = true;
  EXPECT_FALSE(decodeHeartbeat(f).has_value());
  f.extended = false;
  f.id = 0x710;  // node 16 is out of range
  EXPECT_FALSE(decodeHeartbeat(f).has_value());
  EXPECT_FALSE(decodeEncoder(encode(EStop{})).has_value());
}

TEST(NativeProtocol, EncoderDeltaAcrossWrap) {
  EXPECT_NEAR(encoderDelta(2147483600, -2147483600), 96 * kPosLsb, 1e-12);
  EXPECT_NEAR(encoderDelta(10, -10), -20 * kPosLsb, 1e-12);
}

TEST(NativeProtocol, EStopHasTheLowestId) {
  for (std::uint32_t base : {kIdDriveControl, kIdFault, kIdWheelCommand, kIdEncoder,
                             kIdWheelState, kIdHeartbeat}) {
    EXPECT_LT(kIdEStop, base);
  }
}

}  // namespace
}  // namespace pecman::can::native
