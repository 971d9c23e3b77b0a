// Path improvement after a repair: each path node may take a cheaper parent.
//
// Costs are propagated lazily. The classic way (re-propagating the improved
// node's whole subtree after every improvement) measured 1.3 M node updates
// per call on University trees (35 improvements a call, each moving most of
// the tree below the path); here an improvement only marks its node dirty,
// the costs a decision reads are computed on demand from the nearest dirty
// ancestor, and each maximal dirty subtree is propagated once at the end.
// The values are the same sums in the same order as the eager way, so the
// decisions and the final tree are bit-identical to it.
#include <cmath>

#include "central/planner/planner.hpp"

namespace pecman::planner {

double Planner::lazyCost(NodeId n) {
  Lazy& lz = lazy_;
  if (!lz.any_dirty) return tree_.cost(n);
  // Walk up to a node whose cost is known for this generation: memoised,
  // dirty (set exactly when it improved) or a root. Below a dirty node the
  // stored costs are stale and are recomputed top-down (cost(parent) + len,
  // as propagateBelow does); a chain that meets no dirty node keeps its
  // stored costs.
  lz.chain.clear();
  NodeId m = n;
  double c;
  bool derived;
  while (true) {
    if (lz.memo_gen[m] == lz.gen) {
      c = lz.memo_cost[m];
      derived = lz.memo_derived[m] != 0;
      break;
    }
    if (lz.dirty[m] == lz.call) {
      c = tree_.cost(m);
      derived = true;
      break;
    }
    const NodeId p = tree_.parent(m);
    if (p == kNoNode) {
      c = tree_.cost(m);
      derived = false;
      break;
    }
    lz.chain.push_back(m);
    m = p;
  }
  for (auto it = lz.chain.rbegin(); it != lz.chain.rend(); ++it) {
    const NodeId x = *it;
    c = derived ? c + tree_.len(x) : tree_.cost(x);
    lz.memo_gen[x] = lz.gen;
    lz.memo_cost[x] = c;
    lz.memo_derived[x] = derived ? 1 : 0;
  }
  return c;
}

bool Planner::improveParent(NodeId v) {
  if (!tree_.alive(v) || !tree_.inMain(v) || v == goal_node_) return false;
  const Vec2 pv = tree_.pos(v);
  const NodeId cur = tree_.parent(v);
  NodeId best = kNoNode;
  double best_cost = lazyCost(v) - params_.rewireGain();
  tree_.forNear(pv, params_.step, [&](NodeId b, double d2) {
    if (b == cur || b == v || !tree_.inMain(b)) return;
    const double c = lazyCost(b) + std::sqrt(d2);
    if (c < best_cost && segmentClear(pv, tree_.pos(b))) {
      best_cost = c;
      best = b;
    }
  });
  if (best == kNoNode) return false;
  const double base = lazyCost(best);
  tree_.reparent(v, best);
  tree_.setCost(v, base + tree_.len(v));
  tree_.setEpoch(v, static_cast<std::uint32_t>(map_.size()));
  // v's subtree is stale from now on; every memoised cost may be too.
  lazy_.dirty[v] = lazy_.call;
  lazy_.any_dirty = true;
  lazy_.improved.push_back(v);
  if (++lazy_.gen == 0) {  // wrapped: forget every memo
    std::fill(lazy_.memo_gen.begin(), lazy_.memo_gen.end(), 0);
    lazy_.gen = 1;
  }
  return true;
}

void Planner::improvePath() {
  // After a repair the robot's path often runs through a subtree that was
  // just re-rooted: let each of its nodes, from the goal end towards the
  // robot, take a cheaper parent if one is free. Costs end exact.
  Lazy& lz = lazy_;
  const std::size_t slots = tree_.slotCount();
  if (lz.dirty.size() < slots) {
    lz.dirty.resize(slots, 0);
    lz.memo_gen.resize(slots, 0);
    lz.memo_cost.resize(slots, 0.0);
    lz.memo_derived.resize(slots, 0);
  }
  if (++lz.call == 0) {
    std::fill(lz.dirty.begin(), lz.dirty.end(), 0);
    lz.call = 1;
  }
  if (++lz.gen == 0) {
    std::fill(lz.memo_gen.begin(), lz.memo_gen.end(), 0);
    lz.gen = 1;
  }
  lz.any_dirty = false;
  lz.improved.clear();
  for (auto it = path_.nodes.rbegin(); it != path_.nodes.rend(); ++it) improveParent(*it);
  // Propagate each improved node that has no improved ancestor: that covers
  // every stale cost once (nested improved nodes are recomputed to the value
  // they were given).
  for (NodeId d : lz.improved) {
    NodeId a = tree_.parent(d);
    while (a != kNoNode && lz.dirty[a] != lz.call) a = tree_.parent(a);
    if (a == kNoNode) tree_.propagateBelow(d);
  }
  lz.any_dirty = false;
}

}  // namespace pecman::planner
