// Static structure repair (PECMAN Phase 3): Full, Eager, Lazy Eager, Swift.
#include <algorithm>
#include <cmath>

#include "central/planner/planner.hpp"

namespace pecman::planner {
namespace {

core::Box inflate(const core::Segment& s, double m) {
  return core::Box{Vec2(std::min(s.a.x(), s.b.x()) - m, std::min(s.a.y(), s.b.y()) - m),
                   Vec2(std::max(s.a.x(), s.b.x()) + m, std::max(s.a.y(), s.b.y()) + m)};
}

}  // namespace

void Planner::cutStatic(NodeId n, RepairReport& rep) {
  tree_.unlink(n);
  tree_.markSubtree(n, tree_.newSubtreeId());
  orphans_.push_back(n);
  ++rep.edges_cut;
}

void Planner::deleteNodeInWall(NodeId n, RepairReport& rep) {
  while (tree_.firstChild(n) != kNoNode) cutStatic(tree_.firstChild(n), rep);
  tree_.unlink(n);
  tree_.remove(n);
  ++rep.nodes_removed;
}

bool Planner::checkEdgeAgainst(NodeId n, std::uint32_t first_wall, RepairReport& rep) {
  // Returns false if n was deleted or its edge cut.
  if (n == goal_node_) return true;
  const Vec2 p = tree_.pos(n);
  if (!map_.segmentClear(p, p, params_.clearance, first_wall)) {
    deleteNodeInWall(n, rep);
    return false;
  }
  const NodeId par = tree_.parent(n);
  if (par == kNoNode) return true;
  ++rep.edges_checked;
  if (!map_.segmentClear(p, tree_.pos(par), params_.clearance, first_wall)) {
    cutStatic(n, rep);
    return false;
  }
  return true;
}

void Planner::scanAllPending(RepairReport& rep) {
  const auto size = static_cast<std::uint32_t>(map_.size());
  const double margin = params_.clearance + tree_.maxEdge() + 1e-9;
  for (std::uint32_t w = global_epoch_; w < size; ++w) {
    const core::Segment& wall = map_.wall(w);
    scratch_.clear();
    tree_.forBox(inflate(wall, margin), [&](NodeId n) { scratch_.push_back(n); });
    for (NodeId n : scratch_) {
      if (!tree_.alive(n) || n == goal_node_) continue;
      const Vec2 p = tree_.pos(n);
      if (core::pointSegmentDistance(p, wall) < params_.clearance) {
        deleteNodeInWall(n, rep);
        continue;
      }
      const NodeId par = tree_.parent(n);
      if (par == kNoNode || tree_.epoch(n) > w) continue;
      ++rep.edges_checked;
      if (core::segmentSegmentDistance(core::Segment{p, tree_.pos(par)}, wall) < params_.clearance) {
        cutStatic(n, rep);
      }
    }
  }
  global_epoch_ = size;
}

void Planner::scanNearPath(const Path& path, RepairReport& rep) {
  const auto size = static_cast<std::uint32_t>(map_.size());
  scratch_.clear();
  tree_.forNearPolyline(path.points, params_.swift_radius, [&](NodeId n) { scratch_.push_back(n); });
  for (NodeId n : scratch_) {
    if (!tree_.alive(n)) continue;
    const std::uint32_t checked = std::max(global_epoch_, tree_.epoch(n));
    if (checked >= size) continue;
    if (checkEdgeAgainst(n, checked, rep) && tree_.parent(n) != kNoNode) tree_.setEpoch(n, size);
  }
}

void Planner::reconnectOrphans(Vec2 robot, RepairReport& rep) {
  // Cheap local repair: every subtree cut off by the new walls tries its best
  // main-tree neighbour (one near query per cut). Subtrees that find none
  // stay disjoint; the robot's own subtree, if it is one of them, is joined
  // by the hot-node search (robot-centred, as SMART does) when the path is
  // extracted. Subtrees beyond the LSR are left for later.
  std::vector<NodeId> pending;
  pending.swap(orphans_);
  for (NodeId o : pending) {
    if (!tree_.alive(o) || tree_.parent(o) != kNoNode || tree_.treeId(o) <= 0) continue;
    if (core::dist(tree_.pos(o), robot) <= params_.lsr_static && attachToBestParent(o)) {
      ++rep.reconnections;
    } else {
      orphans_.push_back(o);
    }
  }
}

void Planner::forceRebuild(bool bite) {
  rebuild();
  ++counters_.forced_rebuilds;
  ++(bite ? counters_.rebuilds_static_bite : counters_.rebuilds_disconnected);
}

bool Planner::handleStaticBlock(Vec2 robot, const Path& blocked, RepairReport& rep) {
  ++counters_.static_repairs;
  switch (params_.strategy) {
    case Strategy::kFullRebuild:
      rebuild();
      rep.rebuild = true;
      return true;
    case Strategy::kEager:
    case Strategy::kLazyEager:
      scanAllPending(rep);
      break;
    case Strategy::kSwift:
      scanNearPath(blocked, rep);
      break;
  }
  reconnectOrphans(robot, rep);
  return true;
}

RepairReport Planner::onWalls(std::span<const core::Segment> walls, Vec2 robot) {
  core::Stopwatch sw(clock_);
  RepairReport rep;
  for (const core::Segment& s : walls) {
    if (!core::isFinite(s.a) || !core::isFinite(s.b)) continue;
    const auto clipped = core::clipToBox(s, map_.bounds());
    if (!clipped) continue;
    if (map_.addWall(*clipped)) ++rep.new_walls;
  }
  if (rep.new_walls == 0) return rep;
  // Static repair is structural: hazard zones of the last step do not take
  // part (onObstacles prunes for them right after).
  std::vector<Zone> saved_zones;
  saved_zones.swap(zones_);
  robot_ = robot;
  rebuild_futile_ = false;
  block_point_ = robot;

  Path probe;
  switch (params_.strategy) {
    case Strategy::kFullRebuild:
      rebuild();
      rep.rebuild = true;
      break;
    case Strategy::kEager:
      ++counters_.static_repairs;
      rep.path_blocked = extract(robot, probe) != Extract::kOk;  // also finds where
      scanAllPending(rep);
      reconnectOrphans(robot, rep);
      break;
    case Strategy::kLazyEager:
    case Strategy::kSwift: {
      const Extract e = extract(robot, probe);
      if (e == Extract::kStaticBlocked || e == Extract::kNoAttach) {
        rep.path_blocked = true;
        handleStaticBlock(robot, probe, rep);
      } else {
        rep.skipped = true;
        ++counters_.static_skipped;
      }
      break;
    }
  }

  // The path must now be valid. Lazily left invalid edges that the
  // strategy's repair could not reach force a full rebuild.
  Extract e = extract(robot, path_);
  bool joined = false;
  if (e == Extract::kNoAttach && hotNodeRepair(robot, block_point_, params_.lsr_static)) {
    ++rep.reconnections;
    joined = true;
    e = extract(robot, path_);
  }
  if (e == Extract::kNoAttach && fallbackSamples(robot) > 0) {
    joined = true;
    e = extract(robot, path_);
  }
  if (e == Extract::kStaticBlocked || e == Extract::kNoAttach) {
    forceRebuild(e == Extract::kStaticBlocked);
    rep.rebuild = true;
    e = extract(robot, path_);
    if (e != Extract::kOk && e != Extract::kDynamicBlocked) rebuild_futile_ = true;
  }
  if (e == Extract::kOk && joined) {
    improvePath();
    e = extract(robot, path_);
  }
  rep.path_found = (e == Extract::kOk);
  if (rep.path_found) rebuild_futile_ = false;
  if (!rep.path_found) path_ = Path{};
  zones_.swap(saved_zones);
  rep.micros = sw.elapsedMicros();
  if (!rep.skipped) counters_.replan_micros += rep.micros;
  return rep;
}

}  // namespace pecman::planner
