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

constexpr int kFan = 16;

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
  auto usable = [&](const Vec2& u) {
    const Vec2 to = a.pos + u * params_.flee_step;
    return !u.isZero() && u.dot(away) > -0.5 && moveClear(in.walls, a.pos, to, a.radius) &&
           !hitsParked(in, i, core::Segment{a.pos, to}, a.radius);
  };
  if (!t.isZero()) {
    // Left or right of the King's path: its own side first (hysteresis: the
    // side it chose last step while that stays usable).
    const Vec2 n = perpLeft(t);
    const Vec2& prev = flee_dir_[i];
    if (std::abs(prev.dot(n)) > 0.9 && usable(prev)) {
      dir = prev;
      return true;
    }
    const double c = core::cross(t, a.pos - q);
    double side = c >= 0.0 ? 1.0 : -1.0;
    if (std::abs(c) < 1e-6 && in.walls != nullptr) {
      const double l = in.walls->nearestWallDistance(a.pos + n * params_.flee_step, 10.0);
      const double r = in.walls->nearestWallDistance(a.pos - n * params_.flee_step, 10.0);
      side = l >= r ? 1.0 : -1.0;
    }
    for (const Vec2& u : {Vec2(side * n), Vec2(-side * n)}) {
      if (usable(u)) {
        dir = u;
        return true;
      }
    }
  }
  // The first direction that is not a wall, the most "away" first.
  std::array<Vec2, kFan> fan;
  for (int k = 0; k < kFan; ++k) {
    const double ang = 2.0 * std::numbers::pi * k / kFan;
    fan[static_cast<std::size_t>(k)] = Vec2(std::cos(ang), std::sin(ang));
  }
  std::stable_sort(fan.begin(), fan.end(),
                   [&](const Vec2& x, const Vec2& y) { return x.dot(ref) > y.dot(ref); });
  for (const Vec2& u : fan) {
    if (usable(u)) {
      dir = u;
      return true;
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
