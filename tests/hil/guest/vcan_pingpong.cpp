// pecman-hil-vcan: SocketCAN round trip between two processes on one
// (virtual) CAN interface, for the HIL VM and for hosts with vcan.
//
// Design: the parent forks an echo child. Each process owns one CAN_RAW
// socket bound to the interface with a receive filter, so neither sees the
// other's traffic except what it asks for:
//   parent --id 0x100, seq + pattern--> child --same payload, id 0x101--> parent
// The parent checks every reply (id, length, payload) and times the round
// trip with CLOCK_MONOTONIC; id 0x1FF tells the child to stop. Nothing is
// shared between the processes but the bus.
//
// usage: pecman-hil-vcan [--iface NAME] [--count N] [--timeout-ms MS]
// Output: "pecman-hil-vcan OK ..." and HIL-METRIC lines (round-trip
// microseconds: min/p50/p90/p99/max). Timings are reported, never asserted:
// under QEMU TCG they are pessimistic by a large factor.
// Exit: 0 ok, 2 usage or socket set-up error, 3 timeout, 4 wrong reply,
//       5 echo child failed.
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

namespace {

constexpr canid_t kPingId = 0x100;
constexpr canid_t kPongId = 0x101;
constexpr canid_t kStopId = 0x1FF;

struct Options {
  std::string iface = "vcan0";
  int count = 1000;
  int timeout_ms = 2000;
};

enum Exit : int { kOk = 0, kSetup = 2, kTimeout = 3, kMismatch = 4, kChild = 5 };

bool parseInt(const char* text, int lo, int hi, int* out) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || v < lo || v > hi) return false;
  *out = static_cast<int>(v);
  return true;
}

bool parseArgs(int argc, char** argv, Options* opt) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    if (a == "--iface" && v) {
      opt->iface = v;
    } else if (a == "--count" && v) {
      if (!parseInt(v, 1, 1000000, &opt->count)) {
        std::fprintf(stderr, "--count: expected an integer in 1..1000000, got '%s'\n", v);
        return false;
      }
    } else if (a == "--timeout-ms" && v) {
      if (!parseInt(v, 1, 600000, &opt->timeout_ms)) {
        std::fprintf(stderr, "--timeout-ms: expected an integer in 1..600000, got '%s'\n", v);
        return false;
      }
    } else {
      std::fprintf(stderr, "usage: %s [--iface NAME] [--count N] [--timeout-ms MS]\n", argv[0]);
      return false;
    }
    ++i;
  }
  return true;
}

// A CAN_RAW socket bound to `iface` that only receives `want_id` (standard
// id, exact match) or kStopId, with a receive timeout. Returns -1 on error
// (message printed).
int openCan(const Options& opt, canid_t want_id) {
  const int s = socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (s < 0) {
    std::fprintf(stderr, "socket(PF_CAN): %s\n", std::strerror(errno));
    return -1;
  }
  ifreq ifr{};
  std::snprintf(ifr.ifr_name, sizeof ifr.ifr_name, "%s", opt.iface.c_str());
  if (ioctl(s, SIOCGIFMTU, &ifr) == 0) {
    std::printf("%s: MTU %d (%s)\n", opt.iface.c_str(), ifr.ifr_mtu,
                ifr.ifr_mtu == CANFD_MTU ? "CAN FD capable" : "classic CAN");
  }
  const can_filter filters[2] = {{want_id, CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG},
                                 {kStopId, CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG}};
  timeval tv{opt.timeout_ms / 1000, (opt.timeout_ms % 1000) * 1000};
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(if_nametoindex(opt.iface.c_str()));
  if (addr.can_ifindex == 0 ||
      setsockopt(s, SOL_CAN_RAW, CAN_RAW_FILTER, filters, sizeof filters) != 0 ||
      setsockopt(s, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv) != 0 ||
      bind(s, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    std::fprintf(stderr, "CAN socket on '%s': %s\n", opt.iface.c_str(),
                 addr.can_ifindex == 0 ? "no such interface" : std::strerror(errno));
    close(s);
    return -1;
  }
  return s;
}

double nowUs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}

can_frame pingFrame(uint32_t seq) {
  can_frame f{};
  f.can_id = kPingId;
  f.len = 8;
  std::memcpy(f.data, &seq, sizeof seq);
  const uint32_t pattern = seq * 2654435761u;  // distinct per seq
  std::memcpy(f.data + 4, &pattern, sizeof pattern);
  return f;
}

