// Conversion between the project's CanFrame and Linux `struct can_frame`.
// Driver-only (needs <linux/can.h>).
#pragma once

#include <linux/can.h>

#include <cstring>
#include <optional>

#include "shared/can/can_frame.hpp"

namespace pecman::can_driver {

/// CanFrame -> struct can_frame. dlc above 8 is clamped to 8; the id is
/// masked to its format's width.
inline ::can_frame toLinux(const can::CanFrame& f) {
  ::can_frame out;
  std::memset(&out, 0, sizeof out);
  out.can_id = f.extended ? ((f.id & CAN_EFF_MASK) | CAN_EFF_FLAG) : (f.id & CAN_SFF_MASK);
  out.can_dlc = f.dlc <= 8 ? f.dlc : 8;
  std::memcpy(out.data, f.data.data(), out.can_dlc);
  return out;
}

/// struct can_frame -> CanFrame; nullopt for error and remote (RTR) frames.
inline std::optional<can::CanFrame> fromLinux(const ::can_frame& in) {
  if ((in.can_id & (CAN_ERR_FLAG | CAN_RTR_FLAG)) != 0) return std::nullopt;
  can::CanFrame f;
  f.extended = (in.can_id & CAN_EFF_FLAG) != 0;
  f.id = in.can_id & (f.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
  f.dlc = in.can_dlc <= 8 ? in.can_dlc : 8;
  std::memcpy(f.data.data(), in.data, f.dlc);
  return f;
}

}  // namespace pecman::can_driver
