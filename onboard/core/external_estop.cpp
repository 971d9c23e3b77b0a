#include "onboard/core/external_estop.hpp"

#include "shared/can/native_protocol.hpp"

namespace pecman::onboard {

namespace native = can::native;

const char* toString(EStopFrameKind k) {
  switch (k) {
    case EStopFrameKind::kNotEStop: return "not an EStop frame";
    case EStopFrameKind::kOwn: return "own EStop frame";
    case EStopFrameKind::kAssert: return "EStop assert";
    case EStopFrameKind::kRelease: return "EStop release";
    case EStopFrameKind::kBadDlc: return "EStop frame with dlc != 4";
    case EStopFrameKind::kReservedBits: return "EStop frame with reserved flag bits set";
  }
  return "unknown";
}

EStopFrameKind classifyEStopFrame(const can::CanFrame& f) {
  if (f.extended || f.id != native::kIdEStop) return EStopFrameKind::kNotEStop;
  if (f.dlc != 4) return EStopFrameKind::kBadDlc;
  const std::uint8_t flags = can::getU8(f, 0);
  if ((flags & ~std::uint8_t{1}) != 0) return EStopFrameKind::kReservedBits;
  if (can::getU8(f, 1) == native::kHostNode) return EStopFrameKind::kOwn;
  return (flags & 1) != 0 ? EStopFrameKind::kAssert : EStopFrameKind::kRelease;
}

void ExternalEStop::set(Source s, double t, bool active) {
  if (active) {
    if (!this->active()) trigger_t_ = t;
    pending_ = true;
  }
  level_[s] = active;
}

EStopFrameKind ExternalEStop::onCanFrame(double t, const can::CanFrame& f) {
  const EStopFrameKind k = classifyEStopFrame(f);
  switch (k) {
    case EStopFrameKind::kAssert: set(kCan, t, true); break;
    case EStopFrameKind::kRelease: set(kCan, t, false); break;
    case EStopFrameKind::kBadDlc:
    case EStopFrameKind::kReservedBits:
      ++malformed_;
      last_malformed_ = f;
      set(kCan, t, true);
      break;
    case EStopFrameKind::kNotEStop:
    case EStopFrameKind::kOwn: break;
  }
  return k;
}

}  // namespace pecman::onboard
