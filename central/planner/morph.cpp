// SMART dynamic-obstacle morphing: LRZ/OHZ/CPR, lazy path check, pruning,
// hot-node reconnection, rewiring cascade, random-sample fallback, restore.
#include <algorithm>
#include <cmath>

#include "central/planner/planner.hpp"

namespace pecman::planner {

void Planner::computeZones(std::span<const Obstacle> obstacles, Vec2 robot, double robot_speed) {
  zones_.clear();
  lrz_ = std::max(params_.min_lrz, params_.t_rh * std::max(0.0, robot_speed));
  for (const Obstacle& o : obstacles) {
    if (!core::isFinite(o.pos) || !core::isFinite(o.vel) || !std::isfinite(o.radius)) continue;
    const double body = std::max(0.0, o.radius) + params_.clearance;
    const double ohz = params_.t_oh * o.vel.norm() + body;
    const double d = core::dist(robot, o.pos);
    if (d > lrz_ + ohz) continue;  // not in the critical pruning region
    Zone z{core::Segment{o.pos, o.pos}, ohz};
    if (d < ohz) {
      // The robot is inside the OHZ disc. SMART then keeps only the obstacle
      // body; we keep the body swept along the obstacle's velocity over t_oh
      // (a capsule), so the robot is not steered into the obstacle's way.
      z = Zone{core::Segment{o.pos, o.pos + params_.t_oh * o.vel}, body};
      // Inside that too: let it move away.
      if (z.contains(robot)) z.r = std::max(0.0, std::sqrt(core::pointSegmentDistance2(robot, z.axis)) - 1e-3);
    }
    zones_.push_back(z);
  }
}

bool Planner::attachToBestParent(NodeId n) {
  const Vec2 p = tree_.pos(n);
  NodeId best = kNoNode;
  double best_key = kInf;
  cand_.clear();
  tree_.forNear(p, params_.step, [&](NodeId b, double d2) {
    if (tree_.inMain(b)) {
      const double d = std::sqrt(d2);
      cand_.push_back({tree_.cost(b) + d, b, d});
    }
  });
  std::sort(cand_.begin(), cand_.end(),
            [](const Candidate& x, const Candidate& y) { return x.key < y.key; });
  for (const Candidate& c : cand_) {
    if (segmentClear(p, tree_.pos(c.node))) {
      best = c.node;
      best_key = c.key;
      break;
    }
  }
  if (best == kNoNode) return false;
  tree_.link(n, best);
  tree_.setCost(n, best_key);
  tree_.setTreeId(n, kMainTree);
  tree_.setEpoch(n, static_cast<std::uint32_t>(map_.size()));
  tree_.propagateBelow(n);
  return true;
}

int Planner::restoreDynamic() {
  int restored = 0;
  std::vector<NodeId> seeds;
  const auto epoch = static_cast<std::uint32_t>(map_.size());
  std::size_t keep = 0;
  for (NodeId n : dyn_pruned_) {
    if (!tree_.alive(n) || tree_.treeId(n) != kPrunedTree) continue;
    const Vec2 p = tree_.pos(n);
    if (!segmentZonesClear(p, p)) {
      dyn_pruned_[keep++] = n;
      continue;
    }
    if (!map_.pointClear(p, params_.clearance)) {  // a wall was found where it stood
      tree_.remove(n);
      continue;
    }
    tree_.setTreeId(n, tree_.newSubtreeId());
    const NodeId op = tree_.oldParent(n);
    if (op != kNoNode && tree_.alive(op) && tree_.inMain(op) && segmentClear(p, tree_.pos(op))) {
      tree_.link(n, op);
      tree_.setCost(n, tree_.cost(op) + tree_.len(n));
      tree_.setTreeId(n, kMainTree);
      tree_.setEpoch(n, epoch);
      ++restored;
      seeds.push_back(n);
    } else if (attachToBestParent(n)) {
      ++restored;
      seeds.push_back(n);
    } else {
      dyn_roots_.push_back(n);  // retry as a cut root
    }
  }
  dyn_pruned_.resize(keep);

  keep = 0;
  for (NodeId c : dyn_roots_) {
    if (!tree_.alive(c) || tree_.parent(c) != kNoNode || tree_.treeId(c) <= 0) continue;
    const Vec2 pc = tree_.pos(c);
    const NodeId op = tree_.oldParent(c);
    const bool op_alive = op != kNoNode && tree_.alive(op);
    if (op_alive && tree_.inMain(op) && segmentClear(pc, tree_.pos(op))) {
      tree_.link(c, op);
      tree_.setCost(c, tree_.cost(op) + tree_.len(c));
      tree_.setTreeId(c, kMainTree);
      tree_.setEpoch(c, epoch);
      tree_.propagateBelow(c);
      ++restored;
      seeds.push_back(c);
      continue;
    }
    // Wait while an obstacle still blocks the old edge or sits on the old parent.
    if (op_alive && (tree_.treeId(op) == kPrunedTree || !segmentZonesClear(pc, tree_.pos(op)))) {
      dyn_roots_[keep++] = c;
      continue;
    }
    // The old edge is gone for good (parent deleted, in another subtree, or
    // a wall in between): any main-tree neighbour, else a static orphan.
    if (attachToBestParent(c)) {
      ++restored;
      seeds.push_back(c);
    } else {
      orphans_.push_back(c);
    }
  }
  dyn_roots_.resize(keep);
  pushImprovements(seeds);
  return restored;
}

void Planner::cutDynamic(NodeId n) {
  tree_.setOldParent(n, tree_.parent(n));
  tree_.unlink(n);
  tree_.markSubtree(n, tree_.newSubtreeId());
  dyn_roots_.push_back(n);
}

void Planner::pruneZones(MorphReport& rep) {
  for (const Zone& z : zones_) {
    scratch_.clear();
    tree_.forBox(z.box(tree_.maxEdge()), [&](NodeId n) { scratch_.push_back(n); });
    for (NodeId n : scratch_) {
      if (tree_.treeId(n) == kPrunedTree || n == goal_node_) continue;
      const Vec2 p = tree_.pos(n);
      if (z.contains(p)) {
        while (tree_.firstChild(n) != kNoNode) {
          const NodeId c = tree_.firstChild(n);
          cutDynamic(c);
          ++rep.edges_cut;
        }
        if (tree_.parent(n) != kNoNode) {
          tree_.setOldParent(n, tree_.parent(n));
          tree_.unlink(n);
        }
        tree_.setTreeId(n, kPrunedTree);
        tree_.setCost(n, kInf);
        dyn_pruned_.push_back(n);
        ++rep.nodes_pruned;
        continue;
      }
      const NodeId par = tree_.parent(n);
      if (par == kNoNode) continue;
      if (z.hits(p, tree_.pos(par))) {
        cutDynamic(n);
        ++rep.edges_cut;
      }
    }
  }
}

void Planner::rewireCascade(NodeId root) {
  std::vector<NodeId> order;
  order.push_back(root);
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (NodeId c = tree_.firstChild(order[i]); c != kNoNode; c = tree_.nextSibling(c)) {
      order.push_back(c);
    }
  }
  const auto epoch = static_cast<std::uint32_t>(map_.size());
  for (NodeId v : order) {
    if (!tree_.inMain(v) || v == goal_node_) continue;
    const Vec2 pv = tree_.pos(v);
    const NodeId cur = tree_.parent(v);
    NodeId best = kNoNode;
    double best_cost = tree_.cost(v) - 1e-9;
    tree_.forNear(pv, params_.step, [&](NodeId b, double d2) {
      if (b == cur || b == v || !tree_.inMain(b)) return;
      const double c = tree_.cost(b) + std::sqrt(d2);
      if (c < best_cost && segmentClear(pv, tree_.pos(b))) {
        best_cost = c;
        best = b;
      }
    });
    if (best == kNoNode) continue;
    tree_.reparent(v, best);
    tree_.setCost(v, tree_.cost(best) + tree_.len(v));
    tree_.setEpoch(v, epoch);
    tree_.propagateBelow(v);
  }
}

