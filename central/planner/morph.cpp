// SMART dynamic-obstacle morphing: LRZ/OHZ/CPR, lazy path check, pruning,
// hot-node reconnection, rewiring cascade, random-sample fallback, restore.
#include <algorithm>
#include <cmath>
#include <queue>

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

bool Planner::lrzPathBlocked(Vec2 robot) const {
  const auto& pts = path_.points;
  if (pts.size() < 2) return false;
  Vec2 from = robot;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const core::Segment s{from, pts[i]};
    if (core::pointSegmentDistance(robot, s) > lrz_) break;  // left the LRZ
    if (!segmentZonesClear(s.a, s.b)) return true;
    from = pts[i];
  }
  return false;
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
  // After a reconnection the joined subtree hangs on one join edge. Visit it
  // breadth-first from the join and give each node its cheapest valid parent
  // (SMART's rewiring cascade). Costs are kept exact without re-propagating
  // after every change: a visited node first refreshes its cost from its
  // parent (visited before it), and only nodes whose cost is already exact
  // (main-tree nodes outside the subtree, or visited ones) are candidate
  // parents. SMART rewires the whole joined subtree; the walk stops after
  // params.cascade_budget nodes, nearest the join first, and one final pass
  // propagates the costs to the rest.
  if (stamp_.size() < tree_.slotCount()) stamp_.resize(tree_.slotCount(), 0);
  ++stamp_value_;
  const std::uint32_t in_subtree = stamp_value_;
  tree_.forSubtree(root, [&](NodeId n) { stamp_[n] = in_subtree; });
  ++stamp_value_;
  const std::uint32_t visited = stamp_value_;
  const auto epoch = static_cast<std::uint32_t>(map_.size());
  const auto budget = static_cast<std::size_t>(params_.cascade_budget);
  std::vector<NodeId> queue{root};
  for (std::size_t i = 0; i < queue.size() && i < budget; ++i) {
    const NodeId v = queue[i];
    const NodeId cur = tree_.parent(v);
    if (v != root) tree_.setCost(v, tree_.cost(cur) + tree_.len(v));
    stamp_[v] = visited;
    const Vec2 pv = tree_.pos(v);
    NodeId best = kNoNode;
    double best_cost = tree_.cost(v) - params_.rewireGain();
    tree_.forNear(pv, params_.step, [&](NodeId b, double d2) {
      if (b == cur || b == v || !tree_.inMain(b) || stamp_[b] == in_subtree) return;
      const double c = tree_.cost(b) + std::sqrt(d2);
      if (c < best_cost && segmentClear(pv, tree_.pos(b))) {
        best_cost = c;
        best = b;
      }
    });
    if (best != kNoNode) {
      tree_.reparent(v, best);
      tree_.setCost(v, tree_.cost(best) + tree_.len(v));
      tree_.setEpoch(v, epoch);
    }
    for (NodeId c = tree_.firstChild(v); c != kNoNode; c = tree_.nextSibling(c)) queue.push_back(c);
  }
  // Every node of the old subtree now hangs, through visited nodes, under
  // the join or under a node moved onto an outside main-tree parent:
  // propagating from those makes every cost exact in one pass.
  tree_.propagateBelow(root);
  for (std::size_t i = 1; i < queue.size() && i < budget; ++i) {
    const NodeId v = queue[i];
    const NodeId par = tree_.parent(v);
    if (stamp_[par] != visited && stamp_[par] != in_subtree) tree_.propagateBelow(v);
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
      if (c >= tree_.cost(v) - params_.rewireGain() || !segmentClear(pu, tree_.pos(v))) continue;
      tree_.reparent(v, u);
      tree_.setCost(v, tree_.cost(u) + tree_.len(v));
      tree_.setEpoch(v, epoch);
      tree_.propagateBelow(v);
      seeds.push_back(v);
    }
  }
}

bool Planner::joinRobotSubtree(Vec2 robot, NodeId a, NodeId b) {
  // Re-root a's subtree at a, hang it on main-tree node b, then rewire.
  tree_.rerootAndLink(a, b);
  tree_.setCost(a, tree_.cost(b) + tree_.len(a));
  tree_.setTreeId(a, kMainTree);
  tree_.setEpoch(a, static_cast<std::uint32_t>(map_.size()));
  tree_.propagateBelow(a);
  rewireCascade(a);
  (void)robot;
  return true;
}

