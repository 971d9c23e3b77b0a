// Non-King behaviour near the King: flee out of its path, hold when clear,
// and flee inheritance (an agent in a fleeing agent's way flees too).
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "central/coord/coordinator.hpp"
#include "central/coord/geometry_util.hpp"

namespace pecman::coord {

using detail::moveClear;
using detail::perpLeft;
using detail::unitOrZero;

namespace {

constexpr std::size_t kFan = 16;

core::CoordCommand hold(const AgentState& a, int king) {
  return core::CoordCommand{core::CoordMode::kHold, a.pos, 0.0, king};
}

}  // namespace

void Coordinator::planFlees(const Input& in, int king, std::span<core::CoordCommand> out,
                            StepReport& rep) {
  const AgentState& K = in.agents[king];
  for (std::size_t i = 0; i < in.agents.size(); ++i) {
    const AgentState& a = in.agents[i];
    if (static_cast<int>(i) == king || !a.active || pushed_[i]) continue;
    if (core::dist(a.pos, K.pos) > params_.flee_radius) continue;  // far: follow its own path
    const double req = K.radius + a.radius + params_.flee_margin;
    const double d = detail::polylineClosest(tube_, a.pos, nullptr, nullptr, nullptr);
    Vec2 u;
    if (d >= req) {
      out[i] = hold(a, king);  // out of the King's way: wait for it to pass
      ++rep.holding;
    } else if (fleeDirection(in, king, static_cast<int>(i), u)) {
      out[i] = core::CoordCommand{core::CoordMode::kFlee, a.pos + u * params_.flee_step, 0.0, king};
      flee_dir_[i] = u;
      ++rep.fleeing;
    } else {
      out[i] = hold(a, king);  // boxed in: nothing better than standing still
      ++rep.holding;
    }
  }
}

std::size_t Coordinator::fleeCandidates(const Input& in, int i, const Vec2& q, const Vec2& t,
                                       const Vec2& ref, std::span<Vec2> cands,
                                       std::size_t& sideways) const {
  // Left or right of the King's path: its own side first (the side it chose
  // last step while that stays usable), then every direction, the most
  // "away" (ref) first.
  const AgentState& a = in.agents[i];
  std::size_t n_cands = 0;
  if (!t.isZero()) {
    const Vec2 n = perpLeft(t);
    const Vec2& prev = flee_dir_[i];
    if (std::abs(prev.dot(n)) > 0.9) cands[n_cands++] = prev;
    const double c = core::cross(t, a.pos - q);
    double side = c >= 0.0 ? 1.0 : -1.0;
    if (std::abs(c) < 1e-6 && in.walls != nullptr) {
      const double l = in.walls->nearestWallDistance(a.pos + n * params_.flee_step, 10.0);
      const double r = in.walls->nearestWallDistance(a.pos - n * params_.flee_step, 10.0);
      side = l >= r ? 1.0 : -1.0;
    }
    cands[n_cands++] = side * n;
    cands[n_cands++] = -side * n;
  }
  sideways = n_cands;
  std::array<Vec2, kFan> fan;
  for (std::size_t k = 0; k < kFan; ++k) {
    const double ang = 2.0 * std::numbers::pi * static_cast<double>(k) / kFan;
    fan[k] = Vec2(std::cos(ang), std::sin(ang));
  }
  std::stable_sort(fan.begin(), fan.end(),
                   [&](const Vec2& x, const Vec2& y) { return x.dot(ref) > y.dot(ref); });
  for (const Vec2& u : fan) cands[n_cands++] = u;
  return n_cands;
}

bool Coordinator::fleeDirection(const Input& in, int king, int i, Vec2& dir) const {
  const AgentState& K = in.agents[king];
  const AgentState& a = in.agents[i];
  Vec2 q(0.0, 0.0), t(0.0, 0.0);
  double s = 0.0;
  detail::polylineClosest(tube_, a.pos, &q, &t, &s);
  Vec2 away = unitOrZero(a.pos - K.pos);
  if (away.isZero()) away = t.isZero() ? Vec2(1.0, 0.0) : perpLeft(t);
  const bool ahead = s > 1e-9 && !t.isZero();
  const Vec2 ref = ahead ? t : away;  // the retreat direction
  std::array<Vec2, kFan + 3> cands;
  std::size_t sideways = 0;
  const std::size_t n_cands = fleeCandidates(in, i, q, t, ref, cands, sideways);
  // Across the path, the way must reach out of the tube: in a hall a little
  // narrower than that, a 1 m probe to one wall passed, the agent stopped
  // short of clearing the tube, the other side's probe passed next, and the
  // agent swung from side to side in front of the King (a 4-robot soak: 25 s,
  // the King stopped by its stop zone). Then only retreating along the path
  // clears it.
  const double req = K.radius + a.radius + params_.flee_margin;
  const auto clear_by = [&](const Vec2& u) {  // to req across the path, on u's side
    return std::max(params_.flee_step, req - (a.pos - q).dot(u));
  };

  // A direction is usable if its probe is free of walls and parked agents
  // and does not head back towards the King. First pass: also free of the
  // other agents; second pass: agents in the way are made to flee too
  // (inheritFlees) or stop the flee (guardMotions).
  auto usable = [&](std::size_t k, bool agents_too) {
    const Vec2& u = cands[k];
    const Vec2 to = a.pos + u * params_.flee_step;
    const core::Segment probe{a.pos, to};
    if (u.isZero() || u.dot(away) <= -0.5) return false;
    if (!moveClear(in.walls, a.pos, to, a.radius) || hitsParked(in, i, probe, a.radius)) return false;
    if (k < sideways && !moveClear(in.walls, a.pos, a.pos + u * clear_by(u), a.radius)) return false;
    if (!agents_too) return true;
    for (std::size_t j = 0; j < in.agents.size(); ++j) {
      const AgentState& b = in.agents[j];
      if (static_cast<int>(j) == i || static_cast<int>(j) == king || !b.active) continue;
      if (core::pointSegmentDistance(b.pos, probe) < a.radius + b.radius) return false;
    }
    return true;
  };
  for (const bool agents_too : {true, false}) {
    for (std::size_t k = 0; k < n_cands; ++k) {
      if (usable(k, agents_too)) {
        dir = cands[k];
        return true;
      }
    }
  }
  return false;
}

void Coordinator::inheritFlees(const Input& in, int king, std::span<core::CoordCommand> out,
                               StepReport& rep) {
  for (int round = 0; round < params_.inherit_rounds; ++round) {
    bool changed = false;
    for (std::size_t i = 0; i < in.agents.size(); ++i) {
      if (out[i].mode != core::CoordMode::kFlee) continue;
      const AgentState& a = in.agents[i];
      const Vec2 u = flee_dir_[i];
      const core::Segment probe{a.pos, a.pos + u * params_.flee_step};
      for (std::size_t j = 0; j < in.agents.size(); ++j) {
        const AgentState& b = in.agents[j];
        if (j == i || static_cast<int>(j) == king || !b.active || pushed_[j]) continue;
        if (out[j].mode == core::CoordMode::kFlee) continue;
        if (core::pointSegmentDistance(b.pos, probe) >= a.radius + b.radius + params_.contact_margin) {
          continue;
        }
        Vec2 v = u;
        const Vec2 to = b.pos + v * params_.flee_step;
        const bool straight = moveClear(in.walls, b.pos, to, b.radius) &&
                              !hitsParked(in, static_cast<int>(j), core::Segment{b.pos, to}, b.radius);
        if (!straight &&
            !fleeDirection(in, king, static_cast<int>(j), v)) {
          out[i] = hold(a, king);  // its way is blocked by an agent that cannot move
          --rep.fleeing;
          ++rep.holding;
          changed = true;
          break;
        }
        if (out[j].mode == core::CoordMode::kHold) --rep.holding;
        out[j] = core::CoordCommand{core::CoordMode::kFlee, b.pos + v * params_.flee_step, 0.0, king};
        flee_dir_[j] = v;
        ++rep.fleeing;
        ++rep.inherited;
        changed = true;
      }
    }
    if (!changed) break;
  }
}

}  // namespace pecman::coord

