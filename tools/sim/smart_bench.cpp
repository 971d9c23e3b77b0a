#include "tools/sim/smart_bench.hpp"

#include <algorithm>
#include <cmath>

#include "central/planner/planner.hpp"
#include "tools/sim/path_follow.hpp"

namespace pecman::sim {

core::Result<void> SmartBenchConfig::validate() const {
  auto bad = [](const std::string& what, double v) {
    return core::makeError(what + ", got " + std::to_string(v));
  };
  if (!(obstacle_speed >= 0.0 && obstacle_speed <= 50.0))
    return bad("obstacle_speed must be in 0..50 m/s", obstacle_speed);
  if (!(robot_speed > 0.0 && robot_speed <= 50.0))
    return bad("robot_speed must be in (0, 50] m/s", robot_speed);
  if (!(step > 0.0 && step <= 100.0)) return bad("step must be in (0, 100] m", step);
  if (!(time_limit > 0.0 && time_limit <= 1e5))
    return bad("time_limit must be in (0, 1e5] s", time_limit);
  if (!(dt > 0.0 && dt <= 1.0 && time_limit / dt <= kMaxSteps)) {
    return bad("dt must be in (0, 1] s and give at most 1e6 steps per trial (dt >= " +
                   std::to_string(time_limit / kMaxSteps) + " s for the " +
                   std::to_string(time_limit) + " s time limit)",
               dt);
  }
  if (trials < 1 || obstacles < 0 || !(obstacle_radius > 0.0)) {
    return core::makeError("trials must be >= 1, obstacles >= 0 and obstacle_radius > 0");
  }
  return {};
}
namespace {

using core::Vec2;

struct Disc {
  Vec2 pos;
  Vec2 waypoint;
  Vec2 vel{0.0, 0.0};
};

constexpr double kSize = 32.0;
const Vec2 kStart(2.0, 2.0);
const Vec2 kGoal(30.0, 30.0);
constexpr double kReach = 0.5;  // waypoint / goal reach threshold [m]

core::WallMap borderMap() {
  core::WallMap m(core::Box{Vec2(0, 0), Vec2(kSize, kSize)});
  const Vec2 c[4] = {Vec2(0, 0), Vec2(kSize, 0), Vec2(kSize, kSize), Vec2(0, kSize)};
  for (int i = 0; i < 4; ++i) (void)m.addWall(core::Segment{c[i], c[(i + 1) % 4]});
  return m;
}

// Random waypoints: heading and distance uniform, inside the room, and not
// within 4 m + radius of the goal (the obstacles never sit on the goal).
void pickWaypoint(Disc& d, double radius, core::Rng& rng) {
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const double dist = rng.uniform(0.0, 10.0);
    const double heading = rng.uniform(0.0, 2.0 * M_PI);
    const Vec2 w = d.pos + dist * Vec2(std::cos(heading), std::sin(heading));
    const bool inside = w.x() > radius && w.x() < kSize - radius && w.y() > radius &&
                        w.y() < kSize - radius;
    if (inside && core::dist(w, kGoal) >= 4.0 + radius) {
      d.waypoint = w;
      return;
    }
  }
  d.waypoint = d.pos;
}

SmartTrial runTrial(const SmartBenchConfig& cfg, std::uint64_t seed, const core::Clock* clock,
                    std::vector<double>& replan_us) {
  SmartTrial t;
  t.seed = seed;
  core::Rng world_rng(seed);
  core::Rng plan_rng = world_rng.split(1);
  planner::Params p;
  p.iterations = cfg.iterations;
  p.step = cfg.step;
  p.clearance = cfg.clearance;
  planner::Planner planner(p, borderMap(), kGoal, plan_rng, clock);

  // Initial positions: a 3 x 5 grid over the room (as in the SMART code).
  std::vector<Disc> discs;
  const double xs[3] = {6.0, 16.0, 26.0};
  const double ys[5] = {6.0, 11.0, 16.0, 21.0, 26.0};
  for (int i = 0; i < cfg.obstacles; ++i) {
    Disc d;
    d.pos = Vec2(xs[i % 3], ys[(i / 3) % 5]);
    d.waypoint = d.pos;
    discs.push_back(d);
  }
  Vec2 robot = kStart;
  std::vector<planner::Obstacle> obs(discs.size());
  for (double time = 0.0; time < cfg.time_limit; time += cfg.dt) {
    // Obstacles pick waypoints and move at constant speed.
    for (Disc& d : discs) {
      if (core::dist(d.pos, d.waypoint) <= kReach) pickWaypoint(d, cfg.obstacle_radius, world_rng);
      const Vec2 to = d.waypoint - d.pos;
      const double len = to.norm();
      const double stepd = cfg.obstacle_speed * cfg.dt;
      d.vel = len > 1e-12 ? Vec2(to / len * cfg.obstacle_speed) : Vec2(0, 0);
      d.pos = (len <= stepd) ? d.waypoint : Vec2(d.pos + to / len * stepd);
    }
    for (std::size_t i = 0; i < discs.size(); ++i) {
      obs[i] = planner::Obstacle{discs[i].pos, discs[i].vel, cfg.obstacle_radius};
    }
    for (const Disc& d : discs) {
      if (core::dist(d.pos, robot) <= cfg.obstacle_radius) {
        t.collision = true;
        t.time_s = time;
        return t;
      }
    }
    if (core::dist(robot, kGoal) <= kReach) {
      t.success = true;
      t.time_s = time;
      return t;
    }
    const planner::MorphReport rep = planner.onObstacles(obs, robot, cfg.robot_speed);
    if (rep.replanned) {
      ++t.replans;
      replan_us.push_back(rep.micros);
    }
    if (rep.stopped) {
      ++t.stopped_steps;
      continue;  // no valid path: stay put this step
    }
    const Vec2 next = advanceAlong(planner.currentPath().points, cfg.robot_speed * cfg.dt);
    t.path_length += core::dist(robot, next);
    robot = next;
  }
  t.timeout = true;
  t.time_s = cfg.time_limit;
  return t;
}

}  // namespace

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

SmartBenchResult runSmartBench(const SmartBenchConfig& cfg, const core::Clock* clock) {
  SmartBenchResult r;
  int successes = 0;
  for (int i = 0; i < cfg.trials; ++i) {
    r.trials.push_back(runTrial(cfg, cfg.seed + static_cast<std::uint64_t>(i), clock, r.replan_us));
    successes += r.trials.back().success;
    r.collisions += r.trials.back().collision;
    r.timeouts += r.trials.back().timeout;
  }
  r.success_rate = cfg.trials > 0 ? static_cast<double>(successes) / cfg.trials : 0.0;
  if (!r.replan_us.empty()) {
    double sum = 0.0;
    for (double us : r.replan_us) sum += us;
    r.replan_ms_mean = sum / static_cast<double>(r.replan_us.size()) / 1000.0;
    r.replan_ms_median = percentile(r.replan_us, 0.5) / 1000.0;
    r.replan_ms_p99 = percentile(r.replan_us, 0.99) / 1000.0;
  }
  return r;
}

}  // namespace pecman::sim
