// pecman-bench-fleet (part 2): the server's planning load at scale.
//
// 16 robots on the Hospital scenario (pecman::sim::generateScenario
// "hospital": 96 m x 96 m, 200 walls, Table I: 30000 RRT* iterations, step
// 1.5 m), planning at 20 Hz in real time on a pool of planner workers (robot
// i pinned to worker i % W, the server's pool mode), each robot a perfect
// follower of its own path at 1 m/s, shared perception: an ingest thread
// reveals, once a second per robot, the true walls within 10 m of it and
// appends them to the DeltaLog (as the server's ingest does with map
// deltas). Other robots are dynamic obstacles (buildObstacles). Goals and
// starts are 16 invented pairs in free space, >= 30 m apart and reachable.
//
// Reported per run (counters): p50/p99/max of one robot's planning cycle
// (RobotPlanner::cycle: drain deltas, onWalls repair, onObstacles morph)
// [ms], slots (worker x 50 ms periods), dropped (slots whose work overran
// the 50 ms), cpu (process CPU time / wall time, 1.0 = one core busy),
// walls delivered, rebuilds. The initial tree builds are done before the
// timed window.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "central/fleet/cycle_stats.hpp"
#include "central/fleet/delta_log.hpp"
#include "central/fleet/fleet_state.hpp"
#include "central/fleet/robot_planner.hpp"
#include "tools/sim/scenario.hpp"

