// ExternalEStop: the external e-stop inputs (the /<robot>/estop topic, a
// native CAN EStop frame from another node), edge-latched.
//
// Every assert is remembered until the supervisor has seen it: an assert
// followed by a release before the next step() of the control core still
// makes the next supervisor step see "external" (and so latch). The level
// (asserted now or not) is kept per source; a release only clears the level
// of its own source. triggerTime() is the arrival time of the assert that
// made the input active (the e-stop latency is measured from it). Pure,
// O(1), no allocation, no clock (times passed in). Single-threaded: the
// control-loop thread owns it.
//
// Native EStop frames (docs/CAN.md "EStop"): a frame on id 0x001 (standard)
// is classified by classifyEStopFrame(). A frame that is not exactly the
// documented shape - dlc != 4, or reserved flag bits 1-7 set - is
// malformed: it is counted, kept for the log, and treated as an ASSERT
// (fail safe: the robot stops, a reset is needed, and the log says why).
// Only a well-formed frame with flags 0x00 releases.
#pragma once

#include <cstdint>

#include "onboard/core/estop_supervisor.hpp"
#include "shared/can/can_frame.hpp"

namespace pecman::onboard {

enum class EStopFrameKind : std::uint8_t {
  kNotEStop,      ///< another id (or an extended frame): not for us
  kOwn,           ///< well-formed, source_node = host (our own frame seen back)
  kAssert,        ///< well-formed, flags 0x01, from another node
  kRelease,       ///< well-formed, flags 0x00, from another node
  kBadDlc,        ///< id 0x001 with dlc != 4: malformed, treated as assert
  kReservedBits,  ///< dlc 4 but flag bits 1-7 not zero: malformed, treated as assert
};
const char* toString(EStopFrameKind k);

/// Pure classification of a received frame against the native EStop layout.
EStopFrameKind classifyEStopFrame(const can::CanFrame& f);
inline bool isMalformed(EStopFrameKind k) {
  return k == EStopFrameKind::kBadDlc || k == EStopFrameKind::kReservedBits;
}

class ExternalEStop {
 public:
  enum Source : std::uint8_t { kTopic = 0, kCan = 1, kSourceCount = 2 };

  /// One assert (active) or release from `s` received at t [s].
  void set(Source s, double t, bool active);
  /// A native CAN frame received at t: EStop frames act (malformed ones
  /// assert and are counted); returns the classification. Other frames
  /// (kNotEStop, kOwn) change nothing.
  EStopFrameKind onCanFrame(double t, const can::CanFrame& f);
  /// What the supervisor sees: a source asserted now, or an assert not yet
  /// consumed.
  bool active() const { return pending_ || level_[kTopic] || level_[kCan]; }
  /// The supervisor has stepped with active(): forget the pending edge.
  void consume() { pending_ = false; }
  /// Arrival time of the assert that made the input active (kNever if never).
  double triggerTime() const { return trigger_t_; }

  std::uint64_t malformedFrames() const { return malformed_; }
  /// The last malformed EStop frame (valid if malformedFrames() > 0).
  const can::CanFrame& lastMalformed() const { return last_malformed_; }

 private:
  bool level_[kSourceCount] = {false, false};
  bool pending_ = false;
  double trigger_t_ = kNever;
  std::uint64_t malformed_ = 0;
  can::CanFrame last_malformed_{};
};

}  // namespace pecman::onboard
