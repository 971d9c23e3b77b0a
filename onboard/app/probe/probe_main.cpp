// pecman-onboard-probe: test driver for a running pecman-onboard (see probe.hpp).
//
//   pecman-onboard-probe --config FILE [--robot NAME] --scenario NAME [options]
//
// Prints "probe: ..." lines, one "HIL-METRIC name=value" line per
// measurement, and "PROBE PASS" or "PROBE FAIL: ..." last. Exit 0 pass,
// 1 fail, 2 usage.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "onboard/app/probe/probe.hpp"

namespace {

using namespace pecman;

const char* const kUsage =
    "usage: pecman-onboard-probe --config FILE [--robot NAME] --scenario NAME [options]\n"
    "  scenarios: drive-straight drive-curve odrive-startup central-lost central-gap plan-stale pose-stale pose-gap\n"
    "             motor-lost motor-gap motor-fault bus-down external scan-zone obstacles latency coord\n"
    "  --slack S          allowed lateness beyond each deadline [s] (default 0.1)\n"
    "  --start-timeout S  until the robot must drive (default 30)\n"
    "  --repeat N         latency: cycles (default 20)\n"
    "  --latency-source external|central   latency: what triggers (default external)\n"
    "  --domain-id N      DDS domain (default: the config's / ROS_DOMAIN_ID)\n"
    "  --motor-pid PID    motor-lost, motor-gap: the pecman-motor-sim to SIGSTOP / SIGCONT\n"
    "  --trigger-cmd CMD --recover-cmd CMD   bus-down: take the bus down / up;\n"
    "                     motor-fault: put the controller into fault (recover optional)\n"
    "  --log FILE [--log-iface IFACE]        every frame seen, candump -l format\n"
    "  --verbose\n";

int usage(const std::string& why) {
  std::fprintf(stderr, "pecman-onboard-probe: %s\n%s", why.c_str(), kUsage);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> a(argv + 1, argv + argc);
  std::string config;
  onboard::app::ConfigOverrides ov;
  onboard::probe::ProbeOptions o;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto val = [&]() -> std::string {
      if (i + 1 >= a.size()) throw std::runtime_error(a[i] + ": expected a value");
      return a[++i];
    };
    try {
      if (a[i] == "--config") config = val();
      else if (a[i] == "--robot") ov.robot = val();
      else if (a[i] == "--scenario") o.scenario = val();
      else if (a[i] == "--slack") o.slack = std::stod(val());
      else if (a[i] == "--start-timeout") o.start_timeout = std::stod(val());
      else if (a[i] == "--repeat") o.repeat = std::stoi(val());
      else if (a[i] == "--latency-source") o.latency_source = val();
      else if (a[i] == "--domain-id") o.domain_id = static_cast<std::uint32_t>(std::stoul(val()));
      else if (a[i] == "--motor-pid") o.motor_pid = std::stoi(val());
      else if (a[i] == "--trigger-cmd") o.trigger_cmd = val();
      else if (a[i] == "--recover-cmd") o.recover_cmd = val();
      else if (a[i] == "--log") o.log_file = val();
      else if (a[i] == "--log-iface") o.log_iface = val();
      else if (a[i] == "--verbose") o.verbose = true;
      else if (a[i] == "--help") { std::fputs(kUsage, stdout); return 0; }
      else return usage("unknown argument '" + a[i] + "'");
    } catch (const std::exception& e) {
      return usage(std::string("bad value: ") + e.what());
    }
  }
  if (config.empty() || o.scenario.empty()) return usage("--config and --scenario are required");
  auto cfg = onboard::app::loadConfig(config, ov);
  if (!cfg) return usage(cfg.error().message);
  o.cfg = *cfg;
  const auto r = onboard::probe::runProbe(o);
  for (const auto& [name, v] : r.metrics) std::printf("HIL-METRIC %s=%.6g\n", name.c_str(), v);
  if (r.ok) {
    std::printf("PROBE PASS %s\n", o.scenario.c_str());
    return 0;
  }
  std::printf("PROBE FAIL %s:", o.scenario.c_str());
  for (const auto& f : r.failures) std::printf(" [%s]", f.c_str());
  std::printf("\n");
  return 1;
}