namespace pecman::fleet {
namespace {

using Clock = std::chrono::steady_clock;

double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// 16 start/goal pairs in free space (deterministic for the seed).
bool inventPairs(const core::WallMap& walls, int n, std::uint64_t seed, std::vector<core::Vec2>& starts,
                 std::vector<core::Vec2>& goals) {
  core::Rng rng(seed);
  const core::Box& b = walls.bounds();
  auto farFrom = [](const std::vector<core::Vec2>& pts, const core::Vec2& p, double d) {
    for (const auto& q : pts) {
      if (core::dist(p, q) < d) return false;
    }
    return true;
  };
  for (int tries = 0; tries < 200000 && static_cast<int>(starts.size()) < n; ++tries) {
    const core::Vec2 s(rng.uniform(b.min.x() + 2, b.max.x() - 2), rng.uniform(b.min.y() + 2, b.max.y() - 2));
    const core::Vec2 g(rng.uniform(b.min.x() + 2, b.max.x() - 2), rng.uniform(b.min.y() + 2, b.max.y() - 2));
    if (core::dist(s, g) < 30.0 || !walls.pointClear(s, 1.2) || !walls.pointClear(g, 1.2)) continue;
    if (!farFrom(starts, s, 3.0) || !farFrom(goals, g, 3.0)) continue;
    if (!sim::reachable(walls, s, g, 0.5)) continue;
    starts.push_back(s);
    goals.push_back(g);
  }
  return static_cast<int>(starts.size()) == n;
}

struct Robot {
  std::unique_ptr<RobotPlanner> planner;
  core::Vec2 pos;
  std::vector<PeerView> peers;
  std::vector<planner::Obstacle> obstacles;
};

/// Moves `pos` up to `d` metres along `path` (robot first): a perfect follower.
core::Vec2 advance(const std::vector<core::Vec2>& path, core::Vec2 pos, double d) {
  for (std::size_t i = 1; i < path.size() && d > 0.0; ++i) {
    const double seg = core::dist(pos, path[i]);
    if (seg >= d) return pos + (path[i] - pos) * (d / std::max(seg, 1e-12));
    d -= seg;
    pos = path[i];
  }
  return pos;
}

void BM_Scaling16Hospital(benchmark::State& state) {
  const int n = 16;
  const int workers = static_cast<int>(state.range(1));
  const double seconds = static_cast<double>(state.range(0));
  auto sc = sim::generateScenario("hospital", 1, 4);
  if (!sc) return state.SkipWithError(sc.error().message.c_str());
  const core::WallMap& truth = sc->walls;
  std::vector<core::Vec2> starts, goals;
  if (!inventPairs(truth, n, 7, starts, goals)) return state.SkipWithError("could not place 16 start/goal pairs");

  FleetConfig c;
  c.bounds = truth.bounds();
  c.mode = MapMode::kShared;
  c.planner.iterations = sc->iterations;
  c.planner.step = sc->step;
  c.robot_max_speed = 1.0;
  for (int i = 0; i < n; ++i) c.robots.push_back(RobotConfig{"robot" + std::to_string(i + 1), {}, goals[i], 0.0});
  const double dt = 1.0 / c.rates.control_hz;

  for (auto _ : state) {
    DeltaLog log;
    FleetState fleet(n);
    std::vector<Robot> robots(n);
    core::Rng seeder(c.seed);
    for (int i = 0; i < n; ++i) {  // initial trees: not timed
      robots[i].planner = std::make_unique<RobotPlanner>(c, i, log, seeder.split(static_cast<std::uint64_t>(i)).next(),
                                                         &core::steadyClock());
      if (auto e = robots[i].planner->setGoal(goals[i]); !e) return state.SkipWithError(e.error().message.c_str());
      robots[i].pos = starts[i];
      fleet.setPose(i, core::Pose2{starts[i].x(), starts[i].y(), 0.0}, 0.0);
    }
    std::atomic<bool> stop{false};
    std::vector<CycleStats> per_cycle(workers), per_slot(workers);
    std::atomic<std::uint64_t> rebuilds{0};
    const auto t_start = Clock::now();
    auto since = [&] { return std::chrono::duration<double>(Clock::now() - t_start).count(); };
    const double cpu0 = cpuSeconds();

    auto worker = [&](int w) {
      const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dt));
      auto next = Clock::now();
      while (!stop.load()) {
        const auto slot0 = Clock::now();
        for (int i = w; i < n; i += workers) {
          Robot& r = robots[i];
          r.pos = advance(r.planner->path(), r.pos, c.robot_max_speed * dt);
          fleet.setPose(i, core::Pose2{r.pos.x(), r.pos.y(), 0.0}, since());
          r.peers.assign(n, PeerView{});
          for (int j = 0; j < n; ++j) {
            if (j == i) continue;
            const RobotSnapshot o = fleet.poseSnapshot(j);
            r.peers[j] = PeerView{true, true, 0.0, o.pose.position(), o.vel};
          }
          buildObstacles(i, false, r.peers, {}, c, r.obstacles);
          CycleInput in;
          in.robot = r.pos;
          in.speed = r.planner->atGoal(r.pos) ? 0.0 : c.robot_max_speed;
          in.obstacles = r.obstacles;
          const CycleReport rep = r.planner->cycle(in);
          per_cycle[w].add(rep.micros);
          if (rep.rebuild) rebuilds.fetch_add(1);
        }
        const double slot_us = std::chrono::duration<double, std::micro>(Clock::now() - slot0).count();
        per_slot[w].add(slot_us);
        next += period;
        if (Clock::now() > next) {
          const auto missed = static_cast<std::uint64_t>((Clock::now() - next) / period) + 1;
          per_slot[w].addDropped(missed);
          next += period * static_cast<std::int64_t>(missed);
        }
        std::this_thread::sleep_until(next);
      }
    };
    // The ingest stand-in: once a second per robot (staggered), the true walls
    // within 10 m of it that nobody revealed yet -> one delta.
    std::vector<char> revealed(truth.size(), 0);
    std::uint64_t walls_sent = 0;
    auto ingest = [&] {
      int k = 0;
      auto next = Clock::now();
      const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / n));
      while (!stop.load()) {
        const core::Vec2 p = fleet.poseSnapshot(k).pose.position();
        std::vector<core::Segment> fresh;
        for (std::size_t w = 0; w < truth.size(); ++w) {
          if (!revealed[w] && core::pointSegmentDistance(p, truth.wall(w)) < 10.0) {
            revealed[w] = 1;
            fresh.push_back(truth.wall(w));
          }
        }
        walls_sent += fresh.size();
        if (!fresh.empty()) (void)log.append(k, std::move(fresh));
        k = (k + 1) % n;
        next += period;
        std::this_thread::sleep_until(next);
      }
    };
    std::vector<std::thread> ts;
    for (int w = 0; w < workers; ++w) ts.emplace_back(worker, w);
    ts.emplace_back(ingest);
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    stop = true;
    for (auto& t : ts) t.join();
    const double wall_s = since();
    const double cpu = (cpuSeconds() - cpu0) / wall_s;
    state.SetIterationTime(wall_s);

    CycleStats cycles, slots;
    for (int w = 0; w < workers; ++w) {
      cycles.merge(per_cycle[w]);
      slots.merge(per_slot[w]);
    }
    int at_goal = 0;
    for (int i = 0; i < n; ++i) at_goal += robots[i].planner->atGoal(robots[i].pos) ? 1 : 0;
    state.counters["p50_ms"] = cycles.quantile(0.5) / 1000.0;
    state.counters["p99_ms"] = cycles.quantile(0.99) / 1000.0;
    state.counters["max_ms"] = cycles.max() / 1000.0;
    state.counters["slot_p99_ms"] = slots.quantile(0.99) / 1000.0;
    state.counters["cycles"] = static_cast<double>(cycles.count());
    state.counters["slots"] = static_cast<double>(slots.count());
    state.counters["dropped"] = static_cast<double>(slots.dropped());
    state.counters["cpu"] = cpu;
    state.counters["walls"] = static_cast<double>(walls_sent);
    state.counters["rebuilds"] = static_cast<double>(rebuilds.load());
    state.counters["at_goal"] = at_goal;
  }
}
// Args: seconds of real time, planner workers (2 = this machine's cores; 16 =
// one thread per robot, the server's default).
BENCHMARK(BM_Scaling16Hospital)->Args({30, 2})->Args({30, 16})->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);

}  // namespace
}  // namespace pecman::fleet