void Planner::pushImprovements(std::vector<NodeId>& seeds) {
  // Restored nodes make routes cheap again: push the improvement outwards
  // (a neighbour v gets u as parent if that lowers its cost), like the
  // rewiring cascade but driven from the improved nodes. Bounded work.
  const auto epoch = static_cast<std::uint32_t>(map_.size());
  std::size_t budget = 20000;
  for (std::size_t i = 0; i < seeds.size() && budget > 0; ++i, --budget) {
    const NodeId u = seeds[i];
    if (!tree_.alive(u) || !tree_.inMain(u)) continue;
    const Vec2 pu = tree_.pos(u);
    scratch_.clear();
    tree_.forNear(pu, params_.step, [&](NodeId v, double) {
      if (v != u && tree_.inMain(v) && v != tree_.parent(u)) scratch_.push_back(v);
    });
    for (NodeId v : scratch_) {
      const double c = tree_.cost(u) + core::dist(pu, tree_.pos(v));
      if (c >= tree_.cost(v) - 1e-9 || !segmentClear(pu, tree_.pos(v))) continue;
      tree_.reparent(v, u);
      tree_.setCost(v, tree_.cost(u) + tree_.len(v));
      tree_.setEpoch(v, epoch);
      tree_.propagateBelow(v);
      seeds.push_back(v);
    }
  }
}

