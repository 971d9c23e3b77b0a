// pecman-bench-world: the per-scan work of pecman-world (Google Benchmark).
// One "scan" = 360 rays against the building scenario's walls and 30
// pedestrians + 3 robots, then inserting the rays into the 0.05 m grid.
#include <benchmark/benchmark.h>

#include "tools/world/lidar.hpp"
#include "tools/world/world_builder.hpp"
#include "tools/world/world_sim.hpp"

namespace {

using namespace pecman;

struct Bench {
  world::WorldConfig config;
  std::optional<world::WorldSim> sim;
  Bench() {
    config.source = "bench";
    config.world.scenario = "building";
    config.world.seed = 1;
    for (int i = 1; i <= 4; ++i) {
      world::RobotParams r;
      r.name = "robot" + std::to_string(i);
      config.robots.push_back(r);
    }
    auto w = world::buildWorld(config);
    if (!w) std::abort();
    sim.emplace(std::move(w->walls), config.robots, w->starts, w->goals, config.pedestrians, 0.5,
                std::move(w->walkable));
    for (int k = 0; k < 500; ++k) sim->finishStep(0.01);  // let the pedestrians spread
  }
};

Bench& bench() {
  static Bench b;
  return b;
}

void BM_CastScan360(benchmark::State& state) {
  Bench& b = bench();
  world::ScanBuffer scan;
  std::vector<core::Circle> bodies;
  core::Rng noise(1);
  for (auto _ : state) {
    b.sim->bodiesAround(0, b.config.lidar.range_max, bodies);
    world::castScan(b.sim->walls(), b.sim->robots()[0].pose, bodies, b.config.lidar, &noise, scan);
    benchmark::DoNotOptimize(scan.ranges.data());
  }
}
BENCHMARK(BM_CastScan360);

void BM_InsertScan360(benchmark::State& state) {
  Bench& b = bench();
  world::ScanBuffer scan;
  std::vector<core::Circle> bodies;
  b.sim->bodiesAround(0, b.config.lidar.range_max, bodies);
  world::castScan(b.sim->walls(), b.sim->robots()[0].pose, bodies, b.config.lidar, nullptr, scan);
  const core::Pose2 t_i = b.sim->robots()[0].pose;
  world::OccupancyBuilder grid(world::OccupancyBuilder::frameBounds(b.sim->walls().bounds(), t_i, 1.0), 0.05);
  for (auto _ : state) {
    world::insertScan(grid, scan, t_i.inverse().compose(b.sim->robots()[0].pose));
    benchmark::DoNotOptimize(grid.grid().data.data());
  }
}
BENCHMARK(BM_InsertScan360);

void BM_PhysicsStep4Robots30Pedestrians(benchmark::State& state) {
  Bench& b = bench();
  for (auto _ : state) {
    for (std::size_t i = 0; i < 4; ++i) b.sim->moveRobot(i, 0.0, 0.001);
    b.sim->finishStep(0.01);
  }
}
BENCHMARK(BM_PhysicsStep4Robots30Pedestrians);

void BM_GridCopy(benchmark::State& state) {  // the 1 Hz map hand-over per robot
  Bench& b = bench();
  world::OccupancyBuilder grid(world::OccupancyBuilder::frameBounds(b.sim->walls().bounds(), core::Pose2{}, 1.0), 0.05);
  core::OccupancyGrid copy;
  for (auto _ : state) {
    copy.data = grid.grid().data;
    benchmark::DoNotOptimize(copy.data.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * grid.grid().data.size()));
}
BENCHMARK(BM_GridCopy);

}  // namespace

BENCHMARK_MAIN();
