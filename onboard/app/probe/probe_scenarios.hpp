// pecman-onboard-probe internals shared by the scenario files (probe.cpp:
// driving, coordination, obstacles; probe_stops.cpp: e-stop sources).
#pragma once

#include <string>

namespace pecman::onboard::probe {

class Probe;

/// printf into a std::string (at most 255 characters).
[[gnu::format(printf, 1, 2)]] std::string fmt(const char* f, ...);
/// Drives until armed and moving forward (every scenario starts with this).
bool start(Probe& p);
/// E-stop latency cycles (--repeat, --latency-source).
void latency(Probe& p);
/// Runs `name` if it is an e-stop or stop scenario (after start()); false if not one.
bool runStopScenario(Probe& p, const std::string& name);

}  // namespace pecman::onboard::probe
