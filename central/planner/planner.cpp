#include "central/planner/planner.hpp"

#include <algorithm>
#include <cmath>

namespace pecman::planner {

Planner::Planner(const Params& params, core::WallMap known, Vec2 goal, core::Rng& rng,
                 const core::Clock* clock)
    : params_(params),
      map_(std::move(known)),
      goal_(goal),
      rng_(&rng),
      clock_(clock),
      tree_(map_.bounds(), params.nodeCell()) {
  const double area = map_.bounds().width() * map_.bounds().height();
  // RRT* gamma* for d = 2: 2 (1 + 1/d)^(1/d) (mu(X) / zeta_d)^(1/d).
  gamma_ = params_.gamma_factor * 2.0 * std::sqrt(1.5) * std::sqrt(area / M_PI);
  tree_.reserve(static_cast<std::size_t>(params_.iterations) + 16);
  rebuild();
  counters_ = Counters{};
}

core::Result<void> Planner::goalError(const Params& params, const core::WallMap& map, Vec2 goal) {
  if (auto v = params.validate(); !v) return v;
  if (!core::isFinite(goal)) return core::makeError("goal is not a finite point");
  if (!map.bounds().contains(goal)) return core::makeError("goal lies outside the map bounds");
  if (!map.pointClear(goal, params.clearance)) {
    return core::makeError("goal lies inside a wall (closer than the clearance " +
                           std::to_string(params.clearance) + " m to a wall)");
  }
  return {};
}

double Planner::nearRadius() const {
  const double n = std::max<double>(2.0, static_cast<double>(tree_.liveCount()));
  return std::min(params_.step, gamma_ * std::sqrt(std::log(n) / n));
}

Vec2 Planner::sampleFree() {
  const core::Box& b = map_.bounds();
  double inset = params_.clearance;
  if (2.0 * inset >= std::min(b.width(), b.height())) inset = 0.0;
  return Vec2(rng_->uniform(b.min.x() + inset, b.max.x() - inset),
              rng_->uniform(b.min.y() + inset, b.max.y() - inset));
}

NodeId Planner::insertSample(const Vec2& sample, bool check_zones) {
  // Candidate parents: main-tree nodes within the RRT* radius of the new
  // point. Once the tree covers the space the sample itself is within the
  // radius of the tree, so it needs no steering and the nearest node is one
  // of the candidates: the separate nearest-neighbour query is skipped.
  const double r = nearRadius();
  Vec2 p = sample;
  // Samples come from the free space: one inside an inflated wall is drawn again.
  if (!map_.pointClear(sample, params_.clearance)) return kNoNode;
  cand_.clear();
  auto gather = [&](const Vec2& at) { gatherMain(at, r); };
  gather(p);
  if (cand_.empty()) {
    const NodeId nearest = tree_.nearestIn(sample, kMainTree);
    if (nearest == kNoNode) return kNoNode;
    const Vec2 from = tree_.pos(nearest);
    const double d = core::dist(from, sample);
    if (d < 1e-9) return kNoNode;
    if (d > params_.step) p = from + (sample - from) * (params_.step / d);
    gather(p);
    if (std::none_of(cand_.begin(), cand_.end(),
                     [&](const Candidate& c) { return c.node == nearest; })) {
      cand_.push_back({tree_.cost(nearest), nearest, core::dist(from, p)});
    }
  }
  if (p != sample && !map_.pointClear(p, params_.clearance)) return kNoNode;
  if (check_zones && !segmentZonesClear(p, p)) return kNoNode;
  for (Candidate& c : cand_) c.key += c.dist;  // gatherMain stored the cost

  // Choose the parent: cheapest candidate with a free edge (selection, not a
  // full sort: the first one is usually free).
  NodeId parent = kNoNode;
  double cost = kInf;
  for (std::size_t tried = 0; tried < cand_.size(); ++tried) {
    std::size_t best = tried;
    for (std::size_t i = tried + 1; i < cand_.size(); ++i) {
      if (cand_[i].key < cand_[best].key) best = i;
    }
    std::swap(cand_[tried], cand_[best]);
    const Candidate& c = cand_[tried];
    if (c.dist < 1e-9) return kNoNode;  // duplicate of an existing node
    const Vec2 q = tree_.pos(c.node);
    if (!map_.segmentClear(p, q, params_.clearance)) continue;
    if (check_zones && !segmentZonesClear(p, q)) continue;
    parent = c.node;
    cost = c.key;
    break;
  }
  if (parent == kNoNode) return kNoNode;
  const NodeId n = tree_.add(p, kMainTree);
  tree_.link(n, parent);
  tree_.setCost(n, cost);
  const auto epoch = static_cast<std::uint32_t>(map_.size());
  tree_.setEpoch(n, epoch);

  // Rewire: neighbours that get cheaper through n.
  for (const Candidate& c : cand_) {
    if (c.node == parent) continue;
    const double through = cost + c.dist;
    if (through >= tree_.cost(c.node) - params_.rewireGain()) continue;
    const Vec2 q = tree_.pos(c.node);
    if (!map_.segmentClear(p, q, params_.clearance)) continue;
    if (check_zones && !segmentZonesClear(p, q)) continue;
    tree_.reparent(c.node, n);
    tree_.setCost(c.node, through);
    tree_.setEpoch(c.node, epoch);
    tree_.propagateBelow(c.node);
  }
  return n;
}

void Planner::gatherMain(const Vec2& at, double r) {
  near_ids_.clear();
  near_d2_.clear();
  tree_.gatherNear(at, r, near_ids_, near_d2_);
  for (std::size_t i = 0; i < near_ids_.size(); ++i) {
    const NodeId q = near_ids_[i];
    if (tree_.inMain(q)) cand_.push_back({tree_.cost(q), q, std::sqrt(near_d2_[i])});
  }
}

GrowReport Planner::grow(int iterations) {
  core::Stopwatch sw(clock_);
  GrowReport rep;
  growBatch(iterations, rep);
  rep.micros = sw.elapsedMicros();
  return rep;
}

void Planner::growBatch(int iterations, GrowReport& rep) {
  std::size_t next_layout = std::max<std::size_t>(4096, 2 * tree_.liveCount());
  auto insert = [&](const Vec2& s) {
    ++rep.iterations;
    const bool added = insertSample(s, false) != kNoNode;
    rep.added += added;
    if (tree_.liveCount() >= next_layout) {
      relayout();
      next_layout = 2 * tree_.liveCount();
    }
    return added;
  };
  if (!params_.ordered_batches) {
    for (int i = 0; i < iterations; ++i) insert(sampleFree());
    return;
  }
  std::vector<std::pair<double, Vec2>> batch(static_cast<std::size_t>(std::max(0, iterations)));
  for (auto& [d, s] : batch) {
    s = sampleFree();
    d = core::dist2(s, goal_);
  }
  std::sort(batch.begin(), batch.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Vec2> retry, again;
  for (const auto& [d, s] : batch) {
    if (!insert(s) && map_.pointClear(s, params_.clearance)) retry.push_back(s);
  }
  // Samples in the shadow of walls (no valid parent yet when their turn
  // came) get further passes, in the same order, while passes still add
  // nodes: each pass reaches one more hop behind the walls.
  for (int pass = 0; pass < 32 && !retry.empty(); ++pass) {
    again.clear();
    for (const Vec2& s : retry) {
      if (insertSample(s, false) != kNoNode) {
        ++rep.added;
      } else {
        again.push_back(s);
      }
    }
    if (again.size() == retry.size()) break;
    retry.swap(again);
  }
}

GrowReport Planner::growToNodes(std::size_t nodes, int max_iterations) {
  core::Stopwatch sw(clock_);
  GrowReport rep;
  while (tree_.liveCount() < nodes && rep.iterations < max_iterations) {
    const std::size_t missing = nodes - tree_.liveCount();
    // Each sample adds at most one node, so a batch of `missing` samples
    // never overshoots the count.
    const int batch = static_cast<int>(std::min<std::size_t>(
        static_cast<std::size_t>(max_iterations - rep.iterations),
        params_.ordered_batches ? missing : 1));
    growBatch(std::max(1, batch), rep);
  }
  rep.micros = sw.elapsedMicros();
  return rep;
}

void Planner::relayout() {
  // Cost propagation walks whole subtrees; in pre-order layout those walks
  // stream through memory instead of jumping around a multi-MB array
  // (measured: growth of 160K-node trees several times faster).
  const std::vector<NodeId> map = tree_.renumber(goal_node_);
  auto remap = [&](std::vector<NodeId>& ids) {
    std::size_t k = 0;
    for (NodeId id : ids) {
      if (id >= 0 && static_cast<std::size_t>(id) < map.size() && map[id] != kNoNode) ids[k++] = map[id];
    }
    ids.resize(k);
  };
  goal_node_ = map[goal_node_];
  remap(orphans_);
  remap(dyn_pruned_);
  remap(dyn_roots_);
  remap(path_.nodes);
  if (path_.nodes.size() + 1 != path_.points.size()) path_ = Path{};
  stamp_.assign(tree_.slotCount(), 0);
  stamp_value_ = 0;
}

GrowReport Planner::rebuild() {
  tree_.clear();
  orphans_.clear();
  dyn_pruned_.clear();
  dyn_roots_.clear();
  goal_node_ = tree_.add(goal_, kMainTree);
  tree_.setCost(goal_node_, 0.0);
  global_epoch_ = static_cast<std::uint32_t>(map_.size());
  tree_.setEpoch(goal_node_, global_epoch_);
  ++counters_.rebuilds;
  return grow(params_.iterations);
}

}  // namespace pecman::planner