bool Planner::hotNodeRepair(Vec2 robot, double max_radius) {
  // Subtrees the robot can reach directly.
  const double rc = robotClearance(robot);
  std::vector<std::int32_t> ids;
  tree_.forNear(robot, 2.0 * params_.attachRadius(), [&](NodeId n, double) {
    const std::int32_t id = tree_.treeId(n);
    if (id <= 0 || std::find(ids.begin(), ids.end(), id) != ids.end()) return;
    const Vec2 p = tree_.pos(n);
    if (map_.segmentClear(robot, p, rc) && segmentZonesClear(robot, p)) ids.push_back(id);
  });
  if (ids.empty()) return false;
  const auto epoch = static_cast<std::uint32_t>(map_.size());
  for (double r = 2.0 * params_.step;; r *= 2.0) {
    r = std::min(r, max_radius);
    scratch_.clear();
    tree_.forNear(robot, r, [&](NodeId n, double) {
      if (std::find(ids.begin(), ids.end(), tree_.treeId(n)) != ids.end()) scratch_.push_back(n);
    });
    double best_u = 0.0, best_key = kInf;
    NodeId best_a = kNoNode, best_b = kNoNode;
    for (NodeId a : scratch_) {
      const Vec2 pa = tree_.pos(a);
      const double to_robot = core::dist(pa, robot);
      tree_.forNear(pa, params_.step, [&](NodeId b, double d2) {
        if (!tree_.inMain(b)) return;
        const double key = tree_.cost(b) + std::sqrt(d2);
        const double u = 1.0 / (to_robot + key + 1e-9);  // SMART utility
        if (u > best_u && segmentClear(pa, tree_.pos(b))) {
          best_u = u;
          best_key = key;
          best_a = a;
          best_b = b;
        }
      });
    }
    if (best_a != kNoNode) {
      tree_.rerootAndLink(best_a, best_b);
      tree_.setCost(best_a, best_key);
      tree_.setTreeId(best_a, kMainTree);
      tree_.setEpoch(best_a, epoch);
      tree_.propagateBelow(best_a);
      rewireCascade(best_a);
      return true;
    }
    if (r >= max_radius) return false;
  }
}

