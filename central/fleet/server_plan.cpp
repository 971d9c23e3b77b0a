// Planner threads and the coordinator thread.
#include <cmath>

#include "central/coord/coordinator.hpp"
#include "central/fleet/server_internal.hpp"
#include "shared/msg/convert_fleet.hpp"
#include "shared/msg/convert_nav.hpp"
#include "shared/msg/markers.hpp"

namespace pecman::fleet {
namespace {

using SteadyTp = std::chrono::steady_clock::time_point;

std::chrono::steady_clock::duration periodOf(double hz) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(1.0 / hz));
}

/// Next slot after `next`; a missed slot is counted and skipped (no bursts).
SteadyTp nextSlot(SteadyTp next, std::chrono::steady_clock::duration period, CycleStats* stats) {
  next += period;
  const SteadyTp now = std::chrono::steady_clock::now();
  if (now > next) {
    const auto missed = static_cast<std::uint64_t>((now - next) / period) + 1;
    if (stats) stats->addDropped(missed);
    next += period * static_cast<std::int64_t>(missed);
  }
  return next;
}

}  // namespace

void FleetServer::runPlanner(const ThreadSpec& spec, std::size_t worker) {
  std::vector<Planning> robots(spec.robots.size());
  for (std::size_t k = 0; k < spec.robots.size(); ++k) {
    const int i = spec.robots[k];
    robots[k].robot = i;
    core::ProgressParams pp;
    pp.window_s = config_.timeouts.stuck_s;
    robots[k].progress = core::ProgressWatch(pp);
    core::Rng seeder(config_.seed);
    robots[k].planner = std::make_unique<RobotPlanner>(config_, i, log_, seeder.split(static_cast<std::uint64_t>(i)).next(),
                                                       &core::steadyClock());
  }
  CycleStats& stats = plan_stats_[worker];
  const auto period = periodOf(config_.rates.control_hz);
  auto next = std::chrono::steady_clock::now();
  while (!stop_.load()) {
    const auto begin = std::chrono::steady_clock::now();
    for (Planning& p : robots) {
      if (stop_.load()) break;
      planRobot(p, now());
    }
    stats.add(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - begin).count());
    next = nextSlot(next, period, &stats);
    if (!waitUntil(next)) break;
  }
  // Exit totals per robot (read by the full-system demo, docs/DEMO.md).
  for (const Planning& p : robots) {
    const planner::Planner* pl = p.planner->planner();
    if (!pl) continue;
    const planner::Counters& c = pl->counters();
    log::info(config_.robots[static_cast<std::size_t>(p.robot)].name + ": planner totals: rebuilds " +
              std::to_string(c.rebuilds) + " (forced " + std::to_string(c.forced_rebuilds) + "), replans " +
              std::to_string(c.replans) + ", static repairs " + std::to_string(c.static_repairs));
  }
}

void FleetServer::saveGoals(std::size_t robot, const core::Vec2& accepted) {
  if (!goal_file_) return;
  std::vector<std::optional<core::Vec2>> goals(state_.size());
  for (std::size_t j = 0; j < goals.size(); ++j) {
    // Another robot's accepted goal; before its planner took one (start-up),
    // its request.
    const RobotSnapshot o = state_.snapshot(j);
    goals[j] = j == robot ? accepted : o.planned_goal ? o.planned_goal : o.goal;
  }
  if (auto s = goal_file_->save(goals, config_); !s) log::warn(s.error().message + " (goal state not saved)");
}