bool Planner::hotNodeRings(Vec2 robot, Vec2 centre, double max_radius) {
  // SMART's hot-spot search: growing rings (the LSR) around `centre`, where
  // the path was found blocked (the robot if unknown). A hot node pair is
  // (a in a subtree the robot can reach directly, b on the main tree) closer
  // than the step with a free edge; the first ring that has any wins and the
  // SMART utility U = 1 / (|x_r - a| + g(b) + |a b|) picks the pair.
  const double rc = robotClearance(robot);
  std::vector<std::int32_t> ids;
  tree_.forNear(robot, 2.0 * params_.attachRadius(), [&](NodeId n, double) {
    const std::int32_t id = tree_.treeId(n);
    if (id <= 0 || std::find(ids.begin(), ids.end(), id) != ids.end()) return;
    const Vec2 p = tree_.pos(n);
    if (map_.segmentClear(robot, p, rc) && segmentZonesClear(robot, p)) ids.push_back(id);
  });
  if (ids.empty()) return false;
  double inner = -1.0;
  for (double r = 2.0 * params_.step;; r *= 2.0) {
    r = std::min(r, max_radius);
    scratch_.clear();
    const double inner2 = inner < 0.0 ? -1.0 : inner * inner;
    tree_.forNear(centre, r, [&](NodeId n, double d2) {
      if (d2 > inner2 && std::find(ids.begin(), ids.end(), tree_.treeId(n)) != ids.end()) {
        scratch_.push_back(n);
      }
    });
    double best_u = 0.0;
    NodeId best_a = kNoNode, best_b = kNoNode;
    for (NodeId a : scratch_) {
      const Vec2 pa = tree_.pos(a);
      const double to_robot = core::dist(pa, robot);
      tree_.forNear(pa, params_.step, [&](NodeId b, double d2) {
        if (!tree_.inMain(b)) return;
        const double u = 1.0 / (to_robot + tree_.cost(b) + std::sqrt(d2) + 1e-9);
        if (u > best_u && segmentClear(pa, tree_.pos(b))) {
          best_u = u;
          best_a = a;
          best_b = b;
        }
      });
    }
    if (best_a != kNoNode) return joinRobotSubtree(robot, best_a, best_b);
    if (r >= max_radius) return false;
    inner = r;
  }
}

bool Planner::hotNodeRepair(Vec2 robot, Vec2 centre, double max_radius) {
  // 1. Direct joins near where the path broke (the common case).
  if (hotNodeRings(robot, centre, std::min(max_radius, 4.0 * params_.attachRadius()))) return true;
  // 2. The robot's subtrees may touch the main tree only through other
  // disjoint subtrees (a room whose door region was cut off too): (cut by walls or hazard zones).
  // Hot-node search as a best-first search from the robot: inside a subtree
  // it moves along tree edges (known valid), and at every node it looks for
  // hot nodes — neighbours within the step in another subtree (a hop) or on
  // the main tree (a join) — with a free edge. A join through main-tree node
  // b costs d(robot ~> a) + |a b| + g(b): the reciprocal of the SMART utility
  // U = 1 / (|x_r - p| + g(p)). Search order is A* on that cost with the
  // admissible estimate |a - goal|, so the best join is found without
  // visiting every disjoint node. max_radius is the LSR (on the search
  // distance). The chain of subtrees to the best join is then merged into
  // the main tree (re-rooting each at its hop node) and the rewiring cascade
  // runs over the joined part.
  const double rc = robotClearance(robot);
  const std::size_t slots = tree_.slotCount();
  if (search_dist_.size() < slots) {
    search_dist_.resize(slots);
    search_from_.resize(slots);
  }
  if (stamp_.size() < slots) stamp_.resize(slots, 0);
  const std::uint32_t seen = ++stamp_value_;
  using Item = std::pair<double, NodeId>;  // (f = d + |a - goal|, node)
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  auto relax = [&](NodeId v, NodeId from, double d) {
    if (stamp_[v] == seen && search_dist_[v] <= d) return;
    stamp_[v] = seen;
    search_dist_[v] = d;
    search_from_[v] = from;
    open.push({d + core::dist(tree_.pos(v), goal_), v});
  };
  tree_.forNear(robot, 2.0 * params_.attachRadius(), [&](NodeId n, double d2) {
    if (tree_.treeId(n) <= 0) return;
    const Vec2 p = tree_.pos(n);
    if (map_.segmentClear(robot, p, rc) && segmentZonesClear(robot, p)) relax(n, kNoNode, std::sqrt(d2));
  });
  double best = kInf;
  NodeId best_a = kNoNode, best_b = kNoNode;
  std::size_t expansions = 0;
  while (!open.empty()) {
    // Not a structured binding: the lambda below captures u, which clang
    // before 16 refuses for bindings (the fuzz preset builds with clang-14).
    const double f = open.top().first;
    const NodeId u = open.top().second;
    open.pop();
    if (f >= best) break;
    const double du = search_dist_[u];
    if (f > du + core::dist(tree_.pos(u), goal_) + 1e-12) continue;  // stale entry
    if (du > max_radius) continue;
    ++expansions;
    const Vec2 pu = tree_.pos(u);
    // Along the subtree's own (valid) edges.
    if (tree_.parent(u) != kNoNode) relax(tree_.parent(u), u, du + tree_.len(u));
    for (NodeId c = tree_.firstChild(u); c != kNoNode; c = tree_.nextSibling(c)) {
      relax(c, u, du + tree_.len(c));
    }
    // Hot nodes: other subtrees and the main tree.
    const std::int32_t own = tree_.treeId(u);
    tree_.forNear(pu, params_.step, [&](NodeId b, double d2) {
      const std::int32_t id = tree_.treeId(b);
      if (id == own || id == kPrunedTree) return;
      const double d = std::sqrt(d2);
      if (id == kMainTree) {
        const double total = du + d + tree_.cost(b);
        if (total < best && segmentClear(pu, tree_.pos(b))) {
          best = total;
          best_a = u;
          best_b = b;
        }
      } else if ((stamp_[b] != seen || search_dist_[b] > du + d) && segmentClear(pu, tree_.pos(b))) {
        relax(b, u, du + d);
      }
    });
  }
  last_hot_expansions_ = expansions;
  if (best_a == kNoNode) return false;
  // Merge the chain robot ~> best_a into the main tree, main end first.
  const auto epoch = static_cast<std::uint32_t>(map_.size());
  NodeId join = best_a, onto = best_b;
  NodeId first_joined = kNoNode;
  while (join != kNoNode) {
    if (!tree_.inMain(join)) {
      tree_.rerootAndLink(join, onto);
      tree_.setCost(join, tree_.cost(onto) + tree_.len(join));
      tree_.setTreeId(join, kMainTree);
      tree_.setEpoch(join, epoch);
      tree_.propagateBelow(join);
      if (first_joined == kNoNode) first_joined = join;
    }
    onto = join;
    join = search_from_[join];
  }
  rewireCascade(first_joined);
  return true;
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
    // A quick probe (the caller then extracts with every candidate).
    if (added % 8 == 0 && extract(robot, probe, nullptr, AttachSearch::kCheapest) == Extract::kOk) {
      break;
    }
  }
  return added;
}

