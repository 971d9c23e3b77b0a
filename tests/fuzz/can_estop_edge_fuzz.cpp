// Fuzz target can_estop_edge: the onboard ControlCore (native profile) fed
// any sequence of CAN frames, /estop topic samples, control steps and reset
// requests, after it has armed and is driving.
//
// Input: a sequence of operations, one tag byte each (tag % 4):
//   0 CAN frame: a selector byte (0: id 0x001 standard, 1: id 0x001
//     extended, 2: the motor heartbeat 0x701, else: id = u16 & 0x7FF), a
//     dlc byte (% 10: also 9, "more than 8"), then min(dlc, 8) data bytes;
//   1 step: dt = (u8 + 1) * 0.1 ms, all other sources fed fresh first;
//   2 reset request;
//   3 /estop topic sample: one byte, bit 0 = true/false.
// The oracle classifies EStop frames itself from docs/CAN.md: on id 0x001
// (standard) only a dlc-4 frame with flags 0x00 from another node is a
// release, only a dlc-4 frame with flags 0x00/0x01 from node 0 is our own
// (ignored); every other frame on that id is an assert (malformed ones
// included).
// Properties:
//   - after an assert edge (CAN or topic), every step is latched, active and
//     commands zero velocity (an EStop assert frame, no mode-1 command
//     with a non-zero wheel speed) until a reset request succeeds;
//   - a reset succeeds only when no assert is pending since the last step
//     and neither source is asserted now (by the oracle's reading).
#include <vector>

#include "onboard/core/control_core.hpp"
#include "shared/can/native_protocol.hpp"
#include "tests/fuzz/byte_reader.hpp"
#include "tests/fuzz/fuzz_target.hpp"

namespace {

using namespace pecman;
using onboard::ControlCore;
using onboard::TickOutput;
using fuzz::fuzzCheck;
namespace native = can::native;

enum class Oracle { kNone, kOwn, kAssert, kRelease };

// docs/CAN.md "EStop", independently of classifyEStopFrame.
Oracle oracle(const can::CanFrame& f) {
  if (f.extended || f.id != native::kIdEStop) return Oracle::kNone;
  const bool shape = f.dlc == 4 && (f.data[0] == 0x00 || f.data[0] == 0x01);
  if (shape && f.data[1] == native::kHostNode) return Oracle::kOwn;
  if (shape && f.data[0] == 0x00) return Oracle::kRelease;
  return Oracle::kAssert;
}

can::CanFrame frameFrom(fuzz::ByteReader& in) {
  can::CanFrame f;
  switch (in.u8()) {
    case 0: f.id = native::kIdEStop; break;
    case 1: f.id = native::kIdEStop; f.extended = true; break;
    case 2: f.id = native::kIdHeartbeat + 1; break;
    default: f.id = in.u16() & can::kMaxStandardId; break;
  }
  f.dlc = static_cast<std::uint8_t>(in.u8() % 10);
  for (std::uint8_t i = 0; i < f.dlc && i < 8; ++i) f.data[i] = in.u8();
  return f;
}

struct Harness {
  ControlCore core{onboard::ControlParams{}};
  std::vector<core::Vec2> path{{0.0, 0.0}, {50.0, 0.0}};
  double t = 0.0;

  void feed() {
    (void)core.onPlan(t, path);
    core.onPose(t, core::Pose2{});
    core.onCentralHeartbeat(t);
    core.onCanFrame(t, native::encode(native::Heartbeat{1, native::NodeState::kRunning,
                                                        native::FaultCode::kNone, 0, 0}));
  }
  const TickOutput& step(double dt) {
    t += dt;
    feed();
    return core.step(t);
  }
};

void checkStopped(const TickOutput& out) {
  fuzzCheck(out.estop.latched && out.estop.active, "an e-stop assert edge did not latch");
  bool estop_frame = false;
  for (const can::CanFrame& f : out.frames) {
    if (const auto e = native::decodeEStop(f); e && e->active) estop_frame = true;
    if (const auto w = native::decodeWheelCommand(f)) {
      fuzzCheck(w->mode == 0 || (w->left == 0.0 && w->right == 0.0),
                "velocity commanded while latched");
    }
  }
  fuzzCheck(estop_frame, "no EStop assert frame while latched");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Harness h;
  for (int i = 0; i < 5; ++i) h.step(0.02);  // armed and driving
  fuzzCheck(!h.core.last().estop.active, "the harness did not arm");

  fuzz::ByteReader in(data, size);
  bool pending = false;    // an assert since the last step
  bool latched = false;    // the oracle's latch
  bool can_level = false;  // last EStop frame from another node asserted
  bool topic_level = false;
  bool reset_since_step = false;  // core.last() is older than a successful reset
  for (int ops = 0; in.remaining() > 0 && ops < 4096; ++ops) {
    switch (in.u8() % 4) {
      case 0: {
        const can::CanFrame f = frameFrom(in);
        const Oracle o = oracle(f);
        if (o == Oracle::kAssert) pending = can_level = true;
        if (o == Oracle::kRelease) can_level = false;
        h.core.onCanFrame(h.t, f);
        break;
      }
      case 1: {
        const TickOutput& out = h.step((in.u8() + 1) * 1e-4);
        latched = latched || pending;
        pending = false;
        reset_since_step = false;
        if (latched) checkStopped(out);
        break;
      }
      case 2: {
        const bool was_latched = h.core.last().estop.latched && !reset_since_step;
        const std::uint32_t blocking = h.core.requestReset(h.t);
        if (blocking == 0 && was_latched) {
          fuzzCheck(!pending && !can_level && !topic_level,
                    "reset succeeded with an external e-stop asserted or pending");
          latched = false;
          reset_since_step = true;
        }
        break;
      }
      default: {
        const bool active = in.boolean();
        if (active) pending = true;
        topic_level = active;
        h.core.setExternalEStop(h.t, active);
        break;
      }
    }
  }
  return 0;
}
