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
  if (stamp_.size() < tree_.slotCount()) stamp_.resize(tree_.slotCount(), 0);
  ++stamp_value_;
  const double r = params_.swift_radius;
  scratch_.clear();
  for (std::size_t i = 0; i + 1 < path.points.size(); ++i) {
    const core::Segment seg{path.points[i], path.points[i + 1]};
    tree_.forBox(inflate(seg, r), [&](NodeId n) {
      if (stamp_[n] == stamp_value_) return;
      if (core::pointSegmentDistance(tree_.pos(n), seg) > r) return;
      stamp_[n] = stamp_value_;
      scratch_.push_back(n);
    });
  }
  for (NodeId n : scratch_) {
    if (!tree_.alive(n)) continue;
    const std::uint32_t checked = std::max(global_epoch_, tree_.epoch(n));
    if (checked >= size) continue;
    if (checkEdgeAgainst(n, checked, rep) && tree_.parent(n) != kNoNode) tree_.setEpoch(n, size);
  }
}

void Planner::reconnectOrphans(Vec2 robot, RepairReport& rep) {
  std::vector<NodeId> pending;
  pending.swap(orphans_);
  const auto epoch = static_cast<std::uint32_t>(map_.size());
  for (NodeId o : pending) {
    if (!tree_.alive(o) || tree_.parent(o) != kNoNode || tree_.treeId(o) <= 0) continue;
    // Breadth-first over the subtree from its cut root (nearest the wall
    // first); hot-node pairs (a in subtree, b in main tree) within the LSR.
    scratch_.clear();
    scratch_.push_back(o);
    double best_u = 0.0, best_key = kInf;
    NodeId best_a = kNoNode, best_b = kNoNode;
    int found = 0;
    for (std::size_t i = 0; i < scratch_.size() && found < params_.hot_candidates; ++i) {
      const NodeId a = scratch_[i];
      for (NodeId c = tree_.firstChild(a); c != kNoNode; c = tree_.nextSibling(c)) {
        scratch_.push_back(c);
      }
      const Vec2 pa = tree_.pos(a);
      const double to_robot = core::dist(pa, robot);
      if (to_robot > params_.lsr_static) continue;
      cand_.clear();
      tree_.forNear(pa, params_.step, [&](NodeId b, double d2) {
        if (tree_.inMain(b)) {
          const double d = std::sqrt(d2);
          cand_.push_back({tree_.cost(b) + d, b, d});
        }
      });
      std::sort(cand_.begin(), cand_.end(),
                [](const Candidate& x, const Candidate& y) { return x.key < y.key; });
      for (const Candidate& c : cand_) {
        const double u = 1.0 / (to_robot + c.key + 1e-9);
        if (u <= best_u) break;
        if (!segmentClear(pa, tree_.pos(c.node))) continue;
        best_u = u;
        best_key = c.key;
        best_a = a;
        best_b = c.node;
        ++found;
        break;
      }
    }
    if (best_a == kNoNode) {
      orphans_.push_back(o);  // try again after the next repair
      continue;
    }
    tree_.rerootAndLink(best_a, best_b);
    tree_.setCost(best_a, best_key);
    tree_.setTreeId(best_a, kMainTree);
    tree_.setEpoch(best_a, epoch);
    tree_.propagateBelow(best_a);
    ++rep.reconnections;
    rewireCascade(best_a);
  }
}

void Planner::forceRebuild() {
  rebuild();
  ++counters_.forced_rebuilds;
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
  robot_ = robot;
  rebuild_futile_ = false;

  Path probe;
  switch (params_.strategy) {
    case Strategy::kFullRebuild:
      rebuild();
      rep.rebuild = true;
      break;
    case Strategy::kEager:
      ++counters_.static_repairs;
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
  if (e == Extract::kNoAttach && hotNodeRepair(robot, params_.lsr_static)) {
    ++rep.reconnections;
    e = extract(robot, path_);
  }
  if (e == Extract::kStaticBlocked || e == Extract::kNoAttach) {
    forceRebuild();
    rep.rebuild = true;
    e = extract(robot, path_);
    if (e != Extract::kOk && e != Extract::kDynamicBlocked) rebuild_futile_ = true;
  }
  rep.path_found = (e == Extract::kOk);
  if (!rep.path_found) path_ = Path{};
  rep.micros = sw.elapsedMicros();
  if (!rep.skipped) counters_.replan_micros += rep.micros;
  return rep;
}

}  // namespace pecman::planner
