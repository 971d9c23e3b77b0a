// Planner benchmarks: tree construction, static repair strategies, dynamic
// morphing. Peers (OMPL) live in ompl_bench.cpp in the same binary.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "central/planner/planner.hpp"
#include "tools/bench/bench_maps.hpp"

namespace pecman::bench {
namespace {

using core::Vec2;
using planner::Params;
using planner::Planner;

// Grows a tree of exactly `nodes` nodes (the iteration count is reported).
void BM_Build(benchmark::State& state, core::WallMap map, Vec2 goal, double step,
              double clearance) {
  const auto nodes = static_cast<std::size_t>(state.range(0));
  std::uint64_t seed = 1;
  double iterations = 0, cost = 0;
  for (auto _ : state) {
    core::Rng rng(seed++);
    Params p;
    p.iterations = 1;
    p.step = step;
    p.clearance = clearance;
    Planner planner(p, map, goal, rng);
    const auto g = planner.growToNodes(nodes, static_cast<int>(nodes) * 50);
    iterations += g.iterations;
    benchmark::DoNotOptimize(planner.tree().liveCount());
    state.PauseTiming();
    planner.onObstacles({}, Vec2(2, 2), 0.0);
    cost += planner.currentPath().cost;
    state.ResumeTiming();
  }
  state.counters["iterations"] = iterations / static_cast<double>(state.iterations());
  state.counters["path_cost"] = cost / static_cast<double>(state.iterations());
}

BENCHMARK_CAPTURE(BM_Build, building41_clear05, building41(), Vec2(30, 30), 1.0, 0.5)
    ->Arg(5000)->Arg(15000)->Unit(benchmark::kMillisecond);
// The same problem as the OMPL peers (0.3 m clearance).
BENCHMARK_CAPTURE(BM_Build, building41_clear03, building41(), Vec2(30, 30), 1.0, 0.3)
    ->Arg(5000)->Arg(15000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Build, random192_400walls, randomWalls(192, 400, 7), Vec2(190, 190), 2.0, 0.5)
    ->Arg(160000)->Unit(benchmark::kMillisecond)->Iterations(3);

// One new wall on a 15K-node tree, robot at the start (2, 2), goal (30, 30).
// Set 0 ("each_wall"): for each of the building's 37 interior walls, a tree
// grown without that wall, which is then discovered — the typical case,
// averaged over the walls. Set 1 ("corridor_cut"): the worst case, a new
// wall across the corridor every path uses (a third of the tree is cut off).
constexpr int kIterations15k = 21700;  // gives ~15K nodes on this map

std::vector<std::pair<Planner, core::Segment>> prepared(planner::Strategy s, int set,
                                                        core::Rng& rng) {
  std::vector<std::pair<Planner, core::Segment>> out;
  Params p;
  p.iterations = kIterations15k;
  p.strategy = s;
  const core::WallMap full = building41();
  if (set == 1) {
    Planner planner(p, full, Vec2(30, 30), rng);
    planner.onObstacles({}, Vec2(2, 2), 0.0);
    out.emplace_back(std::move(planner), core::Segment{Vec2(16, 14), Vec2(16, 16.5)});
    return out;
  }
  for (std::size_t k = 4; k < full.size(); ++k) {  // walls 0..3 are the outline
    core::WallMap without(full.bounds());
    for (std::size_t i = 0; i < full.size(); ++i) {
      if (i != k) (void)without.addWall(full.wall(i));
    }
    Planner planner(p, without, Vec2(30, 30), rng);
    planner.onObstacles({}, Vec2(2, 2), 0.0);
    out.emplace_back(std::move(planner), full.wall(k));
  }
  return out;
}

void BM_RepairOneWall(benchmark::State& state, planner::Strategy s) {
  core::Rng rng(11);
  const auto bases = prepared(s, static_cast<int>(state.range(0)), rng);
  double cut = 0, rebuilds = 0, checked = 0, skipped = 0;
  std::size_t k = 0;
  bool failed = false;
  for (auto _ : state) {
    state.PauseTiming();
    const auto& [base, wall] = bases[k++ % bases.size()];
    Planner planner = base;
    state.ResumeTiming();
    const auto rep = planner.onWalls({&wall, 1}, Vec2(2, 2));
    benchmark::DoNotOptimize(rep);
    state.PauseTiming();
    failed |= !rep.path_found;
    cut += rep.edges_cut + rep.nodes_removed;
    checked += rep.edges_checked;
    rebuilds += rep.rebuild;
    skipped += rep.skipped;
    state.ResumeTiming();
  }
  if (failed) state.SkipWithError("no path after a repair");
  const double n = static_cast<double>(state.iterations());
  state.counters["pruned"] = cut / n;
  state.counters["edges_checked"] = checked / n;
  state.counters["rebuild"] = rebuilds / n;
  state.counters["skipped"] = skipped / n;
}

BENCHMARK_CAPTURE(BM_RepairOneWall, eager, planner::Strategy::kEager)
    ->ArgName("set")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_RepairOneWall, lazy_eager, planner::Strategy::kLazyEager)
    ->ArgName("set")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_RepairOneWall, swift, planner::Strategy::kSwift)
    ->ArgName("set")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_RepairOneWall, full_rebuild, planner::Strategy::kFullRebuild)
    ->ArgName("set")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Dynamic morph: the robot walks the SMART benchmark room with N moving discs