void FleetServer::planRobot(Planning& p, double t) {
  const auto i = static_cast<std::size_t>(p.robot);
  const std::string& name = config_.robots[i].name;
  const RobotSnapshot self = state_.snapshot(i);
  // Goal requests (config at start, /<robot>/goal_pose later).
  if (self.goal_version != p.goal_version && self.goal) {
    p.goal_version = self.goal_version;
    if (auto e = p.planner->setGoal(*self.goal); !e) {
      counters_.goal_errors.fetch_add(1, std::memory_order_relaxed);
      log::error(e.error().message + (p.planner->goal() ? "; keeping the previous goal" : "; no goal"));
    } else {
      log::info(name + ": planning to (" + std::to_string(self.goal->x()) + ", " + std::to_string(self.goal->y()) +
                "), tree " + std::to_string(p.planner->planner()->tree().liveCount()) + " nodes");
      saveGoals(i, *self.goal);
    }
  }
  const Liveness live = livenessAt(self.pose_time, t, config_.timeouts.pose_lost_s);
  if (live != p.liveness) {
    if (live == Liveness::kLost) {
      log::warn(name + ": lost (no pose for " + std::to_string(config_.timeouts.pose_lost_s) +
                " s); plan not published, an obstacle at its last pose for " +
                std::to_string(config_.timeouts.lost_obstacle_s) + " s");
    } else if (p.liveness == Liveness::kLost) {
      log::info(name + ": poses again; resuming");
    }
    p.liveness = live;
  }
  // Peers as dynamic obstacles.
  const std::size_t n = config_.robots.size();
  p.peers.assign(n, PeerView{});
  for (std::size_t j = 0; j < n; ++j) {
    if (j == i) continue;
    const RobotSnapshot o = state_.poseSnapshot(j);
    PeerView& v = p.peers[j];
    v.known = o.pose_time.has_value();
    if (!v.known) continue;
    v.alive = livenessAt(o.pose_time, t, config_.timeouts.pose_lost_s) == Liveness::kAlive;
    v.lost_for = v.alive ? 0.0 : t - *o.pose_time - config_.timeouts.pose_lost_s;
    v.pos = o.pose.position();
    v.vel = o.vel;
  }
  const bool king = self.coord_valid && self.coord.mode == core::CoordMode::kKing;
  buildObstacles(p.robot, king, p.peers, self.obstacles, config_, p.obstacles);
  CycleInput in;
  if (live == Liveness::kAlive) in.robot = self.pose.position();
  in.speed = self.vel.norm();
  in.obstacles = p.obstacles;
  const CycleReport rep = p.planner->cycle(in);
  if (rep.resynced) {
    counters_.delta_resyncs.fetch_add(1, std::memory_order_relaxed);
    log::warn(name + ": fell behind the map-delta log (evicted); caught up from a snapshot, " +
              std::to_string(rep.walls) + " walls new to its planner");
  }
  if (!rep.planned) return;
  const bool at_goal = p.planner->atGoal(self.pose.position());
  watchProgress(p, self, at_goal, t);
  state_.setPath(i, p.planner->path(), at_goal, p.planner->goal());
  publishPlan(p, rep.path_changed, t);
  if (config_.rates.markers_hz > 0.0 && t - p.last_markers >= 1.0 / config_.rates.markers_hz) {
    p.last_markers = t;
    publishTree(p);
  }
}

namespace {

std::string xy(core::Vec2 p) {
  char b[64];
  std::snprintf(b, sizeof b, "(%.2f, %.2f)", p.x(), p.y());
  return b;
}

}  // namespace

void FleetServer::watchProgress(Planning& p, const RobotSnapshot& self, bool at_goal, double t) {
  const std::string& name = config_.robots[static_cast<std::size_t>(p.robot)].name;
  const auto goal = p.planner->goal();
  const bool watching = goal && !at_goal && p.liveness == Liveness::kAlive;
  const auto e = watching ? p.progress.update(t, self.pose.position(), *goal) : p.progress.idle(t);
  if (e == core::ProgressWatch::Event::kStuck) {
    counters_.stuck_episodes.fetch_add(1, std::memory_order_relaxed);
    const std::size_t poses = p.planner->path().size();
    log::warn(name + ": stuck: no progress towards its goal " + xy(*goal) + " for " +
              std::to_string(static_cast<int>(p.progress.sinceProgress(t))) + " s, at " + xy(self.pose.position()) +
              "; " + (poses == 0 ? std::string("no path") : "a plan of " + std::to_string(poses) + " poses") +
              "; coordination " + (self.coord_valid ? core::toString(self.coord.mode) : "none"));
  } else if (e == core::ProgressWatch::Event::kEnded) {
    log::info(name + ": no longer stuck after " + std::to_string(static_cast<int>(p.progress.lastEpisode())) + " s (" +
              (!watching ? (at_goal ? "at its goal" : "no goal or no pose") : "moving towards its goal") + ")");
  }
}

