// pecman-central: the fleet server (planner per robot, King coordinator).
//   pecman-central --config config/central.yaml [--log-level debug] [--state FILE]
// Exits 0 after SIGINT/SIGTERM (within a second), 2 on a bad command line or
// config, 1 if the server cannot start (DDS).
#include <pthread.h>
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "central/fleet/config.hpp"
#include "central/fleet/goal_state.hpp"
#include "central/fleet/log.hpp"
#include "central/fleet/server.hpp"
#include "shared/infra/text.hpp"

namespace {

void usage() {
  std::fprintf(stderr,
               "usage: pecman-central --config FILE.yaml [--log-level debug|info|warn|error] [--state FILE]\n"
               "  Plans for every robot of FILE.yaml over DDS (docs/CENTRAL.md).\n"
               "  --state FILE  accepted goals are kept in FILE; a restart resumes them\n"
               "                (e.g. /var/lib/pecman/central-goals.yaml)\n");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace pecman;
  std::string config_path, level_arg, state_path;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--config" || a == "--log-level" || a == "--state") && i + 1 < argc) {
      (a == "--config" ? config_path : a == "--state" ? state_path : level_arg) = argv[++i];
    } else if (a == "--help" || a == "-h") {
      usage();
      return 0;
    } else {
      std::fprintf(stderr, "pecman-central: unknown argument '%s'\n",
                   pecman::infra::printable(a).c_str());
      usage();
      return 2;
    }
  }
  if (config_path.empty()) {
    usage();
    return 2;
  }
  fleet::log::setThreadName("central");
  auto config = fleet::loadConfig(config_path);
  if (!config) {
    fleet::log::error(config.error().message);
    return 2;
  }
  auto level = fleet::log::parseLevel(level_arg.empty() ? config->log_level : level_arg);
  if (!level) {
    fleet::log::error((level_arg.empty() ? config_path + ": key 'log_level': " : "--log-level: ") +
                      level.error().message);
    return 2;
  }
  fleet::log::setLevel(*level);
  if (!state_path.empty()) {
    std::string warning;
    const int n = fleet::applyGoalState(state_path, *config, &warning);
    if (!warning.empty()) fleet::log::warn(warning);
    if (n > 0) fleet::log::info(state_path + ": resuming " + std::to_string(n) + " goal(s) of the previous run");
    config->state_file = state_path;
  }

  // Signals are taken synchronously by this thread (sigwait); every other
  // thread inherits the blocked mask.
  sigset_t sigs;
  sigemptyset(&sigs);
  sigaddset(&sigs, SIGINT);
  sigaddset(&sigs, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &sigs, nullptr);

  auto server = fleet::FleetServer::create(std::move(*config));
  if (!server) {
    fleet::log::error(server.error().message);
    return 1;
  }
  if (auto s = (*server)->start(); !s) {
    fleet::log::error(s.error().message);
    return 1;
  }
  fleet::log::info("running; SIGINT/SIGTERM to stop");
  int sig = 0;
  sigwait(&sigs, &sig);
  const auto t0 = std::chrono::steady_clock::now();
  fleet::log::info(std::string("got ") + (sig == SIGINT ? "SIGINT" : "SIGTERM") + ", stopping");
  (*server)->requestStop();
  (*server)->join();
  const fleet::CycleStats st = (*server)->planStats();
  const auto& c = (*server)->counters();
  fleet::log::info("planning cycles " + std::to_string(st.count()) + ": p50 " +
                   std::to_string(st.quantile(0.5) / 1000.0) + " ms, p99 " + std::to_string(st.quantile(0.99) / 1000.0) +
                   " ms, missed slots " + std::to_string(st.dropped()) + "; plans " +
                   std::to_string(c.plans_published.load()) + ", deltas " + std::to_string(c.deltas.load()) +
                   ", rejected samples " + std::to_string(c.rejected.load()) + ", stuck episodes " +
                   std::to_string(c.stuck_episodes.load()));
  fleet::log::info((*server)->deltaLogSummary() + "; heap trims " + std::to_string(c.heap_trims.load()) +
                   " (longest " + std::to_string(c.heap_trim_max_us.load()) + " us)");
  server->reset();
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  fleet::log::info("stopped in " + std::to_string(static_cast<int>(ms)) + " ms");
  return 0;
}
