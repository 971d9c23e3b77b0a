// pecman-bench-onboard: Google Benchmark microbenchmarks of the onboard
// hot paths (the in-process share of the e-stop latency budget, and the
// per-message costs of the DDS/perception threads).
//
//   build/<dir>/bin/pecman-bench-onboard [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "onboard/app/convert.hpp"
#include "onboard/app/grid_walls.hpp"
#include "onboard/app/mailbox.hpp"
#include "onboard/app/slots.hpp"
#include "onboard/core/control_core.hpp"
#include "onboard/drivers/can/can_bus.hpp"
#include "shared/msg/convert_nav.hpp"
#include "shared/msg/convert_sensor.hpp"
#include "shared/perception/residual_tracker.hpp"

namespace {

using namespace pecman;
namespace native = can::native;

std::vector<core::Vec2> straightPath(int n) {
  std::vector<core::Vec2> p;
  for (int i = 0; i < n; ++i) p.emplace_back(0.05 * i, 0.0);
  return p;
}

// A ControlCore following a path with every source fresh.
struct Following {
  onboard::ControlCore core{onboard::ControlParams{}};
  std::vector<core::Vec2> path = straightPath(400);
  double t = 0.0;
  Following() {
    for (int i = 0; i < 100; ++i) tick();
  }
  void feed() {
    (void)core.onPlan(t, path);
    core.onPose(t, core::Pose2{0.01 * t, 0.0, 0.0});
    core.onCentralHeartbeat(t);
    core.onCanFrame(t, native::encode(native::Heartbeat{1, native::NodeState::kRunning, native::FaultCode::kNone, 0, 0}));
  }
  void tick() {
    t += 0.02;
    feed();
    benchmark::DoNotOptimize(core.step(t));
  }
};

void BM_ControlTick(benchmark::State& s) {
  Following f;
  for (auto _ : s) f.tick();
}
BENCHMARK(BM_ControlTick);

// Event step: /estop arrives -> pendingReasons -> step -> EStop + zero frames.
void BM_EStopEventStep(benchmark::State& s) {
  Following f;
  for (auto _ : s) {
    f.core.setExternalEStop(f.t, true);
    benchmark::DoNotOptimize(f.core.pendingReasons(f.t));
    const auto& out = f.core.step(f.t + 1e-4);
    benchmark::DoNotOptimize(out.frames.data());
    s.PauseTiming();
    f.core.setExternalEStop(f.t, false);
    f.t += 0.5;
    f.feed();
    (void)f.core.requestReset(f.t);
    (void)f.core.step(f.t);
    s.ResumeTiming();
  }
}
BENCHMARK(BM_EStopEventStep);

void BM_UnixBusSendTwoPeers(benchmark::State& s) {
  const std::string dir = "/tmp/pecman-bench-onboard-bus";
  auto a = can_driver::openCanBus("unix:" + dir);
  auto b = can_driver::openCanBus("unix:" + dir);
  auto c = can_driver::openCanBus("unix:" + dir);
  if (!a || !b || !c) {
    s.SkipWithError("cannot open the unix bus");
    return;
  }
  const can::CanFrame f = native::encode(native::EStop{true, 0, 2});
  can::CanFrame r;
  for (auto _ : s) {
    benchmark::DoNotOptimize((*a)->send(f));
    s.PauseTiming();
    while ((*b)->receive(r) == can_driver::RecvStatus::kFrame) {}
    while ((*c)->receive(r) == can_driver::RecvStatus::kFrame) {}
    s.ResumeTiming();
  }
}
BENCHMARK(BM_UnixBusSendTwoPeers);

void BM_MailboxPlan(benchmark::State& s) {
  onboard::app::Mailbox<onboard::app::PlanSlot> mb;
  mb.initSlots([](onboard::app::PlanSlot& p) { p.points.reserve(4096); });
  const auto path = straightPath(static_cast<int>(s.range(0)));
  for (auto _ : s) {
    mb.back().points.assign(path.begin(), path.end());
    mb.publish();
    benchmark::DoNotOptimize(mb.refresh());
  }
}
BENCHMARK(BM_MailboxPlan)->Arg(100)->Arg(1000);

void BM_PlanFromDds(benchmark::State& s) {
  auto m = msg::toPathMsg(straightPath(static_cast<int>(s.range(0))), msg::Header{{1, 0}, "robot1/map"});
  std::vector<core::Vec2> out;
  out.reserve(4096);
  for (auto _ : s) benchmark::DoNotOptimize(onboard::app::planFromDds(m->get(), "robot1/map", out));
}
BENCHMARK(BM_PlanFromDds)->Arg(100)->Arg(1000);

core::OccupancyGrid roomGrid(std::uint32_t w, std::uint32_t h) {
  core::OccupancyGrid g;
  g.width = w;
  g.height = h;
  g.resolution = 0.05;
  g.data.assign(std::size_t{w} * h, 0);
  for (std::uint32_t y = 0; y < h; ++y) {
    for (std::uint32_t x = 0; x < w; ++x) {
      // Outer walls, an inner wall every 4 m and a diagonal: a building-like grid.
      const bool wall = x == 0 || y == 0 || x + 1 == w || y + 1 == h || (x % 80 == 0 && y % 40 > 8) ||
                        (y % 80 == 0 && x % 40 > 8) || x == y;
      if (wall) g.data[std::size_t{y} * w + x] = 100;
    }
  }
  return g;
}

void BM_GridToWallMap(benchmark::State& s) {
  const auto n = static_cast<std::uint32_t>(s.range(0));
  const core::OccupancyGrid g = roomGrid(n, n);
  onboard::app::GridView v{g.width, g.height, g.resolution, g.origin, g.data.data(), g.data.size()};
  std::size_t walls = 0;
  for (auto _ : s) {
    auto m = onboard::app::gridToWallMap(v, onboard::app::GridWallParams{});
    walls = m->size();
    benchmark::DoNotOptimize(walls);
  }
  s.counters["walls"] = static_cast<double>(walls);
  s.counters["cells"] = static_cast<double>(g.data.size());
}
BENCHMARK(BM_GridToWallMap)->Arg(200)->Arg(800)->Unit(benchmark::kMillisecond);

void BM_ResidualTrackerScan(benchmark::State& s) {
  const core::OccupancyGrid g = roomGrid(400, 400);  // 20 m x 20 m
  onboard::app::GridView v{g.width, g.height, g.resolution, g.origin, g.data.data(), g.data.size()};
  auto walls = onboard::app::gridToWallMap(v, onboard::app::GridWallParams{});
  core::LaserScan scan;
  scan.angle_min = -M_PI;
  scan.angle_increment = 2 * M_PI / 360;
  scan.range_min = 0.05;
  scan.range_max = 10.0;
  scan.ranges.assign(360, 3.0f);
  perception::ResidualTracker tr{perception::TrackerParams{}};
  double t = 0.0;
  for (auto _ : s) {
    t += 0.1;
    benchmark::DoNotOptimize(tr.update(t, scan, core::Pose2{10.3, 10.7, 0.2}, *walls));
  }
}
BENCHMARK(BM_ResidualTrackerScan);

void BM_ScanFromDds(benchmark::State& s) {
  core::LaserScan sc;
  sc.angle_increment = 0.01;
  sc.range_max = 10.0;
  sc.ranges.assign(360, 2.0f);
  auto m = msg::toLaserScanMsg(sc, msg::Header{{1, 0}, "robot1/base_link"});
  core::LaserScan out;
  out.ranges.reserve(4096);
  for (auto _ : s) benchmark::DoNotOptimize(onboard::app::scanFromDds(m->get(), "robot1/base_link", out));
}
BENCHMARK(BM_ScanFromDds);

}  // namespace

BENCHMARK_MAIN();
