// pecman-onboard-probe: the test driver for a running pecman-onboard.
//
// It plays the rest of the system for one robot: a DDS participant that
// publishes the plan, poses (integrated from the motor simulator's wheel
// feedback on the CAN bus), central heartbeats, optionally the map and
// synthetic scans, and /<robot>/estop; and a CAN listener on the robot's
// bus that classifies every frame pecman-onboard sends. Scenarios (see
// kScenarios in probe.cpp) drive a plan, trigger one e-stop source, check
// the zero-velocity frames arrive within the source's deadline (+ slack),
// that the e-stop stays latched after the source recovers (every velocity
// frame zero, /<robot>/estop_state active with the reason bit), and that
// an explicit reset (/<robot>/estop false) makes the robot drive again.
// Used by the integration tests (tests/integration/onboard) and inside the
// HIL VM (tests/hil/scenarios/onboard_*.sh). Test tooling: allocates,
// single-threaded (one poll loop), reports timings, never asserts them
// beyond the functional deadline.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "onboard/app/config.hpp"

namespace pecman::onboard::probe {

struct ProbeOptions {
  app::OnboardConfig cfg;     ///< the onboard's own config (robot, frames, bus, profile, timeouts)
  std::string scenario;       ///< see scenarioNames()
  double slack = 0.1;         ///< [s] allowed beyond each deadline (TCG VMs need more)
  double start_timeout = 30;  ///< [s] until the robot drives (DDS discovery included)
  int repeat = 20;            ///< latency: e-stop/reset cycles
  std::string latency_source = "external";  ///< latency: external (/estop true) or central (heartbeat stops)
  std::optional<std::uint32_t> domain_id;
  std::string trigger_cmd;    ///< bus-down: shell command that takes the bus down
  std::string recover_cmd;    ///< bus-down: ... and brings it back
  int motor_pid = 0;          ///< motor-lost: the motor simulator (SIGSTOP, later SIGCONT)
  std::string log_file;       ///< every frame seen, candump -l format
  std::string log_iface = "can0";  ///< interface name written into the log
  bool verbose = false;
};

struct ProbeReport {
  bool ok = true;
  std::vector<std::string> failures;
  std::vector<std::string> notes;
  std::vector<std::pair<std::string, double>> metrics;  ///< name, value (seconds unless named *_m etc.)
};

const std::vector<std::string>& scenarioNames();
ProbeReport runProbe(const ProbeOptions& o);

}  // namespace pecman::onboard::probe