MorphReport Planner::onObstacles(std::span<const Obstacle> obstacles, Vec2 robot,
                                 double robot_speed) {
  core::Stopwatch sw(clock_);
  MorphReport rep;
  robot_ = robot;
  block_point_ = robot;
  computeZones(obstacles, robot, robot_speed);
  rep.cpr = static_cast<int>(zones_.size());
  rep.restored = restoreDynamic();

  bool pruned = false, hot = false, sampled = false, static_done = false, rebuilt = false;
  // SMART's lazy validity: only the part of the current path inside the LRZ
  // is checked against the hazard zones. If it is blocked the tree is
  // pruned before a new path is extracted (and this counts as a replan).
  if (!zones_.empty() && lrzPathBlocked(robot)) {
    rep.replanned = true;
    pruned = true;
    pruneZones(rep);
  }
  RepairReport srep;
  Extract e = Extract::kNoAttach;
  bool improved = false;
  for (int guard = 0; guard < 12; ++guard) {
    e = extract(robot, path_);
    if (e == Extract::kOk) {
      rebuild_futile_ = false;
      if (improved || !(hot || sampled)) break;
      improved = true;  // the path runs through a freshly joined subtree
      improvePath();
      continue;
    }
    if (e == Extract::kStaticBlocked) {
      ++rep.static_repairs;
      if (!static_done) {
        static_done = true;
        handleStaticBlock(robot, path_, srep);
        continue;
      }
      if (!rebuilt && !rebuild_futile_) {
        rebuilt = true;
        forceRebuild(true);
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
      // After a static repair in this call the robot may be cut off by walls:
      // search as far as the static LSR.
      const double lsr = static_done ? std::max(params_.lsr_dynamic, params_.lsr_static)
                                     : params_.lsr_dynamic;
      const Vec2 centre = core::dist(block_point_, robot) <= lsr ? block_point_ : robot;
      if (hotNodeRepair(robot, centre, lsr)) ++rep.reconnections;
    } else if (!sampled) {
      sampled = true;
      rep.samples = fallbackSamples(robot);
    } else if (!rebuilt && !rebuild_futile_ && (static_done || stuck_calls_ >= kStuckCalls)) {
      // Repairs failed after a static repair, or the robot has been stuck
      // for a while: the tree is cut off by walls, rebuild it. A robot that
      // only waits for people to move does not rebuild.
      rebuilt = true;
      forceRebuild(false);
    } else {
      break;
    }
  }
  rep.rebuild = rebuilt || srep.rebuild;
  if (e != Extract::kOk) {
    path_ = Path{};
    rep.stopped = true;
    if (rebuilt) rebuild_futile_ = true;
    stuck_calls_ = rebuilt ? 0 : stuck_calls_ + 1;
  } else {
    stuck_calls_ = 0;
  }
  rep.micros = sw.elapsedMicros();
  if (rep.replanned || rep.static_repairs > 0) {
    if (rep.replanned) ++counters_.replans;
    counters_.replan_micros += rep.micros;
  }
  return rep;
}

}  // namespace pecman::planner
