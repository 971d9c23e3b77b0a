#include "onboard/drivers/can/can_bus.hpp"

namespace pecman::can_driver {

const char* toString(SendStatus s) {
  switch (s) {
    case SendStatus::kOk: return "ok";
    case SendStatus::kBusDown: return "bus down";
    case SendStatus::kQueueFull: return "queue full";
    case SendStatus::kError: return "error";
  }
  return "unknown";
}

const char* toString(RecvStatus s) {
  switch (s) {
    case RecvStatus::kFrame: return "frame";
    case RecvStatus::kEmpty: return "empty";
    case RecvStatus::kBusDown: return "bus down";
    case RecvStatus::kError: return "error";
  }
  return "unknown";
}

core::Result<std::unique_ptr<CanBus>> openCanBus(std::string_view spec) {
  constexpr std::string_view kSocketCan = "socketcan:";
  constexpr std::string_view kUnix = "unix:";
  if (spec.substr(0, kSocketCan.size()) == kSocketCan) {
    return openSocketCan(std::string(spec.substr(kSocketCan.size())));
  }
  if (spec.substr(0, kUnix.size()) == kUnix) {
    return openUnixBus(std::string(spec.substr(kUnix.size())));
  }
  return core::makeError("CAN bus '" + std::string(spec) +
                         "': expected 'socketcan:<interface>' (e.g. socketcan:vcan0) or "
                         "'unix:<directory>' (e.g. unix:/run/pecman/bus0)");
}

}  // namespace pecman::can_driver
