// Phases 3 and 4 and the motion of agents and pedestrians.
#include <algorithm>
#include <cmath>

#include "tools/sim/path_follow.hpp"
#include "tools/sim/simulation_agent.hpp"

namespace pecman::sim {

void nextPedestrianLeg(Pedestrian& p, const core::WallMap& walls, const SimConfig& cfg,
                       core::Rng& rng, const SolidFn& walkable) {
  for (int attempt = 0; attempt < 20; ++attempt) {
    const double a = rng.uniform(0.0, 2.0 * M_PI);
    const double d = rng.uniform(1.0, 10.0);
    const Vec2 w = p.pos + d * Vec2(std::cos(a), std::sin(a));
    if (!walls.bounds().contains(w, -cfg.ped_radius)) continue;
    if (!walls.segmentClear(p.pos, w, cfg.ped_radius)) continue;
    if (walkable && !walkable(w)) continue;
    p.waypoint = w;
    p.speed = rng.uniform(cfg.ped_speed_min, cfg.ped_speed_max);
    return;
  }
  p.waypoint = p.pos;
}

void Simulation::repair() {
  std::vector<planner::Obstacle> obs;
  for (auto& ap : agents_) {
    Agent& a = *ap;
    if (a.done) continue;
    const auto i = static_cast<std::size_t>(a.id);
    if (!faults_->plannerAnswers(i, time_)) continue;  // killed planner: no repair, no new plan
    if (!a.new_walls.empty()) {
      a.planner->onWalls(a.new_walls, a.pos);
      a.new_walls.clear();
    }
    // The King ignores the other robots; everyone else treats them (and the
    // pedestrians) as dynamic obstacles.
    obs = a.seen_peds;
    if (a.cmd.mode != core::CoordMode::kKing) obs.insert(obs.end(), a.seen_robots.begin(), a.seen_robots.end());
    const auto& delivered = faults_->active() ? faults_->deliverObstacles(i, obs) : obs;  // lost updates
    const planner::MorphReport m = a.planner->onObstacles(delivered, a.pos, config_.robot_speed);
    if (m.stopped) ++a.res.stopped_steps;
    a.path = a.planner->currentPath().points;
    faults_->planPublished(i, time_);
  }
}

void Simulation::coordinate() {
  if (!layer_) return;
  std::vector<AgentView> views;
  views.reserve(agents_.size());
  for (const auto& ap : agents_) {
    const Agent& a = *ap;
    AgentView v;
    v.id = a.id;
    v.pos = a.pos;
    v.vel = a.vel;
    v.goal = a.goal;
    v.radius = config_.robot_radius;
    v.max_speed = config_.robot_speed;
    v.active = !a.done;
    v.path = &a.path;
    v.known = &a.planner->map();
    double len = 0.0;
    for (std::size_t i = 0; i + 1 < a.path.size(); ++i) len += core::dist(a.path[i], a.path[i + 1]);
    v.dist_to_goal = a.path.size() >= 2 ? len : core::dist(a.pos, a.goal);
    views.push_back(v);
  }
  std::vector<core::CoordCommand> cmds(agents_.size());
  layer_->step(time_, config_.dt, views, scenario_.walls, cmds);
  for (std::size_t i = 0; i < agents_.size(); ++i) agents_[i]->cmd = cmds[i];
}

void Simulation::move() {
  const core::WallMap& truth = scenario_.walls;
  const double r = config_.robot_radius;
  const double v = config_.robot_speed;
  const double dt = config_.dt;
  for (auto& ap : agents_) {
    Agent& a = *ap;
    const auto i = static_cast<std::size_t>(a.id);
    if (a.done || faults_->estopped(i, time_)) {  // onboard e-stop: stale plan -> zero velocity
      a.vel = Vec2(0, 0);
      continue;
    }
    const Vec2 old = a.pos;
    Vec2 target = a.pos;
    // Straight towards p at `speed` at most (flee, pushed).
    const auto towards = [&](Vec2 p, double speed) {
      const Vec2 d = p - a.pos;
      const double len = d.norm();
      return len <= speed * dt ? p : Vec2(a.pos + d / len * speed * dt);
    };
    switch (a.cmd.mode) {
      case core::CoordMode::kFollow:
      case core::CoordMode::kKing:
        // Pure pursuit of the carrot one step ahead on the path.
        // (A killed planner's last plan is followed from where the robot is.)
        if (a.path.size() >= 2) {
          target = faults_->plannerAnswers(i, time_) ? advanceAlong(a.path, v * dt) : lookaheadPoint(a.path, a.pos, v * dt);
        }
        break;
      case core::CoordMode::kFlee:
        target = towards(a.cmd.target, a.cmd.max_speed > 0.0 ? std::min(a.cmd.max_speed, v) : v);
        break;
      case core::CoordMode::kPushed:
        // A pushed robot drives to its target at its own speed at most (it
        // was displaced there at once, up to 5 m/s, before issue 20 item 4).
        target = towards(a.cmd.target, v);
        break;
      case core::CoordMode::kHold:
        break;
    }
    if (target != a.pos) {
      // Physics: a robot never moves through (or into) a real wall.
      if (truth.segmentClear(a.pos, target, 0.98 * r)) {
        a.res.distance_m += core::dist(a.pos, target);
        a.pos = target;
      } else {
        ++a.res.wall_collisions;
      }
    }
    a.vel = (a.pos - old) / dt;
    if (core::dist(a.pos, a.goal) <= config_.goal_tolerance) {
      a.done = true;
      a.res.reached = true;
      a.res.time_s = time_ + dt;
      a.progress.idle(time_ + dt);
    } else if (a.progress.update(time_ + dt, a.pos, a.goal) == core::ProgressWatch::Event::kStuck) {
      ++a.res.stuck_episodes;  // reported, not acted on (the planner's own no-path rebuild stays)
    }
  }
  // Contacts (robots stay physically present at their goals): steps in
  // contact, and onsets (a touch that lasts counts once).
  const std::size_t n = agents_.size(), np = peds_.size();
  robot_touch_.resize(n * n, 0);
  ped_touch_.resize(n * np, 0);
  for (std::size_t i = 0; i < n; ++i) {
    Agent& a = *agents_[i];
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool touch = core::dist(a.pos, agents_[j]->pos) < 2.0 * r - 1e-9;
      if (touch) {
        ++a.res.robot_collisions;
        ++agents_[j]->res.robot_collisions;
        if (!robot_touch_[i * n + j]) {
          ++a.res.robot_contacts;
          ++agents_[j]->res.robot_contacts;
        }
      }
      robot_touch_[i * n + j] = touch;
    }
    const bool parked = a.done && a.res.time_s < time_;  // pedestrians walk around it
    for (std::size_t k = 0; k < np; ++k) {
      const bool touch = !parked && core::dist(a.pos, peds_[k].pos) < r + config_.ped_radius - 1e-9;
      if (touch) {
        ++a.res.ped_collisions;
        if (!ped_touch_[i * np + k]) ++a.res.ped_contacts;
      }
      ped_touch_[i * np + k] = touch;
    }
  }
}