namespace pecman::coord {

Vec2 Coordinator::nextPosition(const Input& in, int i, const core::CoordCommand& c) const {
  const AgentState& a = in.agents[i];
  if (!a.active) return a.pos;
  switch (c.mode) {
    case core::CoordMode::kKing: return king_next_;
    case core::CoordMode::kPushed: return c.target;
    case core::CoordMode::kHold: return a.pos;
    case core::CoordMode::kFollow:  // the follower moves along its path (if any)
      return detail::alongPath(a.path, a.max_speed * in.dt, a.pos);
    case core::CoordMode::kFlee: {
      const Vec2 d = c.target - a.pos;
      const double step = a.max_speed * in.dt;
      return d.norm() <= step ? c.target : Vec2(a.pos + unitOrZero(d) * step);
    }
  }
  return a.pos;
}

void Coordinator::guardMotions(const Input& in, std::span<core::CoordCommand> out,
                               StepReport& rep) {
  const std::size_t n = in.agents.size();
  next_.resize(n);
  for (std::size_t i = 0; i < n; ++i) next_[i] = nextPosition(in, static_cast<int>(i), out[i]);
  // A fleeing (or, with guard_followers, following) agent whose next
  // position would overlap another agent's and close in on it holds instead;
  // repeat until nothing changes.
  for (std::size_t round = 0; round < n; ++round) {
    bool changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      const bool flee = out[i].mode == core::CoordMode::kFlee;
      const bool follow = out[i].mode == core::CoordMode::kFollow && params_.guard_followers;
      if (!in.agents[i].active || (!flee && !follow)) continue;
      const AgentState& a = in.agents[i];
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i) continue;
        const AgentState& b = in.agents[j];
        const double req = a.radius + b.radius;
        const double now = core::dist(a.pos, b.pos);
        const double next = core::dist(next_[i], next_[j]);
        if (next >= req || next >= now) continue;
        out[i] = core::CoordCommand{core::CoordMode::kHold, a.pos, 0.0, out[i].king};
        next_[i] = a.pos;
        if (flee) --rep.fleeing;
        ++rep.holding;
        ++rep.guarded;
        changed = true;
        break;
      }
    }
    if (!changed) break;
  }
}

}  // namespace pecman::coord
