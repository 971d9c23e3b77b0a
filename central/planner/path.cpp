// Path extraction and validity checks.
#include <algorithm>
#include <cmath>

#include "central/planner/planner.hpp"

namespace pecman::planner {

bool Planner::edgeStaticClear(NodeId child) {
  const auto size = static_cast<std::uint32_t>(map_.size());
  const std::uint32_t checked = std::max(global_epoch_, tree_.epoch(child));
  if (checked >= size) return true;
  const NodeId p = tree_.parent(child);
  if (!map_.segmentClear(tree_.pos(child), tree_.pos(p), params_.clearance, checked)) return false;
  tree_.setEpoch(child, size);
  return true;
}

bool Planner::segmentZonesClear(const Vec2& a, const Vec2& b) const {
  for (const Zone& z : zones_) {
    if (z.hits(a, b)) return false;
  }
  return true;
}

bool Planner::segmentClear(const Vec2& a, const Vec2& b) const {
  return map_.segmentClear(a, b, params_.clearance) && segmentZonesClear(a, b);
}

double Planner::robotClearance(const Vec2& robot) const {
  // A robot that ended up closer to a wall than its clearance (pushed, or a
  // wall seen late) may still leave: attach segments use what it has.
  const double d = map_.nearestWallDistance(robot, params_.clearance);
  return d >= params_.clearance ? params_.clearance : std::max(0.0, d - 1e-3);
}

bool Planner::attachClear(const Vec2& robot, const Vec2& n) const {
  return map_.segmentClear(robot, n, robotClearance(robot)) && segmentZonesClear(robot, n);
}

Planner::Extract Planner::extract(Vec2 robot, Path& out, NodeId* blocked_child,
                                  AttachSearch search) {
  out = Path{};
  const double rc = robotClearance(robot);
  bool any_candidate = false;
  // Rings of growing radius. With kAll, reaching the next ring means no
  // candidate in the inner disc could be attached to, so only the new ring
  // is gathered.
  const bool all = search == AttachSearch::kAll;
  double inner2 = -1.0;
  for (double radius = params_.attachRadius(); radius <= 4.0 * params_.attachRadius() + 1e-9;
       radius *= 2.0) {
    cand_.clear();
    tree_.forNear(robot, radius, [&](NodeId q, double d2) {
      if (d2 <= inner2 || !tree_.inMain(q)) return;
      const double d = std::sqrt(d2);
      cand_.push_back({d + tree_.cost(q), q, d});
    });
    if (all) inner2 = radius * radius;
    if (cand_.empty()) continue;
    // Best first from a heap (usually the first one works). Every candidate
    // is tried until one can be attached to: the cheapest ones may all lie
    // behind a wall (a dense tree in the room beyond the wall the robot
    // stands next to), and the robot must not stop while a free attach
    // exists. If the 64 cheapest cannot be attached to, the rest are
    // filtered in one pass (no heap work for the many that fail) and the
    // ones left go on best first (kCheapest stops there). Walks are bounded:
    // at most 8 attachable candidates whose route is blocked by a hazard
    // zone are walked per ring.
    auto worse = [](const Candidate& x, const Candidate& y) {
      return x.key > y.key || (x.key == y.key && x.node > y.node);
    };
    auto attachable = [&](NodeId n) {
      const Vec2 q = tree_.pos(n);
      return map_.segmentClear(robot, q, rc) && segmentZonesClear(robot, q);
    };
    std::make_heap(cand_.begin(), cand_.end(), worse);
    int tries = 0;
    for (std::size_t examined = 0; !cand_.empty(); ++examined) {
      if (examined == 64 && !any_candidate) {
        if (!all) break;
        std::erase_if(cand_, [&](const Candidate& c) { return !attachable(c.node); });
        std::make_heap(cand_.begin(), cand_.end(), worse);
        if (cand_.empty()) break;
      }
      std::pop_heap(cand_.begin(), cand_.end(), worse);
      const Candidate c = cand_.back();
      cand_.pop_back();
      if (!attachable(c.node)) continue;
      any_candidate = true;
      // Walk to the goal, verifying each edge statically (lazy epochs) and,
      // inside the LRZ, against the hazard zones.
      Path p;
      p.points.push_back(robot);
      p.cost = c.key;
      NodeId n = c.node;
      bool dyn_ok = true;
      NodeId static_block = kNoNode;
      while (true) {
        p.nodes.push_back(n);
        p.points.push_back(tree_.pos(n));
        const NodeId par = tree_.parent(n);
        if (par == kNoNode) break;
        if (static_block == kNoNode && !edgeStaticClear(n)) {
          static_block = n;
          block_point_ = tree_.pos(n);
        }
        if (dyn_ok && !zones_.empty()) {
          const core::Segment e{tree_.pos(n), tree_.pos(par)};
          if (core::pointSegmentDistance(robot, e) <= lrz_ &&
              !segmentZonesClear(e.a, e.b)) {
            dyn_ok = false;
            block_point_ = tree_.pos(n);
          }
        }
        n = par;
      }
      if (n != goal_node_) continue;  // defensive: a main-tree chain always ends at the goal
      if (static_block != kNoNode) {
        if (blocked_child) *blocked_child = static_block;
        out = std::move(p);
        return Extract::kStaticBlocked;
      }
      if (dyn_ok) {
        out = std::move(p);
        return Extract::kOk;
      }
      if (++tries >= 8) break;
    }
    if (any_candidate) return Extract::kDynamicBlocked;
  }
  return any_candidate ? Extract::kDynamicBlocked : Extract::kNoAttach;
}

}  // namespace pecman::planner
