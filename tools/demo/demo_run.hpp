// The demo run: set-up, start-up, the supervision loop, faults, shutdown,
// metrics and pictures. Single-threaded apart from the Observer and
// CanWatch threads; signals (SIGINT, SIGTERM, SIGCHLD) arrive through a
// signalfd polled by the loop at a 50 ms tick.
#pragma once

#include "tools/demo/demo_config.hpp"

namespace pecman::demo {

/// Runs the demo; returns the process exit status (see pecman-demo --help).
int runDemo(const DemoOptions& o);

}  // namespace pecman::demo
