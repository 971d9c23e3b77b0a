#include "central/fleet/robot_planner.hpp"

#include <algorithm>

#include "central/mapping/wall_diff.hpp"

namespace pecman::fleet {
namespace {
// [m] a snapshot wall within this of a known one is already known (the
// ingest's fleet-level tolerance for an "auto" extraction tolerance).
constexpr double kResyncTolerance = 0.1;
}  // namespace

RobotPlanner::RobotPlanner(const FleetConfig& config, int robot, DeltaLog& log, std::uint64_t seed,
                           const core::Clock* clock)
    : config_(config),
      robot_(robot),
      cursor_(log.cursor(config.mode == MapMode::kIndependent ? robot : DeltaLog::kFleet)),
      rng_(seed),
      clock_(clock),
      pending_(config.bounds, config.wall_cell) {}

core::Result<void> RobotPlanner::setGoal(const core::Vec2& goal) {
  // Walls that arrived since the last cycle count for the check too.
  std::vector<core::Segment> walls;
  drainDeltas(walls);
  if (planner_ && !walls.empty()) {
    planner_->onWalls(walls, last_robot_.value_or(goal));
  } else {
    for (const auto& s : walls) (void)pending_.addWall(s);
  }
  const core::WallMap& known = knownWalls();
  if (auto e = planner::Planner::goalError(config_.planner, known, goal); !e) {
    return core::makeError(config_.robots[static_cast<std::size_t>(robot_)].name + ": goal (" +
                           std::to_string(goal.x()) + ", " + std::to_string(goal.y()) + ") rejected: " +
                           e.error().message);
  }
  core::WallMap start = known;  // copy: the new tree starts from what is known
  planner_ = std::make_unique<planner::Planner>(config_.planner, std::move(start), goal, rng_, clock_);
  goal_ = goal;
  path_.clear();
  return {};
}

DeltaLog::ReadReport RobotPlanner::drainDeltas(std::vector<core::Segment>& walls) {
  const std::size_t first = walls.size();
  auto add = [&](std::span<const core::Segment> w) { walls.insert(walls.end(), w.begin(), w.end()); };
  const DeltaLog::ReadReport rep =
      cursor_.read(add, [&](const WallDelta& d) { add(cursor_.wallsOf(d)); });
  if (rep.evicted) {
    // After an eviction the snapshot (and entries read again) repeat walls
    // this planner has: keep only what its map does not cover yet.
    std::vector<core::Segment> fresh(walls.begin() + static_cast<std::ptrdiff_t>(first), walls.end());
    walls.resize(first);
    add(mapping::diffWalls(knownWalls(), fresh, mapping::DiffParams::withTolerance(kResyncTolerance)));
  }
  return rep;
}

CycleReport RobotPlanner::cycle(const CycleInput& in) {
  core::Stopwatch sw(clock_);
  CycleReport rep;
  walls_scratch_.clear();
  const DeltaLog::ReadReport read = drainDeltas(walls_scratch_);
  rep.deltas = read.entries;
  rep.resynced = read.evicted;
  rep.walls = walls_scratch_.size();
  if (in.robot) last_robot_ = in.robot;
  const int rebuilds_before = planner_ ? planner_->counters().rebuilds : 0;
  if (!walls_scratch_.empty()) {
    if (planner_) {
      planner_->onWalls(walls_scratch_, last_robot_.value_or(*goal_));
    } else {
      for (const auto& s : walls_scratch_) (void)pending_.addWall(s);
    }
  }
  if (planner_ && in.robot) {
    planner_->onObstacles(in.obstacles, *in.robot, in.speed);
    rep.planned = true;
    const std::vector<core::Vec2>& p = planner_->currentPath().points;
    rep.path_changed = p != path_;
    if (rep.path_changed) path_ = p;
    rep.has_path = !path_.empty();
  }
  if (planner_) rep.rebuild = planner_->counters().rebuilds != rebuilds_before;
  rep.micros = sw.elapsedMicros();
  return rep;
}

bool RobotPlanner::atGoal(const core::Vec2& robot) const {
  return goal_ && core::dist(robot, *goal_) <= config_.goal_tolerance;
}

void RobotPlanner::treeEdges(std::size_t max_edges, std::vector<core::Segment>& out) const {
  out.clear();
  if (!planner_ || max_edges == 0) return;
  const planner::Tree& t = planner_->tree();
  const std::size_t live = std::max<std::size_t>(1, t.liveCount());
  const std::size_t stride = std::max<std::size_t>(1, (live + max_edges - 1) / max_edges);
  std::size_t k = 0;
  for (planner::NodeId n = 0; n < static_cast<planner::NodeId>(t.slotCount()); ++n) {
    if (!t.alive(n) || !t.inMain(n) || t.parent(n) == planner::kNoNode) continue;
    if (k++ % stride != 0) continue;
    out.push_back(core::Segment{t.pos(n), t.pos(t.parent(n))});
    if (out.size() >= max_edges) break;
  }
}

void buildObstacles(int self, bool self_is_king, std::span<const PeerView> peers,
                    std::span<const core::TrackedObstacle> tracked, const FleetConfig& config,
                    std::vector<planner::Obstacle>& out) {
  out.clear();
  const double r = config.robot_radius;
  for (std::size_t j = 0; j < peers.size(); ++j) {
    if (static_cast<int>(j) == self || self_is_king) continue;
    const PeerView& p = peers[j];
    if (!p.known) continue;
    if (p.alive) {
      out.push_back(planner::Obstacle{p.pos, p.vel, r});
    } else if (p.lost_for <= config.timeouts.lost_obstacle_s) {
      out.push_back(planner::Obstacle{p.pos, core::Vec2(0.0, 0.0), r});
    }
  }
  const double same = r + 0.3;
  for (const auto& o : tracked) {
    bool is_peer = false;
    for (std::size_t j = 0; j < peers.size() && !is_peer; ++j) {
      is_peer = static_cast<int>(j) != self && peers[j].alive && core::dist(peers[j].pos, o.pos) < same;
    }
    if (!is_peer) out.push_back(planner::Obstacle{o.pos, o.vel, o.radius});
  }
}

}  // namespace pecman::fleet