void FleetServer::publishPlan(Planning& p, bool changed, double t) {
  const auto i = static_cast<std::size_t>(p.robot);
  if (!changed && t - p.last_publish < config_.rates.plan_republish_s) return;
  auto stamp = msg::rosTimeFromNanos(stampNanos());
  if (!stamp) return;
  // In the robot's own SLAM frame; an empty path means "no path: stop".
  frames_[i].toRobot(p.planner->path(), p.robot_frame_path);
  auto s = msg::toPathMsg(p.robot_frame_path, msg::Header{*stamp, io_[i]->frame});
  if (!s) {
    log::error(io_[i]->name + ": plan not publishable: " + s.error().message);
    return;
  }
  auto w = io_[i]->plan->write(*s);
  if (!w) {
    log::error(io_[i]->name + "/plan: " + w.error().message);
    return;
  }
  p.last_publish = t;
  counters_.plans_published.fetch_add(1, std::memory_order_relaxed);
}

void FleetServer::publishTree(Planning& p) {
  auto stamp = msg::rosTimeFromNanos(stampNanos());
  if (!stamp) return;
  p.planner->treeEdges(1500, p.edges);
  const msg::Header h{*stamp, config_.planning_frame};
  const std::int32_t id = p.robot + 1;
  msg::MarkerArrayBuilder b(h);
  const msg::Color c = msg::robotColor(id);
  const std::string ns = config_.robots[static_cast<std::size_t>(p.robot)].name;
  b.lines(msg::MarkerStyle{ns + "/tree", 0, msg::Color{c.r, c.g, c.b, 0.35f}, 0.02, 0.0}, p.edges);
  if (p.planner->path().size() >= 2) {
    b.lineStrip(msg::MarkerStyle{ns + "/path", 0, c, 0.08, 0.05}, p.planner->path());
  }
  auto s = b.build();
  if (s) (void)markers_->write(*s);
}

struct CoordLoop {
  std::optional<coord::Coordinator> coordinator;
  DeltaLog::Cursor cursor;
  core::WallMap walls;
  std::vector<coord::AgentState> agents;
  std::vector<std::vector<core::Vec2>> paths;
  std::vector<std::size_t> index;  // agent -> robot
  std::vector<core::CoordCommand> out;
  double last_markers = -1e9;
  std::size_t markers_walls = static_cast<std::size_t>(-1);
};

void FleetServer::runCoord() {
  CoordLoop loop{std::nullopt, log_.cursor(), core::WallMap(config_.bounds, config_.wall_cell), {}, {}, {}, {}};
  if (config_.coord_enabled) {
    auto c = coord::Coordinator::create(config_.coord);
    if (!c) {
      log::error("coord: " + c.error().message + "; coordination off");
    } else {
      loop.coordinator.emplace(std::move(*c));
    }
  }
  const auto period = periodOf(config_.rates.control_hz);
  auto next = std::chrono::steady_clock::now();
  while (!stop_.load()) {
    coordStep(loop, now());
    next = nextSlot(next, period, nullptr);
    if (!waitUntil(next)) break;
  }
}