void Simulation::movePedestrians() {
  const core::WallMap& truth = scenario_.walls;
  const double pr = config_.ped_radius;
  for (Pedestrian& p : peds_) {
    if (core::dist(p.pos, p.waypoint) < 0.2) nextPedestrianLeg(p, truth, config_, world_rng_, scenario_.walkable);
    const Vec2 d = p.waypoint - p.pos;
    const double len = d.norm();
    if (len < 1e-9) {
      p.vel = Vec2(0, 0);
      continue;
    }
    const double stepd = std::min(len, p.speed * config_.dt);
    const Vec2 next = p.pos + d / len * stepd;
    if (truth.segmentClear(p.pos, next, pr)) {
      p.vel = (next - p.pos) / config_.dt;
      p.pos = next;
    } else {
      p.vel = Vec2(0, 0);
      p.waypoint = p.pos;  // choose another direction next step
    }
  }
}

TrialResult Simulation::result() const {
  TrialResult r;
  r.scenario = scenario_.name;
  r.seed = config_.seed;
  r.strategy = planner::toString(config_.strategy);
  r.mode = config_.shared ? "shared" : "independent";
  r.steps = steps_;
  r.wall_ms = wall_ms_;
  r.success = !agents_.empty();
  r.faults = config_.faults.any();
  for (const auto& ap : agents_) {
    AgentResult a = ap->res;
    a.faults = faults_->stats(static_cast<std::size_t>(ap->id));
    const planner::Counters& c = ap->planner->counters();
    a.rebuilds = c.rebuilds;
    a.replans = c.replans;
    a.static_repairs = c.static_repairs;
    a.static_skipped = c.static_skipped;
    a.replan_ms = c.replan_micros / 1000.0;
    a.stuck_s = ap->progress.stuckTime(time_);
    r.stuck_agents += a.stuck_episodes > 0 ? 1 : 0;
    if (!a.reached) a.time_s = time_;
    r.success = r.success && a.reached;
    r.team_time_s = std::max(r.team_time_s, a.time_s);
    r.rebuilds += a.rebuilds;
    r.replans += a.replans;
    r.replan_ms_total += a.replan_ms;
    r.collisions += a.wall_collisions;
    r.ped_collisions += a.ped_collisions;
    r.robot_collisions += a.robot_collisions;
    r.ped_contacts += a.ped_contacts;
    r.robot_contacts += a.robot_contacts;
    r.agents.push_back(a);
  }
  r.robot_contacts /= 2;  // each pair's onset is in both agents' counts
  return r;
}

}  // namespace pecman::sim
