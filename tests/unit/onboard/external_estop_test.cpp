// ExternalEStop: edge latching of the external e-stop inputs and the
// classification of native EStop frames (docs/CAN.md "EStop").
#include "onboard/core/external_estop.hpp"

#include <gtest/gtest.h>

#include "onboard/core/control_core.hpp"
#include "shared/can/native_protocol.hpp"

namespace pecman::onboard {
namespace {

namespace native = can::native;

can::CanFrame estopFrame(std::uint8_t flags, std::uint8_t source, std::uint8_t dlc = 4) {
  can::CanFrame f = native::encode(native::EStop{false, source, 0});
  can::putU8(f, 0, flags);
  f.dlc = dlc;
  return f;
}

TEST(ExternalEStop, ClassifiesEveryEStopFrameShape) {
  EXPECT_EQ(classifyEStopFrame(estopFrame(0x01, 5)), EStopFrameKind::kAssert);
  EXPECT_EQ(classifyEStopFrame(estopFrame(0x00, 5)), EStopFrameKind::kRelease);
  EXPECT_EQ(classifyEStopFrame(estopFrame(0x01, 0)), EStopFrameKind::kOwn);
  EXPECT_EQ(classifyEStopFrame(estopFrame(0x00, 0)), EStopFrameKind::kOwn);
  for (int bits : {0x02, 0x03, 0x80, 0xFF}) {
    const auto flags = static_cast<std::uint8_t>(bits);
    EXPECT_EQ(classifyEStopFrame(estopFrame(flags, 5)), EStopFrameKind::kReservedBits)
        << int{flags};
    EXPECT_EQ(classifyEStopFrame(estopFrame(flags, 0)), EStopFrameKind::kReservedBits)
        << int{flags};
  }
  for (int dlc = 0; dlc <= 8; ++dlc) {
    if (dlc == 4) continue;
    EXPECT_EQ(classifyEStopFrame(estopFrame(0x00, 5, static_cast<std::uint8_t>(dlc))),
              EStopFrameKind::kBadDlc)
        << dlc;
  }
  can::CanFrame ext = estopFrame(0x01, 5);
  ext.extended = true;
  EXPECT_EQ(classifyEStopFrame(ext), EStopFrameKind::kNotEStop);
  EXPECT_EQ(classifyEStopFrame(can::makeFrame(0x002, 4)), EStopFrameKind::kNotEStop);
}

TEST(ExternalEStop, AnAssertStaysActiveUntilConsumedWhateverFollows) {
  ExternalEStop e;
  EXPECT_FALSE(e.active());
  e.set(ExternalEStop::kTopic, 1.0, true);
  e.set(ExternalEStop::kTopic, 1.001, false);
  EXPECT_TRUE(e.active());  // the edge is pending
  EXPECT_EQ(e.triggerTime(), 1.0);
  e.consume();
  EXPECT_FALSE(e.active());
  // A release of one source does not clear the other's level.
  e.onCanFrame(2.0, estopFrame(0x01, 5));
  e.set(ExternalEStop::kTopic, 2.1, false);
  e.consume();
  EXPECT_TRUE(e.active());
  EXPECT_EQ(e.triggerTime(), 2.0);
  e.onCanFrame(2.2, estopFrame(0x00, 5));
  EXPECT_FALSE(e.active());
}

TEST(ExternalEStop, TriggerTimeIsTheFirstAssertWhileActive) {
  ExternalEStop e;
  e.onCanFrame(3.0, estopFrame(0x01, 5));
  e.onCanFrame(3.02, estopFrame(0x01, 5));  // repeated while asserted
  e.consume();
  EXPECT_EQ(e.triggerTime(), 3.0);
}

TEST(ExternalEStop, MalformedFramesAreCountedKeptAndAssert) {
  ExternalEStop e;
  EXPECT_EQ(e.onCanFrame(1.0, estopFrame(0x02, 5)), EStopFrameKind::kReservedBits);
  EXPECT_EQ(e.onCanFrame(1.1, estopFrame(0x00, 5, 8)), EStopFrameKind::kBadDlc);
  EXPECT_EQ(e.malformedFrames(), 2u);
  EXPECT_EQ(e.lastMalformed().dlc, 8);
  e.consume();
  EXPECT_TRUE(e.active());
  EXPECT_EQ(e.triggerTime(), 1.0);
  EXPECT_EQ(e.onCanFrame(1.2, estopFrame(0x00, 5)), EStopFrameKind::kRelease);
  EXPECT_FALSE(e.active());
  EXPECT_EQ(e.malformedFrames(), 2u);
}

TEST(ExternalEStop, OwnFramesAndOtherIdsChangeNothing) {
  ExternalEStop e;
  e.onCanFrame(1.0, estopFrame(0x01, native::kHostNode));
  e.onCanFrame(1.0, native::encode(native::Heartbeat{}));
  EXPECT_FALSE(e.active());
  EXPECT_EQ(e.malformedFrames(), 0u);
}

// The topic path through the core: true then false before the next step
// still latches, and the latch keeps the arrival time of the assert.
TEST(ExternalEStop, CoreTopicTrueThenFalseBeforeTheStepLatches) {
  ControlParams p;
  p.supervisor.enabled =
      kReasonAll & ~(kReasonPlanStale | kReasonPoseStale | kReasonCentralLost | kReasonMotorLost);
  ControlCore core(p);
  EXPECT_FALSE(core.step(0.0).estop.active);
  core.setExternalEStop(0.013, true);
  core.setExternalEStop(0.014, false);
  EXPECT_NE(core.pendingReasons(0.015) & kReasonExternal, 0u);
  const TickOutput& out = core.step(0.02);
  EXPECT_TRUE(out.estop.latched);
  EXPECT_EQ(out.estop.first_reason, kReasonExternal);
  EXPECT_EQ(core.external().triggerTime(), 0.013);
  EXPECT_TRUE(core.step(0.04).estop.latched);
  EXPECT_EQ(core.requestReset(0.05), 0u);
  EXPECT_FALSE(core.step(0.06).estop.active);
}

}  // namespace
}  // namespace pecman::onboard
