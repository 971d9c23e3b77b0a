// CanWatch: listens on every robot's unix CAN bus (one more endpoint, like
// pecman-world) and records, stamped on arrival with CLOCK_MONOTONIC:
// the host's EStop frames (0x001, native profile) and motor-controller
// heartbeats (0x700 + node). Used for readiness ("the motor simulator
// talks") and for e-stop latencies measured on the wire.
//
// Design: one thread ("demo-canwatch") blocks in epoll on the bus fds and an
// eventfd for stop; per robot it keeps the newest motor heartbeat time and
// the list of e-stop onsets (an EStop(active) frame after none for 0.1 s,
// after an EStop(release), or one that adds a reason bit). Queries copy under a mutex from any thread.
// Frames lost on a full unix socket queue (10 datagrams) are only missed
// here; the onboard repeats EStop every tick while latched.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "onboard/drivers/can/can_bus.hpp"
#include "shared/core/result.hpp"

namespace pecman::demo {

struct EstopOnset {
  double t = 0.0;             ///< CLOCK_MONOTONIC [s] at arrival
  std::uint16_t reasons = 0;  ///< the frame's reason bits (onboard EStopReason, low 16 bits)
};

class CanWatch {
 public:
  /// `buses[i]` = "unix:DIR" of robot i.
  static core::Result<std::unique_ptr<CanWatch>> open(const std::vector<std::string>& buses);
  ~CanWatch();
  void stop();
  double lastMotorHeartbeat(std::size_t robot) const;  ///< monotonic s, -1 if none yet
  std::vector<EstopOnset> onsets(std::size_t robot) const;
  std::uint64_t frames() const;

 private:
  CanWatch() = default;
  void run();
  std::vector<std::unique_ptr<can_driver::CanBus>> buses_;
  int epoll_ = -1;
  int stop_fd_ = -1;
  std::thread thread_;
  mutable std::mutex mu_;
  std::vector<double> motor_hb_;
  std::vector<double> last_estop_;
  std::vector<bool> last_estop_active_;
  std::vector<std::vector<EstopOnset>> onsets_;
  std::vector<std::uint16_t> last_reasons_;
  std::uint64_t frames_ = 0;
};

}  // namespace pecman::demo