// Echo child: answer every ping with the same payload on kPongId until the
// stop frame arrives. Returns the process exit code.
int runEcho(int s) {
  for (;;) {
    can_frame f{};
    const ssize_t n = read(s, &f, sizeof f);
    if (n != static_cast<ssize_t>(sizeof f)) {
      std::fprintf(stderr, "echo: read: %s\n", n < 0 ? std::strerror(errno) : "short frame");
      return n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK) ? kTimeout : kSetup;
    }
    if (f.can_id == kStopId) return kOk;
    f.can_id = kPongId;
    if (write(s, &f, sizeof f) != static_cast<ssize_t>(sizeof f)) {
      std::fprintf(stderr, "echo: write: %s\n", std::strerror(errno));
      return kSetup;
    }
  }
}

// One ping/pong; stores the round trip in *rtt_us. Returns an Exit code.
int pingOnce(int s, uint32_t seq, double* rtt_us) {
  const can_frame ping = pingFrame(seq);
  const double t0 = nowUs();
  if (write(s, &ping, sizeof ping) != static_cast<ssize_t>(sizeof ping)) {
    std::fprintf(stderr, "ping %u: write: %s\n", seq, std::strerror(errno));
    return kSetup;
  }
  can_frame pong{};
  const ssize_t n = read(s, &pong, sizeof pong);
  const double t1 = nowUs();
  if (n < 0) {
    std::fprintf(stderr, "ping %u: no reply: %s\n", seq, std::strerror(errno));
    return errno == EAGAIN || errno == EWOULDBLOCK ? kTimeout : kSetup;
  }
  if (n != static_cast<ssize_t>(sizeof pong) || pong.can_id != kPongId || pong.len != 8 ||
      std::memcmp(pong.data, ping.data, 8) != 0) {
    std::fprintf(stderr, "ping %u: wrong reply (id 0x%X, len %u)\n", seq, pong.can_id,
                 static_cast<unsigned>(pong.len));
    return kMismatch;
  }
  *rtt_us = t1 - t0;
  return kOk;
}

double percentile(const std::vector<double>& sorted, double q) {
  const auto i = static_cast<size_t>(q * static_cast<double>(sorted.size() - 1) + 0.5);
  return sorted[std::min(i, sorted.size() - 1)];
}

void report(std::vector<double> rtt, const Options& opt) {
  std::sort(rtt.begin(), rtt.end());
  std::printf("pecman-hil-vcan OK: %d round trips on %s\n", opt.count, opt.iface.c_str());
  std::printf("HIL-METRIC vcan_rtt_count=%zu\n", rtt.size());
  std::printf("HIL-METRIC vcan_rtt_us_min=%.1f\n", rtt.front());
  std::printf("HIL-METRIC vcan_rtt_us_p50=%.1f\n", percentile(rtt, 0.50));
  std::printf("HIL-METRIC vcan_rtt_us_p90=%.1f\n", percentile(rtt, 0.90));
  std::printf("HIL-METRIC vcan_rtt_us_p99=%.1f\n", percentile(rtt, 0.99));
  std::printf("HIL-METRIC vcan_rtt_us_max=%.1f\n", rtt.back());
}

int runPing(int s, const Options& opt, pid_t child) {
  std::vector<double> rtt(static_cast<size_t>(opt.count));
  int rc = kOk;
  for (int i = 0; i < opt.count && rc == kOk; ++i) {
    rc = pingOnce(s, static_cast<uint32_t>(i), &rtt[static_cast<size_t>(i)]);
  }
  can_frame stop{};
  stop.can_id = kStopId;
  if (write(s, &stop, sizeof stop) != static_cast<ssize_t>(sizeof stop)) kill(child, SIGTERM);
  int status = 0;
  if (waitpid(child, &status, 0) != child || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "echo child failed (status 0x%x)\n", static_cast<unsigned>(status));
    if (rc == kOk) rc = kChild;
  }
  if (rc == kOk) report(std::move(rtt), opt);
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  if (!parseArgs(argc, argv, &opt)) return kSetup;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  // Both sockets exist before the fork, so no ping can be sent before the
  // echo side listens.
  const int ping = openCan(opt, kPongId);
  const int echo = openCan(opt, kPingId);
  if (ping < 0 || echo < 0) return kSetup;
  const pid_t child = fork();
  if (child < 0) {
    std::fprintf(stderr, "fork: %s\n", std::strerror(errno));
    return kSetup;
  }
  if (child == 0) {
    close(ping);
    std::_Exit(runEcho(echo));
  }
  close(echo);
  const int rc = runPing(ping, opt, child);
  close(ping);
  return rc;
}