int Planner::fallbackSamples(Vec2 robot) {
  // Cap growth so a long run cannot grow the tree without bound.
  const std::size_t cap = 2 * static_cast<std::size_t>(params_.iterations) + 1000;
  int added = 0;
  const double r0 = params_.step;
  const double r1 = std::max(r0, params_.lsr_dynamic);
  const core::Box& b = map_.bounds();
  const auto epoch = static_cast<std::uint32_t>(map_.size());
  Path probe;
  for (int k = 0; k < params_.fallback_samples && tree_.liveCount() < cap; ++k) {
    const double r = r0 + (r1 - r0) * k / std::max(1, params_.fallback_samples);
    const double rho = r * std::sqrt(rng_->uniform());
    const double phi = rng_->uniform(0.0, 2.0 * M_PI);
    Vec2 s = robot + rho * Vec2(std::cos(phi), std::sin(phi));
    s.x() = std::clamp(s.x(), b.min.x(), b.max.x());
    s.y() = std::clamp(s.y(), b.min.y(), b.max.y());
    const NodeId n = insertSample(s, true);
    if (n == kNoNode) continue;
    ++added;
    // Bridge: pull neighbouring disjoint subtrees onto the new node.
    const Vec2 pn = tree_.pos(n);
    scratch_.clear();
    tree_.forNear(pn, params_.step, [&](NodeId a, double) {
      if (tree_.treeId(a) > 0) scratch_.push_back(a);
    });
    for (NodeId a : scratch_) {
      if (tree_.treeId(a) <= 0 || !segmentClear(pn, tree_.pos(a))) continue;
      tree_.rerootAndLink(a, n);
      tree_.setCost(a, tree_.cost(n) + tree_.len(a));
      tree_.setTreeId(a, kMainTree);
      tree_.setEpoch(a, epoch);
      tree_.propagateBelow(a);
    }
    if (added % 8 == 0 && extract(robot, probe) == Extract::kOk) break;
  }
  return added;
}

MorphReport Planner::onObstacles(std::span<const Obstacle> obstacles, Vec2 robot,
                                 double robot_speed) {
  core::Stopwatch sw(clock_);
  MorphReport rep;
  robot_ = robot;
  computeZones(obstacles, robot, robot_speed);
  rep.cpr = static_cast<int>(zones_.size());
  rep.restored = restoreDynamic();

  bool pruned = false, hot = false, sampled = false, static_done = false, rebuilt = false;
  RepairReport srep;
  Extract e = Extract::kNoAttach;
  for (int guard = 0; guard < 12; ++guard) {
    e = extract(robot, path_);
    if (e == Extract::kOk) break;
    if (e == Extract::kStaticBlocked) {
      ++rep.static_repairs;
      if (!static_done) {
        static_done = true;
        handleStaticBlock(robot, path_, srep);
        continue;
      }
      if (!rebuilt && !rebuild_futile_) {
        rebuilt = true;
        forceRebuild();
        continue;
      }
      break;
    }
    rep.replanned = true;
    if (!pruned) {
      pruned = true;
      pruneZones(rep);
    } else if (!hot) {
      hot = true;
      if (hotNodeRepair(robot, params_.lsr_dynamic)) ++rep.reconnections;
    } else if (!sampled) {
      sampled = true;
      rep.samples = fallbackSamples(robot);
    } else if (zones_.empty() && !rebuilt && !rebuild_futile_) {
      // Nothing dynamic in the way: the tree is cut off statically.
      rebuilt = true;
      forceRebuild();
    } else {
      break;
    }
  }
  rep.rebuild = rebuilt || srep.rebuild;
  if (e != Extract::kOk) {
    path_ = Path{};
    rep.stopped = true;
    if (rebuilt) rebuild_futile_ = true;
  }
  rep.micros = sw.elapsedMicros();
  if (rep.replanned || rep.static_repairs > 0) {
    if (rep.replanned) ++counters_.replans;
    counters_.replan_micros += rep.micros;
  }
  return rep;
}

}  // namespace pecman::planner
