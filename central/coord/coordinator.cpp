#include "central/coord/coordinator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "central/coord/geometry_util.hpp"

namespace pecman::coord {

using detail::unitOrZero;

core::Result<Coordinator> Coordinator::create(const Params& params) {
  if (auto ok = params.validate(); !ok) return ok.error();
  return Coordinator(params);
}

double Coordinator::priority(const AgentState& a) const {
  const double d = std::isnan(a.dist_to_goal) ? core::dist(a.pos, a.goal) : a.dist_to_goal;
  const PriorityWeights& w = params_.weights;
  return w.criticality * a.criticality + w.distance * d + w.battery * a.battery +
         w.health * a.health;
}

core::Result<void> Coordinator::check(const Input& in, std::size_t n_out) const {
  auto bad = [](std::size_t i, const char* what) {
    return core::makeError("coord input agents[" + std::to_string(i) + "]: " + what);
  };
  if (n_out != in.agents.size()) {
    return core::makeError("coord output: expected " + std::to_string(in.agents.size()) +
                           " commands (one per agent), got room for " + std::to_string(n_out));
  }
  if (!std::isfinite(in.dt) || in.dt <= 0.0) {
    return core::makeError("coord input dt: expected a finite step > 0 s, got " +
                           std::to_string(in.dt));
  }
  for (std::size_t i = 0; i < in.agents.size(); ++i) {
    const AgentState& a = in.agents[i];
    if (!core::isFinite(a.pos)) return bad(i, "pos must be finite");
    if (!core::isFinite(a.vel)) return bad(i, "vel must be finite");
    if (!core::isFinite(a.goal)) return bad(i, "goal must be finite");
    if (!std::isfinite(a.radius) || a.radius <= 0.0) return bad(i, "radius must be > 0 m");
    if (!std::isfinite(a.max_speed) || a.max_speed <= 0.0) return bad(i, "max_speed must be > 0 m/s");
    if (std::isinf(a.dist_to_goal)) return bad(i, "dist_to_goal must be finite or NaN");
    for (const Vec2& p : a.path) {
      if (!core::isFinite(p)) return bad(i, "path points must be finite");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (in.agents[j].id == a.id) return bad(i, "id is used by an earlier agent");
    }
  }
  return {};
}

int Coordinator::selectKing(const Input& in, bool& crowned) {
  crowned = false;
  for (std::size_t i = 0; i < in.agents.size(); ++i) {
    if (in.agents[i].id == king_id_ && in.agents[i].active) return static_cast<int>(i);
  }
  // The King reached its goal (or none yet): crown the highest priority.
  double best = -std::numeric_limits<double>::infinity();
  for (const AgentState& a : in.agents) {
    if (a.active) best = std::max(best, priority(a));
  }
  ties_.clear();
  for (std::size_t i = 0; i < in.agents.size(); ++i) {
    const AgentState& a = in.agents[i];
    if (a.active && priority(a) >= best - params_.tie_tolerance) ties_.push_back(static_cast<int>(i));
  }
  if (ties_.empty()) {
    king_id_ = -1;
    return -1;
  }
  const int k = ties_.size() == 1 ? ties_.front() : ties_[rng_.below(ties_.size())];
  king_id_ = in.agents[k].id;
  crowned = true;
  return k;
}

Coordinator::Motion Coordinator::kingMotion(const AgentState& king, double dt) const {
  // The follower moves max_speed * dt along its path (robot first); the
  // heading is towards the pure-pursuit carrot.
  Motion m;
  m.from = king.pos;
  m.to = king.pos;
  if (king.path.size() < 2) return m;
  const Vec2 to = detail::alongPath(king.path, king.max_speed * dt, king.pos);
  Vec2 dir = unitOrZero(detail::carrot(king.path, king.pos, params_.lookahead) - king.pos);
  if (dir.isZero()) dir = unitOrZero(to - king.pos);
  if (dir.isZero()) return m;
  m.dir = dir;
  m.to = to;
  m.moving = core::dist(to, king.pos) > 1e-9;
  return m;
}

bool Coordinator::hitsParked(const Input& in, int self, const core::Segment& sweep, double r) const {
  for (std::size_t j = 0; j < in.agents.size(); ++j) {
    const AgentState& c = in.agents[j];
    if (c.active || static_cast<int>(j) == self) continue;
    if (core::pointSegmentDistance(c.pos, sweep) < r + c.radius) return true;
  }
  return false;
}

void Coordinator::buildTube(const AgentState& king) {
  tube_.clear();
  tube_.push_back(king.pos);
  if (king.path.size() < 2) return;
  double s = 0.0;
  detail::polylineClosest(king.path, king.pos, nullptr, nullptr, &s);
  // Walk the path from the King's closest point for path_horizon metres.
  double walked = 0.0;
  double skip = s;
  for (std::size_t i = 0; i + 1 < king.path.size() && walked < params_.path_horizon; ++i) {
    const Vec2 a = king.path[i];
    const Vec2 b = king.path[i + 1];
    const double len = core::dist(a, b);
    if (skip >= len) {
      skip -= len;
      continue;
    }
    const double remaining = len - skip;
    const double take = std::min(remaining, params_.path_horizon - walked);
    const Vec2 dir = unitOrZero(b - a);
    tube_.push_back(a + dir * (skip + take));
    walked += take;
    skip = 0.0;
  }
}

core::Result<StepReport> Coordinator::step(const Input& in, std::span<core::CoordCommand> out) {
  if (auto ok = check(in, out.size()); !ok) return ok.error();
  const std::size_t n = in.agents.size();
  bool same_ids = ids_.size() == n;
  for (std::size_t i = 0; same_ids && i < n; ++i) same_ids = ids_[i] == in.agents[i].id;
  if (!same_ids) {
    ids_.resize(n);
    for (std::size_t i = 0; i < n; ++i) ids_[i] = in.agents[i].id;
    flee_dir_.assign(n, Vec2(0.0, 0.0));
    stall_s_.assign(n, 0.0);
    yield_to_.assign(n, -1);
    yield_s_.assign(n, 0.0);
  }

  StepReport rep;
  const int k = selectKing(in, rep.crowned);
  rep.king = k;
  rep.king_id = king_id_;
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = core::CoordCommand{core::CoordMode::kFollow, in.agents[i].pos, 0.0, k};
  }
  if (k < 0) return rep;
  out[k].mode = core::CoordMode::kKing;

  const AgentState& king = in.agents[k];
  const Motion m = kingMotion(king, in.dt);
  buildTube(king);
  pushed_.assign(n, 0);
  resolvePushes(in, k, m, out, rep);
  planFlees(in, k, out, rep);
  inheritFlees(in, k, out, rep);
  resolveStandoffs(in, k, out, rep);
  king_next_ = out[k].mode == core::CoordMode::kKing ? m.to : king.pos;
  guardMotions(in, out, rep);
  for (std::size_t i = 0; i < n; ++i) {
    if (out[i].mode != core::CoordMode::kFlee) flee_dir_[i] = Vec2(0.0, 0.0);
  }
  return rep;
}

}  // namespace pecman::coord
