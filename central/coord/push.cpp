// King behaviour: chain push and scatter.
#include <algorithm>
#include <array>

#include "central/coord/coordinator.hpp"
#include "central/coord/geometry_util.hpp"

namespace pecman::coord {

using detail::clearAlong;
using detail::moveClear;
using detail::perpLeft;
using detail::unitOrZero;

void Coordinator::resolvePushes(const Input& in, int king, const Motion& m,
                                std::span<core::CoordCommand> out, StepReport& rep) {
  if (!m.moving) return;
  const AgentState& K = in.agents[king];
  const core::Segment sweep{m.from, m.to};
  // Blockers: agents the King's next step would touch (their own motion this
  // step included), nearest ahead first.
  blockers_.clear();
  for (std::size_t i = 0; i < in.agents.size(); ++i) {
    const AgentState& a = in.agents[i];
    if (static_cast<int>(i) == king || !a.active) continue;
    const double reach = K.radius + a.radius + params_.contact_margin + a.max_speed * in.dt;
    const bool ahead = (a.pos - m.from).dot(m.dir) > 0.0;
    const bool touches_next = core::dist(a.pos, m.to) < K.radius + a.radius;
    if ((ahead && core::pointSegmentDistance(a.pos, sweep) < reach) || touches_next) {
      blockers_.push_back(static_cast<int>(i));
    }
  }
  std::sort(blockers_.begin(), blockers_.end(), [&](int x, int y) {
    return (in.agents[x].pos - m.from).dot(m.dir) < (in.agents[y].pos - m.from).dot(m.dir);
  });
  for (const int b : blockers_) {
    if (pushed_[b]) continue;  // already moved by an earlier chain
    const AgentState& B = in.agents[b];
    if (planChain(in, king, b, m, out)) {
      for (const Move& mv : chain_) {
        out[mv.idx] = core::CoordCommand{core::CoordMode::kPushed, mv.target, 0.0, king};
        pushed_[mv.idx] = 1;
      }
      rep.pushed += static_cast<int>(chain_.size());
      rep.chain = std::max(rep.chain, static_cast<int>(chain_.size()));
      continue;
    }
    // The chain would be pushed into a wall: scatter the first blocker.
    Vec2 target;
    const double req = K.radius + B.radius + params_.contact_margin;
    if (scatter(in, king, b, m, out, target)) {
      out[b] = core::CoordCommand{core::CoordMode::kPushed, target, 0.0, king};
      pushed_[b] = 1;
      ++rep.scattered;
      ++rep.pushed;
      if (core::dist(target, m.to) < req) rep.king_waits = true;
    } else {
      rep.king_waits = true;  // nothing can move: the King waits, the blocker flees
    }
  }
  // A pushed robot needs time to get out of the way (a real one turns and
  // drives; only the simulator displaces it at once): the King never steps
  // to where it would touch an agent where that agent is now.
  for (std::size_t i = 0; i < in.agents.size() && !rep.king_waits; ++i) {
    const AgentState& a = in.agents[i];
    if (static_cast<int>(i) == king) continue;
    if (core::dist(a.pos, m.to) < K.radius + a.radius) rep.king_waits = true;
  }
  if (rep.king_waits) out[king] = core::CoordCommand{core::CoordMode::kHold, K.pos, 0.0, king};
}

bool Coordinator::planChain(const Input& in, int king, int first, const Motion& m,
                            std::span<const core::CoordCommand> out) {
  const AgentState& K = in.agents[king];
  const AgentState& B = in.agents[first];
  chain_.clear();
  double lambda = clearAlong(B.pos, m.dir, m.to, K.radius + B.radius + params_.contact_margin);
  lambda = std::max(lambda, params_.push_distance);
  chain_.push_back(Move{first, B.pos + m.dir * lambda});
  for (std::size_t q = 0; q < chain_.size(); ++q) {
    const Move mv = chain_[q];
    const AgentState& P = in.agents[mv.idx];
    const core::Segment sweep{P.pos, mv.target};
    if (!moveClear(in.walls, P.pos, mv.target, P.radius)) return false;
    if (hitsParked(in, mv.idx, sweep, P.radius)) return false;  // as good as a wall
    for (std::size_t j = 0; j < in.agents.size(); ++j) {
      const AgentState& C = in.agents[j];
      if (static_cast<int>(j) == king || !C.active) continue;
      // Moved by an earlier chain or scatter this step: it will be at its
      // target, which this chain must not reach.
      if (pushed_[j]) {
        if (core::dist(mv.target, out[j].target) < P.radius + C.radius + params_.contact_margin) return false;
        continue;
      }
      if (std::any_of(chain_.begin(), chain_.end(),
                      [&](const Move& x) { return x.idx == static_cast<int>(j); })) {
        continue;
      }
      const double req = P.radius + C.radius + params_.contact_margin;
      if (core::pointSegmentDistance(C.pos, sweep) >= req) continue;
      const double l = clearAlong(C.pos, m.dir, mv.target, req);
      if (l <= 0.0) continue;
      if (static_cast<int>(chain_.size()) >= params_.max_chain) return false;
      chain_.push_back(Move{static_cast<int>(j), C.pos + m.dir * l});
    }
  }
  return true;
}

bool Coordinator::scatter(const Input& in, int king, int first, const Motion& m,
                          std::span<const core::CoordCommand> out,
                          Vec2& target) const {
  const AgentState& B = in.agents[first];
  const Vec2 n = perpLeft(m.dir);
  const double side_now = core::cross(m.dir, B.pos - m.from);
  double side = side_now >= 0.0 ? 1.0 : -1.0;
  if (std::abs(side_now) < 1e-6 && in.walls != nullptr) {
    // Exactly on the King's line: the side with more room.
    const double l = in.walls->nearestWallDistance(B.pos + n * params_.scatter_step, 10.0);
    const double r = in.walls->nearestWallDistance(B.pos - n * params_.scatter_step, 10.0);
    side = l >= r ? 1.0 : -1.0;
  }
  const std::array<Vec2, 4> cands = {side * n, -side * n, unitOrZero(side * n + m.dir),
                                     unitOrZero(-side * n + m.dir)};
  const AgentState& K = in.agents[king];
  for (const Vec2& u : cands) {
    const Vec2 t = B.pos + u * params_.scatter_step;
    if (!moveClear(in.walls, B.pos, t, B.radius)) continue;
    // Clear of the King where it stands: it waits there if this or another
    // blocker is still in its way (a target near m.to makes it wait).
    bool free = core::dist(t, K.pos) >= K.radius + B.radius;
    for (std::size_t j = 0; j < in.agents.size() && free; ++j) {
      const AgentState& C = in.agents[j];
      if (static_cast<int>(j) == first || static_cast<int>(j) == king) continue;
      // Agents pushed earlier this step will be at their targets.
      free = core::dist(t, pushed_[j] ? out[j].target : C.pos) >= B.radius + C.radius;
    }
    if (!free) continue;
    target = t;
    return true;
  }
  return false;
}

}  // namespace pecman::coord
