// pecman-bench-mapping: occupancy grid -> walls on a synthetic 4000 x 4000
// building and on the four real maps in tests/data/maps.
//
//   build/<preset>/bin/pecman-bench-mapping [--benchmark_filter=...]
//
// The grids are built (or loaded) once, outside the timed loops; only
// extractWalls (and, separately, the diff and the loader) is timed.
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "central/mapping/grid_walls.hpp"
#include "central/mapping/map_loader.hpp"
#include "central/mapping/testing/synthetic_grid.hpp"
#include "central/mapping/wall_diff.hpp"
#include "central/mapping/wall_ingest.hpp"

namespace pecman::mapping {
namespace {

const core::OccupancyGrid& building(std::uint32_t size) {
  static std::map<std::uint32_t, core::OccupancyGrid> cache;
  auto it = cache.find(size);
  if (it == cache.end()) {
    testing::BuildingParams p;
    p.size = size;
    it = cache.emplace(size, testing::makeBuilding(p)).first;
  }
  return it->second;
}

const core::OccupancyGrid& realMap(const std::string& name) {
  static std::map<std::string, core::OccupancyGrid> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    auto m = loadMap(std::string(PECMAN_SOURCE_DIR) + "/tests/data/maps/" + name + ".yaml");
    if (!m) {
      static core::OccupancyGrid empty;
      return empty;
    }
    it = cache.emplace(name, std::move(m->grid)).first;
  }
  return it->second;
}

void runExtract(benchmark::State& state, const core::OccupancyGrid& g, const ExtractParams& p) {
  if (g.data.empty()) {
    state.SkipWithError("map not found");
    return;
  }
  std::size_t walls = 0;
  for (auto _ : state) {
    auto r = extractWalls(g, p);
    if (!r) {
      state.SkipWithError(r.error().message.c_str());
      return;
    }
    walls = r->segments.size();
    benchmark::DoNotOptimize(r->segments.data());
  }
  state.counters["walls"] = static_cast<double>(walls);
  state.counters["Mcells/s"] = benchmark::Counter(static_cast<double>(g.data.size()) * 1e-6,
                                                  benchmark::Counter::kIsIterationInvariantRate);
}

void BM_ExtractBuilding(benchmark::State& state) {
  ExtractParams p;
  p.unknown_is_wall = state.range(1) != 0;
  runExtract(state, building(static_cast<std::uint32_t>(state.range(0))), p);
}
BENCHMARK(BM_ExtractBuilding)
    ->ArgsProduct({{1000, 4000}, {0, 1}})
    ->ArgNames({"size", "unknown_is_wall"})
    ->Unit(benchmark::kMillisecond);

void BM_ExtractRealMap(benchmark::State& state, const char* name, bool unknown_is_wall) {
  ExtractParams p;
  p.unknown_is_wall = unknown_is_wall;
  runExtract(state, realMap(name), p);
}
BENCHMARK_CAPTURE(BM_ExtractRealMap, willow, "willow-2010-02-18-0.10", false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ExtractRealMap, willow_unknown_is_wall, "willow-2010-02-18-0.10", true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ExtractRealMap, intel, "intel", false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ExtractRealMap, building_31, "building_31", false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ExtractRealMap, warehouse, "warehouse", false)->Unit(benchmark::kMillisecond);

// The ingest of a repeated 4000 x 4000 SLAM grid: extraction plus a diff in
// which every wall is already known (the steady state of the central server).
void BM_IngestRepeat(benchmark::State& state) {
  const auto& g = building(4000);
  WallIngest ingest(IngestParams{});
  if (!ingest.ingest(g).ok()) {
    state.SkipWithError("first ingest failed");
    return;
  }
  std::size_t delta = 0;
  for (auto _ : state) {
    auto r = ingest.ingest(g);
    delta = r.ok() ? r->size() : 0;
  }
  state.counters["delta"] = static_cast<double>(delta);
  state.counters["known"] = static_cast<double>(ingest.known().size());
}
BENCHMARK(BM_IngestRepeat)->Unit(benchmark::kMillisecond);

// diffWalls alone: the building's walls against themselves.
void BM_DiffKnown(benchmark::State& state) {
  auto walls = extractWalls(building(4000), ExtractParams{});
  if (!walls) {
    state.SkipWithError(walls.error().message.c_str());
    return;
  }
  const DiffParams dp = DiffParams::withTolerance(0.15);
  for (auto _ : state) {
    auto d = diffWalls(walls->segments, walls->segments, dp);
    benchmark::DoNotOptimize(d.data());
  }
  state.counters["walls"] = static_cast<double>(walls->segments.size());
}
BENCHMARK(BM_DiffKnown)->Unit(benchmark::kMillisecond);

// Loading the largest real map (YAML + 1.7 MB PGM -> grid).
void BM_LoadWarehouse(benchmark::State& state) {
  const std::string path = std::string(PECMAN_SOURCE_DIR) + "/tests/data/maps/warehouse.yaml";
  for (auto _ : state) {
    auto m = loadMap(path);
    if (!m) {
      state.SkipWithError(m.error().message.c_str());
      return;
    }
    benchmark::DoNotOptimize(m->grid.data.data());
  }
}
BENCHMARK(BM_LoadWarehouse)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace pecman::mapping

BENCHMARK_MAIN();
