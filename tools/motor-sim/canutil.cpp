// pecman-canutil: candump/cansend for any bus spec (the unix transport has
// no can-utils).
//
//   pecman-canutil dump --bus SPEC [--count N] [--timeout S] [--profile pecman|odrive]
//   pecman-canutil send --bus SPEC ID#DATA [ID#DATA ...]
//
// dump prints "(seconds) SPEC ID#DATA" lines (candump -L style; replayable
// with canplayer after replacing the bus name) and, with --profile, the
// decoded message kind. Exit status: 0 ok, 1 bus error, 2 usage, 3 timeout
// before --count frames.
#include <poll.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "onboard/drivers/can/can_bus.hpp"
#include "shared/can/decode_any.hpp"

namespace {

using namespace pecman;

constexpr const char* kUsage =
    "usage: pecman-canutil dump --bus SPEC [--count N] [--timeout S] [--profile pecman|odrive]\n"
    "       pecman-canutil send --bus SPEC ID#DATA [ID#DATA ...]\n";

const char* kindName(std::size_t index) {
  static const char* const names[] = {
      "unknown", "malformed", "EStop", "DriveControl", "Fault", "WheelCommand", "Encoder",
      "WheelState", "Heartbeat", "odrive.Heartbeat", "odrive.Estop", "odrive.Set_Axis_State",
      "odrive.Get_Encoder_Estimates", "odrive.Set_Controller_Mode", "odrive.Set_Input_Vel",
      "odrive.Clear_Errors"};
  static_assert(std::size(names) == std::variant_size_v<can::Decoded>);
  return index < std::size(names) ? names[index] : "?";
}

double wallClock() {
  timespec ts;
  ::clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

int dump(can_driver::CanBus& bus, long count, double timeout, const std::string& profile) {
  std::optional<can::Profile> p;
  if (!profile.empty()) {
    const auto r = can::parseProfile(profile);
    if (!r) {
      std::fprintf(stderr, "pecman-canutil: %s\n", r.error().message.c_str());
      return 2;
    }
    p = *r;
  }
  const double deadline = timeout > 0 ? wallClock() + timeout : 0.0;
  long seen = 0;
  while (count <= 0 || seen < count) {
    can::CanFrame f;
    const auto st = bus.receive(f);
    if (st == can_driver::RecvStatus::kFrame) {
      ++seen;
      std::printf("(%.6f) %s %s", wallClock(), bus.spec().c_str(), can::formatCandump(f).c_str());
      if (p) std::printf("  %s", kindName(can::decodeAny(f, *p).index()));
      std::printf("\n");
      std::fflush(stdout);
      continue;
    }
    if (st != can_driver::RecvStatus::kEmpty) {
      std::fprintf(stderr, "pecman-canutil: receive: %s\n", can_driver::toString(st));
      return 1;
    }
    int wait_ms = 1000;
    if (deadline > 0) {
      const double left = deadline - wallClock();
      if (left <= 0) return 3;
      wait_ms = static_cast<int>(left * 1000) + 1;
    }
    pollfd pfd{bus.fd(), POLLIN, 0};
    ::poll(&pfd, 1, wait_ms);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  const std::string cmd = argv[1];
  std::string spec, profile;
  long count = 0;
  double timeout = 0.0;
  std::vector<can::CanFrame> frames;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--bus" && has_value) {
      spec = argv[++i];
    } else if (a == "--count" && has_value) {
      const char* v = argv[++i];
      char* end = nullptr;
      errno = 0;
      count = std::strtol(v, &end, 10);
      if (end == v || *end != '\0' || errno != 0 || count < 0) {
        std::fprintf(stderr, "pecman-canutil: --count expects a whole number >= 0 (0: no limit), got '%s'\n", v);
        return 2;
      }
    } else if (a == "--timeout" && has_value) {
      const char* v = argv[++i];
      char* end = nullptr;
      timeout = std::strtod(v, &end);
      if (end == v || *end != '\0' || !std::isfinite(timeout) || timeout < 0.0) {
        std::fprintf(stderr, "pecman-canutil: --timeout expects seconds >= 0 (0: none), got '%s'\n", v);
        return 2;
      }
    } else if (a == "--profile" && has_value) {
      profile = argv[++i];
    } else if (cmd == "send" && a.rfind("--", 0) != 0) {
      const auto f = can::parseCandump(a);
      if (!f) {
        std::fprintf(stderr, "pecman-canutil: %s\n", f.error().message.c_str());
        return 2;
      }
      frames.push_back(*f);
    } else {
      std::fprintf(stderr, "pecman-canutil: unexpected argument '%s'\n%s", a.c_str(), kUsage);
      return 2;
    }
  }
  if (cmd != "dump" && cmd != "send") {
    std::fprintf(stderr, "pecman-canutil: unknown command '%s' (expected dump or send)\n%s", cmd.c_str(), kUsage);
    return 2;
  }
  if (spec.empty()) {
    std::fprintf(stderr, "pecman-canutil: %s needs --bus SPEC\n%s", cmd.c_str(), kUsage);
    return 2;
  }
  auto bus = can_driver::openCanBus(spec);
  if (!bus) {
    std::fprintf(stderr, "pecman-canutil: %s\n", bus.error().message.c_str());
    return 1;
  }
  if (cmd == "dump") return dump(**bus, count, timeout, profile);
  for (const auto& f : frames) {
    const auto st = (*bus)->send(f);
    if (st != can_driver::SendStatus::kOk) {
      std::fprintf(stderr, "pecman-canutil: send %s: %s\n", can::formatCandump(f).c_str(),
                   can_driver::toString(st));
      return 1;
    }
  }
  return 0;
}
