// pecman-world-probe: subscribes to the world's per-robot topics and prints
// what arrives (rates, frames, stamp age, scan and grid sizes). A debugging
// aid and the consumer side of the CPU measurements in docs/WORLD.md.
//
//   pecman-world-probe --robots robot1,robot2 [--duration S] [--domain N]
//
// Design: one thread; a dds::WaitSet dispatches the readers until the
// duration has passed (dispatch timeouts, no sleeping).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "shared/msg/convert_nav.hpp"
#include "shared/msg/dds/waitset.hpp"
#include "tools/sim/cli_args.hpp"

namespace {

using namespace pecman;

std::int64_t realNowNs() {
  timespec ts;
  ::clock_gettime(CLOCK_REALTIME, &ts);
  return std::int64_t{ts.tv_sec} * 1'000'000'000 + ts.tv_nsec;
}

struct Stats {
  std::uint64_t n = 0;
  std::string frame;
  double age_sum = 0.0, age_max = 0.0;  // [s] receive time - header.stamp
  void add(const msg::idl::Header& h) {
    ++n;
    frame = h.frame_id ? h.frame_id : "";
    const double age = 1e-9 * static_cast<double>(realNowNs() - (std::int64_t{h.stamp.sec} * 1'000'000'000 + h.stamp.nanosec));
    age_sum += age;
    age_max = std::max(age_max, age);
  }
  void print(const char* what, const std::string& robot, double secs) const {
    std::printf("  /%s/%-13s %6llu msgs %6.1f Hz  frame %-18s age mean %6.1f ms max %6.1f ms\n", robot.c_str(), what,
                static_cast<unsigned long long>(n), static_cast<double>(n) / secs, frame.c_str(),
                n ? 1e3 * age_sum / static_cast<double>(n) : 0.0, 1e3 * age_max);
  }
};

struct RobotProbe {
  std::string name;
  dds::Reader<msg::idl::PoseStamped> pose;
  dds::Reader<msg::idl::LaserScan> scan;
  dds::Reader<msg::idl::OccupancyGrid> map;
  Stats s_pose, s_scan, s_map;
  double x = 0, y = 0;
  std::uint32_t rays = 0, width = 0, height = 0;
  double resolution = 0;
  std::uint64_t known = 0, occupied = 0;
};

int run(int argc, char** argv) {
  tools::CliArgs a(argc, argv, 1);
  const auto robots = a.list("--robots", {"robot1"});
  const double duration = a.number("--duration", 10.0);
  dds::ParticipantOptions po;
  if (const auto d = a.integer("--domain", 0, 232)) po.domain_id = static_cast<std::uint32_t>(*d);
  a.finish();
  auto pp = dds::Participant::create(po);
  if (!pp) {
    std::fprintf(stderr, "pecman-world-probe: %s\n", pp.error().message.c_str());
    return 1;
  }
  std::vector<RobotProbe> probes;
  probes.reserve(robots.size());
  for (const auto& r : robots) {
    auto pose = dds::Reader<msg::idl::PoseStamped>::create(*pp, "/" + r + "/tracked_pose", dds::qos::defaults());
    auto scan = dds::Reader<msg::idl::LaserScan>::create(*pp, "/" + r + "/scan", dds::qos::sensorData());
    auto map = dds::Reader<msg::idl::OccupancyGrid>::create(*pp, "/" + r + "/map", dds::qos::map());
    if (!pose || !scan || !map) {
      std::fprintf(stderr, "pecman-world-probe: cannot create readers for %s\n", r.c_str());
      return 1;
    }
    probes.push_back(RobotProbe{r, std::move(*pose), std::move(*scan), std::move(*map), {}, {}, {}});
  }
  auto ws = dds::WaitSet::create(*pp);
  if (!ws) return 1;
  for (RobotProbe& p : probes) {
    bool ok = ws->attach(p.pose, [&p] {
                  [[maybe_unused]] auto n = p.pose.take([&](const msg::idl::PoseStamped& m, const dds::SampleInfo&) {
                    p.s_pose.add(m.header);
                    p.x = m.pose.position.x;
                    p.y = m.pose.position.y;
                  });
                }).ok();
    ok = ok && ws->attach(p.scan, [&p] {
                  [[maybe_unused]] auto n = p.scan.take([&](const msg::idl::LaserScan& m, const dds::SampleInfo&) {
                    p.s_scan.add(m.header);
                    p.rays = m.ranges._length;
                  });
                }).ok();
    ok = ok && ws->attach(p.map, [&p] {
                  [[maybe_unused]] auto n = p.map.take([&](const msg::idl::OccupancyGrid& m, const dds::SampleInfo&) {
                    p.s_map.add(m.header);
                    p.width = m.info.width;
                    p.height = m.info.height;
                    p.resolution = m.info.resolution;
                    p.known = p.occupied = 0;
                    for (std::uint32_t i = 0; i < m.data._length; ++i) {
                      p.known += m.data._buffer[i] >= 0;
                      p.occupied += m.data._buffer[i] >= 65;
                    }
                  });
                }).ok();
    if (!ok) return 1;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const auto end = t0 + std::chrono::duration<double>(duration);
  for (auto now = t0; now < end; now = std::chrono::steady_clock::now()) {
    if (auto r = ws->dispatch(std::chrono::duration_cast<std::chrono::nanoseconds>(end - now)); !r) {
      std::fprintf(stderr, "pecman-world-probe: %s\n", r.error().message.c_str());
      return 1;
    }
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const RobotProbe& p : probes) {
    std::printf("%s: last pose (%.2f, %.2f), %u rays, map %ux%u @ %.3f m (%llu known, %llu occupied)\n",
                p.name.c_str(), p.x, p.y, p.rays, p.width, p.height, p.resolution,
                static_cast<unsigned long long>(p.known), static_cast<unsigned long long>(p.occupied));
    p.s_pose.print("tracked_pose", p.name, secs);
    p.s_scan.print("scan", p.name, secs);
    p.s_map.print("map", p.name, secs);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const tools::CliError& e) {
    std::fprintf(stderr, "pecman-world-probe: %s\nusage: pecman-world-probe --robots R1,R2 [--duration S] [--domain N]\n",
                 e.what());
    return 2;
  }
}
