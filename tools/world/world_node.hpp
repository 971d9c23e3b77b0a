// WorldNode: the pecman-world process around the pure core.
//
// Threads (all created in start(), joined in the destructor / after run()):
//   main      run(): one epoll over a timerfd at 1/dt (CLOCK_MONOTONIC,
//             periodic: no cumulative drift), a signalfd (SIGINT/SIGTERM) and
//             every CAN robot's bus fd. Bus readable -> decode encoder frames;
//             timer -> physics steps, then sensors/outputs due at this sim time.
//   dds-rx    only with cmd_vel robots: a dds::WaitSet over the /<robot>/cmd_vel
//             readers; stores the newest Twist per robot (mutex, tiny).
//   publish   Publisher::run(): writes pose/scan/map from the Outbox.
// Time: sim time advances by dt per physics step; each timer wake runs as
// many steps as timer expirations happened (catching up after a stall) but at
// most time.max_catch_up seconds' worth; the rest is skipped and counted
// (the world "froze" for that long). Stamps are CLOCK_REALTIME read at the
// wake that produced the state. Shutdown: a signal (or --duration) ends run()
// at the next wake; the other threads are stopped through their guard
// condition / condition variable, so exit takes one write at most (< 0.3 s).
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "shared/core/result.hpp"
#include "tools/world/world_builder.hpp"
#include "tools/world/world_config.hpp"

namespace pecman::world {

struct RunOptions {
  std::string record_dir;                ///< "" = no recording
  double duration = 0.0;                 ///< [s] of sim time; 0 = until a signal
  std::optional<std::uint32_t> domain_id;///< overrides dds.domain_id
  bool quiet = false;                    ///< no per-contact log lines
};

/// Runs the world until SIGINT/SIGTERM or the duration. Returns the process
/// exit status (0 clean, 1 set-up failure); messages go to stdout/stderr.
/// Blocks SIGINT/SIGTERM in the calling thread (before any DDS thread exists).
int runWorld(const WorldConfig& config, BuiltWorld world, const RunOptions& options);

}  // namespace pecman::world
