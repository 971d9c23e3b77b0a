// pecman-onboard: the robot-side PECMAN client (see docs/ONBOARD.md).
//
//   pecman-onboard --config /etc/pecman/onboard.yaml [--robot NAME] [--log-level L]
//
// main() blocks SIGINT, SIGTERM and SIGUSR1 before any thread exists (so
// every thread inherits the mask), starts the app and waits for signals
// with sigwaitinfo: SIGINT/SIGTERM stop it (the control loop sends
// zero-velocity frames on the way out), SIGUSR1 requests an e-stop reset.
// Exit status: 0 clean stop, 1 run-time failure, 2 usage or configuration.
#include <csignal>
#include <cstdio>
#include <string>
#include <vector>

#include "cross/sd_notify.hpp"
#include "onboard/app/app.hpp"
#include "onboard/app/cli.hpp"
#include "onboard/app/config.hpp"
#include "onboard/app/log.hpp"
#include "shared/infra/text.hpp"

namespace {

using namespace pecman::onboard::app;

int run(const CliOptions& o) {
  Logger log("pecman-onboard", o.log_level);
  ConfigOverrides ov;
  ov.robot = o.robot;
  auto cfg = loadConfig(o.config, ov);
  if (!cfg) {
    log.error("%s", cfg.error().message.c_str());
    return 2;
  }
  log.setPrefix("pecman-onboard[" + cfg->robot + "]");
  if (o.check_config) {
    std::printf("%s: ok\n%s\n", o.config.c_str(), describe(*cfg).c_str());
    return 0;
  }
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGUSR1);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  log.info("%s", describe(*cfg).c_str());
  auto app = OnboardApp::create(*cfg, log);
  if (!app) {
    log.error("start-up: %s", app.error().message.c_str());
    return 1;
  }
  if (auto s = (*app)->start(); !s) {
    log.error("start-up: %s", s.error().message.c_str());
    return 1;
  }
  log.info("running (SIGINT/SIGTERM: stop, SIGUSR1: e-stop reset request)");
  for (;;) {
    siginfo_t info;
    const int sig = sigwaitinfo(&set, &info);
    if (sig == SIGUSR1) {
      log.info("SIGUSR1: e-stop reset requested");
      (*app)->requestReset();
      continue;
    }
    if (sig == SIGINT || sig == SIGTERM) {
      log.info("%s: stopping", sig == SIGINT ? "SIGINT" : "SIGTERM");
      break;
    }
  }
  (void)pecman::cross::sdNotify("STOPPING=1");
  (*app)->requestStop();
  auto j = (*app)->join();
  log.info("%s", (*app)->summary().c_str());
  if (!j) {
    log.error("%s", j.error().message.c_str());
    return 1;
  }
  log.info("stopped");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv, argv + argc);
  auto o = parseCli(args);
  if (!o) {
    std::fprintf(stderr, "pecman-onboard: %s\n%s",
                 pecman::infra::printable(o.error().message).c_str(), kUsage);
    return 2;
  }
  if (o->help) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (o->version) {
    std::puts("pecman-onboard " PECMAN_VERSION);
    return 0;
  }
  return run(*o);
}
