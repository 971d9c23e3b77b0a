// pecman-demo: the one-command full-system demo (docs/DEMO.md).
//
//   pecman-demo [--robots 4] [--scenario building] [--time-limit 240] [--out out/demo] [--headless] ...
//
// Starts pecman-world, pecman-central and per robot pecman-onboard +
// pecman-motor-sim as separate processes on a private loopback DDS domain,
// supervises them until every robot reached its goal (or the time limit,
// a failure, Ctrl-C), stops them cleanly and writes metrics, logs and
// pictures. `pecman-demo --help` lists the options and exit codes.
#include <cstdio>

#include "tools/demo/demo_run.hpp"
#include "tools/sim/cli_args.hpp"

int main(int argc, char** argv) {
  pecman::demo::DemoOptions o;
  try {
    o = pecman::demo::parseOptions(argc, argv);
  } catch (const pecman::tools::CliError& e) {
    std::fprintf(stderr, "pecman-demo: %s (see --help)\n", e.what());
    return 2;
  }
  return pecman::demo::runDemo(o);
}