// (r = 1 m, 2 m/s); every control step is timed. Reports the median and p99
// of the steps that replanned, and of all steps.
void BM_Morph(benchmark::State& state) {
  const int n_obs = static_cast<int>(state.range(0));
  std::vector<double> replan_us, step_us;
  for (auto _ : state) {
    state.PauseTiming();
    core::Rng rng(5), world(9);
    Params p;
    p.iterations = 15000;
    p.clearance = 0.0;
    core::WallMap room(core::Box{Vec2(0, 0), Vec2(32, 32)});
    Planner planner(p, room, Vec2(30, 30), rng, &core::steadyClock());
    std::vector<planner::Obstacle> obs(n_obs);
    for (auto& o : obs) {
      o.pos = Vec2(world.uniform(4, 28), world.uniform(4, 28));
      const double a = world.uniform(0, 2 * M_PI);
      o.vel = 2.0 * Vec2(std::cos(a), std::sin(a));
      o.radius = 1.0;
    }
    Vec2 robot(2, 2);
    state.ResumeTiming();
    for (int step = 0; step < 200 && (robot - Vec2(30, 30)).norm() > 0.5; ++step) {
      const auto rep = planner.onObstacles(obs, robot, 4.0);
      state.PauseTiming();
      step_us.push_back(rep.micros);
      if (rep.replanned) replan_us.push_back(rep.micros);
      for (auto& o : obs) {
        o.pos += o.vel * 0.05;
        if (o.pos.x() < 1 || o.pos.x() > 31) o.vel.x() = -o.vel.x();
        if (o.pos.y() < 1 || o.pos.y() > 31) o.vel.y() = -o.vel.y();
      }
      const auto& pts = planner.currentPath().points;
      if (!rep.stopped && pts.size() > 1) {
        const Vec2 d = pts[1] - robot;
        robot += d.norm() > 0.2 ? Vec2(d.normalized() * 0.2) : d;
      }
      state.ResumeTiming();
    }
  }
  auto pct = [](std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
  };
  state.counters["replan_p50_us"] = pct(replan_us, 0.5);
  state.counters["replan_p99_us"] = pct(replan_us, 0.99);
  state.counters["step_p50_us"] = pct(step_us, 0.5);
  state.counters["replans"] = static_cast<double>(replan_us.size());
}

BENCHMARK(BM_Morph)->Arg(15)->Arg(30)->Unit(benchmark::kMillisecond)->Iterations(3);

// Swift's near-path scan on a University-sized tree (160K nodes on 192 m):
// all nodes within 10 m of a 250 m path (arg 0, the scan as it was, the
// peer) against only those in cells near the 120 walls known so far (arg 1,
// what Swift now visits; Planner::scanNearPath). Tree-level, no edge checks.
void BM_NearPathScan(benchmark::State& state) {
  const bool flagged = state.range(0) != 0;
  core::Rng rng(5);
  planner::Tree tree(core::Box{Vec2(0, 0), Vec2(192, 192)}, 0.5);
  for (int i = 0; i < 160000; ++i) tree.add(Vec2(rng.uniform(0, 192), rng.uniform(0, 192)), planner::kMainTree);
  for (int w = 0; w < 120; ++w) {
    const Vec2 a(rng.uniform(5, 187), rng.uniform(5, 187));
    const Vec2 b = rng.uniform() < 0.5 ? Vec2(a.x() + rng.uniform(1, 5), a.y()) : Vec2(a.x(), a.y() + rng.uniform(1, 5));
    tree.flagCellsNear(core::Segment{a, b}, 2.5);
  }
  std::vector<Vec2> path{Vec2(10, 10)};
  while (path.size() < 500) {  // a 0.5 m-step walk to the far corner
    const Vec2 d = (Vec2(182, 182) - path.back()).normalized();
    const Vec2 jitter(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
    path.push_back(path.back() + 0.5 * (d + jitter).normalized());
  }
  std::size_t visited = 0;
  for (auto _ : state) {
    visited = 0;
    tree.forNearPolyline(path, 10.0, [&](planner::NodeId) { ++visited; }, flagged);
    benchmark::DoNotOptimize(visited);
  }
  state.counters["nodes_visited"] = static_cast<double>(visited);
}
BENCHMARK(BM_NearPathScan)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace pecman::bench
