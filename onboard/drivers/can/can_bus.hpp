// CanBus: a non-blocking classic-CAN endpoint, SocketCAN or the Unix-datagram
// virtual bus, chosen by a spec string:
//
//   "socketcan:vcan0"          Linux SocketCAN raw socket on an interface
//   "unix:/run/pecman/bus0"    virtual bus: every endpoint that opens the
//                              same directory sees every other's frames
//
// Both carry the same 16-byte `struct can_frame` (see linux_can.hpp). An
// endpoint does not receive its own frames (SocketCAN's default without
// CAN_RAW_RECV_OWN_MSGS).
//
// Threads: send() may run in one thread while receive() runs in another
// (the onboard CAN receive thread and the control loop); each of the two
// from a single thread only. health() may be called from anywhere. Neither
// send() nor receive() blocks or allocates. fd() becomes readable when
// receive() may have something: register it with epoll (EPOLLIN) and call
// receive() until it returns kEmpty.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "shared/can/can_frame.hpp"
#include "shared/core/result.hpp"

namespace pecman::can_driver {

enum class SendStatus : std::uint8_t {
  kOk,
  kBusDown,    ///< interface down (ENETDOWN) or the virtual bus marked down
  kQueueFull,  ///< transmit queue full (ENOBUFS/EAGAIN): frame dropped
  kError,      ///< any other error (health().last_errno)
};
enum class RecvStatus : std::uint8_t {
  kFrame,   ///< `out` holds a data frame
  kEmpty,   ///< nothing more to read now
  kBusDown, ///< interface down
  kError,
};
const char* toString(SendStatus s);
const char* toString(RecvStatus s);

/// Snapshot of the bus state (error frames, write errors, counters).
struct BusHealth {
  bool down = false;           ///< last write/read failed with ENETDOWN (or the unix bus is marked down)
  bool bus_off = false;        ///< controller reported bus-off (CAN_ERR_BUSOFF) and did not restart yet
  bool error_passive = false;  ///< controller error-passive (CAN_ERR_CRTL_*_PASSIVE)
  std::uint64_t tx_frames = 0;
  std::uint64_t rx_frames = 0;
  std::uint64_t tx_dropped = 0;    ///< queue full, or (unix) a peer that could not take the frame
  std::uint64_t rx_ignored = 0;    ///< RTR, wrong size, error frames
  std::uint64_t error_frames = 0;
  int last_errno = 0;
};

class CanBus {
 public:
  virtual ~CanBus() = default;
  virtual SendStatus send(const can::CanFrame& f) = 0;
  virtual RecvStatus receive(can::CanFrame& out) = 0;
  virtual int fd() const = 0;
  virtual BusHealth health() const = 0;
  /// The spec this bus was opened with.
  virtual const std::string& spec() const = 0;
};

/// Opens a bus from a spec (see the file comment). Errors say what failed
/// and, for SocketCAN on a kernel without CAN, suggest the unix transport.
core::Result<std::unique_ptr<CanBus>> openCanBus(std::string_view spec);

core::Result<std::unique_ptr<CanBus>> openSocketCan(const std::string& interface);
core::Result<std::unique_ptr<CanBus>> openUnixBus(const std::string& directory);

}  // namespace pecman::can_driver
