// Phases 1 and 2: LiDAR scan, new wall portions, shared perception.
#include <cmath>

#include "tools/sim/simulation_agent.hpp"

namespace pecman::sim {
namespace {

struct Target {
  core::Circle disc;
  Vec2 vel;
  bool robot;
  int index;
};

}  // namespace

void Simulation::scanAndShare() {
  const core::WallMap& truth = scenario_.walls;
  const double range = config_.sensor_range;
  const int rays = std::max(1, config_.lidar_rays);
  if (ray_dirs_.size() != static_cast<std::size_t>(rays)) {  // the same directions every step
    ray_dirs_.clear();
    for (int k = 0; k < rays; ++k) {
      const double ang = 2.0 * M_PI * k / rays;
      ray_dirs_.emplace_back(std::cos(ang), std::sin(ang));
    }
  }
  std::vector<Target> targets;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> fresh;
  std::vector<char> seen;
  for (auto& ap : agents_) {
    Agent& a = *ap;
    a.hits.clear();
    a.found.clear();
    a.seen_peds.clear();
    a.seen_robots.clear();
    if (a.done) continue;
    // Discs the rays can hit: pedestrians and the other robots in range.
    targets.clear();
    for (std::size_t k = 0; k < peds_.size(); ++k) {
      if (core::dist(peds_[k].pos, a.pos) <= range + config_.ped_radius) {
        targets.push_back({{peds_[k].pos, config_.ped_radius}, peds_[k].vel, false, static_cast<int>(k)});
      }
    }
    for (const auto& bp : agents_) {
      if (bp.get() != &a && core::dist(bp->pos, a.pos) <= range + config_.robot_radius) {
        targets.push_back({{bp->pos, config_.robot_radius}, bp->vel, true, bp->id});
      }
    }
    seen.assign(targets.size(), 0);
    // Consecutive rays that hit the same wall form a run: the portion
    // between the extreme hit points is what the LiDAR has actually seen.
    std::int64_t run_wall = -1;
    double run_t0 = 0.0, run_t1 = 0.0;
    auto flush = [&] {
      if (run_wall < 0) return;
      const auto w = static_cast<std::size_t>(run_wall);
      run_wall = -1;
      fresh.clear();
      a.known.mark(w, a.known.cellAt(w, run_t0), a.known.cellAt(w, run_t1), fresh);
      for (const auto& [c0, c1] : fresh) {
        a.new_walls.push_back(a.known.piece(w, c0, c1));
        a.found.push_back({w, {c0, c1}});
        ++a.res.walls_discovered;
      }
    };
    for (int k = 0; k < rays; ++k) {
      const Vec2 dir = ray_dirs_[static_cast<std::size_t>(k)];
      double best = range;
      std::int64_t wall = -1;
      int target = -1;
      if (const auto h = truth.rayCast(a.pos, dir, range)) {
        best = h->range;
        wall = h->wall;
      }
      for (std::size_t t = 0; t < targets.size(); ++t) {
        if (const auto d = core::rayCircle(a.pos, dir, targets[t].disc); d && *d < best) {
          best = *d;
          target = static_cast<int>(t);
          wall = -1;
        }
      }
      if (wall >= 0) {
        const Vec2 p = a.pos + best * dir;
        a.hits.push_back(p);
        const double s = core::closestParam(truth.wall(static_cast<std::size_t>(wall)), p);
        // Consecutive rays on the same wall: the part between them is seen.
        if (wall == run_wall) {
          run_t0 = std::min(run_t0, s);
          run_t1 = std::max(run_t1, s);
        } else {
          flush();
          run_wall = wall;
          run_t0 = run_t1 = s;
        }
      } else {
        flush();
        if (target >= 0) {
          a.hits.push_back(a.pos + best * dir);
          seen[static_cast<std::size_t>(target)] = 1;
        }
      }
    }
    flush();
    for (std::size_t t = 0; t < targets.size(); ++t) {
      if (!seen[t]) continue;
      const planner::Obstacle o{targets[t].disc.c, targets[t].vel, targets[t].disc.r};
      (targets[t].robot ? a.seen_robots : a.seen_peds).push_back(o);
    }
  }
  if (!config_.shared) return;
  // Shared perception: the coordinator hands every new portion to everyone.
  for (const auto& ap : agents_) {
    for (const auto& [w, cells] : ap->found) {
      for (auto& bp : agents_) {
        if (bp.get() == ap.get() || bp->done) continue;
        if (faults_->dropShare(static_cast<std::size_t>(bp->id))) continue;  // fault injection
        fresh.clear();
        bp->known.mark(w, cells.first, cells.second, fresh);
        for (const auto& [c0, c1] : fresh) {
          bp->new_walls.push_back(bp->known.piece(w, c0, c1));
          ++bp->res.walls_received;
        }
      }
    }
  }
}

}  // namespace pecman::sim
