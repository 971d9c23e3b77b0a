// pecman-security-peer: a DDS publisher for the DDS Security tests
// (tests/integration/faults/security_dds_test.cpp), one per process so every
// identity has its own participant and the security handshake runs over
// loopback as between real processes.
//
//   pecman-security-peer --domain N --type path|coord|twist --topic /robot1/plan
//                        --tag X [--enclave DIR] [--duration S] [--period S] [--listen]
//
// Writes a sample every --period (default 0.05 s) for --duration (default
// 5 s) without waiting for readers. The tag marks every sample so the reader
// can tell publishers apart: Path poses[0].x, CoordCommand target.x, Twist
// linear.x. --enclave: DDS Security from an sros2-layout directory (none =
// an unsecured participant). Exit: 0 wrote for the whole duration,
// 3 the writer was refused (e.g. "Not Allowed By Security"), 4 the
// participant was refused, 2 usage. --listen: instead read the topic for
// --duration and print "peer: received N samples" (exit 0; 3 if the reader
// was refused): an eavesdropper (a secured and an unsecured participant
// cannot share one process: Cyclone loads the plugins per domain).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "shared/msg/convert_fleet.hpp"
#include "shared/msg/convert_nav.hpp"
#include "shared/msg/dds/endpoint.hpp"
#include "shared/msg/dds/qos.hpp"
#include "shared/msg/dds/security_config.hpp"
#include "shared/msg/header.hpp"

namespace {

using namespace pecman;

struct Args {
  std::uint32_t domain = 0;
  std::string type, topic, enclave;
  double tag = 0.0, duration = 5.0, period = 0.05;
  bool listen = false;
};

int usage(const char* why) {
  std::fprintf(stderr,
               "pecman-security-peer: %s\nusage: pecman-security-peer --domain N --type path|coord|twist "
               "--topic T --tag X [--enclave DIR] [--duration S] [--period S]\n",
               why);
  return 2;
}

std::int64_t nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

template <class T, class Make>
int publish(const dds::Participant& pp, const Args& a, const dds::QosProfile& qos, Make make) {
  auto w = dds::Writer<T>::create(pp, a.topic, qos);
  if (!w) {
    std::printf("peer: writer refused: %s\n", w.error().message.c_str());
    return 3;
  }
  std::printf("peer: writer created on %s\n", a.topic.c_str());
  std::fflush(stdout);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(a.duration);
  std::uint64_t seq = 0, written = 0;
  while (std::chrono::steady_clock::now() < end) {
    auto s = make(seq++);
    if (s) {
      auto r = w->write(*s);
      if (r && *r == dds::WriteStatus::kWritten) ++written;
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(a.period));
  }
  std::printf("peer: wrote %llu of %llu samples\n", static_cast<unsigned long long>(written),
              static_cast<unsigned long long>(seq));
  return 0;
}

template <class T>
int listen(const dds::Participant& pp, const Args& a) {
  auto r = dds::Reader<T>::create(pp, a.topic, dds::qos::defaults());
  if (!r) {
    std::printf("peer: reader refused: %s\n", r.error().message.c_str());
    return 3;
  }
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(a.duration);
  std::size_t n = 0;
  while (std::chrono::steady_clock::now() < end) {
    (void)r->waitForData(std::chrono::milliseconds(100));
    if (auto k = r->take([](const T&, const dds::SampleInfo&) {}); k) n += *k;
  }
  std::printf("peer: received %zu samples\n", n);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (k == "--listen") {
      a.listen = true;
      continue;
    }
    if (i + 1 >= argc) return usage(("missing value for " + k).c_str());
    const std::string v = argv[++i];
    if (k == "--domain") a.domain = static_cast<std::uint32_t>(std::stoul(v));
    else if (k == "--type") a.type = v;
    else if (k == "--topic") a.topic = v;
    else if (k == "--tag") a.tag = std::stod(v);
    else if (k == "--enclave") a.enclave = v;
    else if (k == "--duration") a.duration = std::stod(v);
    else if (k == "--period") a.period = std::stod(v);
    else return usage(("unknown option " + k).c_str());
  }
  if (a.type.empty() || a.topic.empty()) return usage("--type and --topic are required");
  dds::ParticipantOptions po;
  po.domain_id = a.domain;
  if (!a.enclave.empty()) {
    dds::SecurityFiles f;
    f.enclave = a.enclave;
    auto sec = dds::securityOptionsFromFiles(f);
    if (!sec) {
      std::printf("peer: %s\n", sec.error().message.c_str());
      return 4;
    }
    po.security = *sec;
  }
  auto pp = dds::Participant::create(po);
  if (!pp) {
    std::printf("peer: participant refused: %s\n", pp.error().message.c_str());
    return 4;
  }
  const auto header = [] { return msg::Header{*msg::rosTimeFromNanos(nowNs()), "robot1/map"}; };
  if (a.listen) {
    if (a.type != "path") return usage("--listen supports --type path");
    return listen<msg::idl::Path>(*pp, a);
  }
  if (a.type == "path") {
    return publish<msg::idl::Path>(*pp, a, dds::qos::plan(), [&](std::uint64_t seq) {
      const std::vector<core::Vec2> pts = {{a.tag, static_cast<double>(seq)}, {a.tag + 1.0, 0.0}};
      return msg::toPathMsg(pts, header());
    });
  }
  if (a.type == "coord") {
    return publish<msg::idl::CoordCommand>(*pp, a, dds::qos::coordCommand(), [&](std::uint64_t) {
      msg::RobotCommand c{"robot1", core::CoordCommand{core::CoordMode::kFlee, {a.tag, 0.0}, 0.5, -1}};
      return msg::toCoordCommandMsg(c, header());
    });
  }
  if (a.type == "twist") {
    return publish<msg::idl::Twist>(*pp, a, dds::qos::defaults(),
                                    [&](std::uint64_t) { return msg::toTwistMsg(core::Twist2{a.tag, 0.0}); });
  }
  return usage("--type: expected path, coord or twist");
}