void FleetServer::coordWalls(CoordLoop& loop) {
  // Walls new to the fleet. After an eviction the coordinator's map starts
  // again from the snapshot: it only feeds the King rules and the markers.
  std::vector<core::Segment> fresh;
  auto add = [&](std::span<const core::Segment> w) { fresh.insert(fresh.end(), w.begin(), w.end()); };
  const DeltaLog::ReadReport rep = loop.cursor.read(add, [&](const WallDelta& d) { add(loop.cursor.wallsOf(d)); });
  if (rep.evicted) {
    counters_.delta_resyncs.fetch_add(1, std::memory_order_relaxed);
    log::warn("coord: fell behind the map-delta log; wall map rebuilt from a snapshot of " +
              std::to_string(fresh.size()) + " walls");
    loop.walls = core::WallMap(config_.bounds, config_.wall_cell);
  }
  for (const auto& s : fresh) (void)loop.walls.addWall(s);
}

void FleetServer::coordStep(CoordLoop& loop, double t) {
  coordWalls(loop);
  const std::size_t n = config_.robots.size();
  loop.agents.clear();
  loop.index.clear();
  loop.paths.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    RobotSnapshot s = state_.snapshot(i);
    if (livenessAt(s.pose_time, t, config_.timeouts.pose_lost_s) != Liveness::kAlive) continue;
    loop.paths[i] = std::move(s.path);
    coord::AgentState a;
    a.id = static_cast<int>(i);
    a.pos = s.pose.position();
    a.vel = s.vel;
    a.goal = s.planned_goal.value_or(a.pos);
    a.radius = config_.robot_radius;
    a.max_speed = config_.robot_max_speed;
    a.active = s.planned_goal.has_value() && !s.at_goal;
    a.dist_to_goal = std::nan("");
    a.path = loop.paths[i];
    a.criticality = config_.robots[i].criticality;
    loop.agents.push_back(a);
    loop.index.push_back(i);
  }
  loop.out.assign(loop.agents.size(), core::CoordCommand{});
  int king = -1;
  if (loop.coordinator && !loop.agents.empty()) {
    coord::Input in;
    in.t = t;
    in.dt = 1.0 / config_.rates.control_hz;
    in.agents = loop.agents;
    in.walls = &loop.walls;
    auto r = loop.coordinator->step(in, loop.out);
    if (!r) {
      log::error("coord: " + r.error().message);
      loop.out.assign(loop.agents.size(), core::CoordCommand{});
    } else if (r->king >= 0) {
      king = static_cast<int>(loop.index[static_cast<std::size_t>(r->king)]);
    }
  }
  auto stamp = msg::rosTimeFromNanos(stampNanos());
  for (std::size_t k = 0; k < loop.agents.size(); ++k) {
    const std::size_t i = loop.index[k];
    core::CoordCommand cmd = loop.out[k];
    cmd.king = king;
    state_.setCoord(i, cmd);
    if (!stamp) continue;
    msg::RobotCommand rc{config_.robots[i].name, cmd};
    rc.command.target = frames_[i].toRobot(cmd.target);
    auto s = msg::toCoordCommandMsg(rc, msg::Header{*stamp, io_[i]->frame});
    if (s && io_[i]->coord->write(*s)) counters_.coord_published.fetch_add(1, std::memory_order_relaxed);
  }
  if (!stamp || config_.rates.markers_hz <= 0.0 || t - loop.last_markers < 1.0 / config_.rates.markers_hz) return;
  loop.last_markers = t;
  const msg::Header h{*stamp, config_.planning_frame};
  msg::MarkerArrayBuilder b(h);
  b.lines(msg::MarkerStyle{"walls", 0, msg::Color{0.5f, 0.5f, 0.5f, 1.0f}, 0.05, 0.0}, loop.walls.walls());
  std::vector<core::Vec2> kings;
  if (king >= 0) kings.push_back(state_.poseSnapshot(static_cast<std::size_t>(king)).pose.position());
  b.spheres(msg::MarkerStyle{"king", 0, msg::Color{1.0f, 0.84f, 0.0f, 1.0f}, 0.6, 0.3}, kings);
  auto s = b.build();
  if (s) (void)markers_->write(*s);
}

}  // namespace pecman::fleet
