// Standoffs: two robots that stop each other (face to face in a doorway,
// each one inside the other's stop zone) would wait for ever when neither
// is told to move: two followers beyond the King's flee radius, or the King
// and an agent that holds just outside the King's path tube but still
// inside the King's stop zone. The one that yields (the follower with the
// lower priority; never the King) flees out of the other's path and to
// standoff_radius from it (fleeDirection with the other as "King"), holds
// then, and is released when the other has passed.
#include <cmath>

#include "central/coord/coordinator.hpp"
#include "central/coord/geometry_util.hpp"

namespace pecman::coord {

int Coordinator::indexOf(const Input& in, int id) const {
  for (std::size_t i = 0; i < in.agents.size(); ++i) {
    if (in.agents[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

void Coordinator::resolveStandoffs(const Input& in, int king, std::span<core::CoordCommand> out,
                                   StepReport& rep) {
  const std::size_t n = in.agents.size();
  for (std::size_t i = 0; i < n; ++i) {
    const AgentState& a = in.agents[i];
    const bool stalled = a.active && a.vel.norm() < params_.stall_speed;
    stall_s_[i] = stalled ? stall_s_[i] + in.dt : 0.0;
  }
  if (params_.standoff_s <= 0.0) return;
  // Who can be in a standoff: the King (moving or waiting), followers, and
  // agents the King layer told to hold; not pushed or fleeing agents.
  auto eligible = [&](std::size_t i) {
    if (!in.agents[i].active) return false;
    const core::CoordMode m = out[i].mode;
    if (static_cast<int>(i) == king) return m == core::CoordMode::kKing || m == core::CoordMode::kHold;
    return m == core::CoordMode::kFollow || m == core::CoordMode::kHold;
  };
  // End yields: the other has passed (or stopped, or the King layer took
  // over either of them), or it has lasted too long.
  for (std::size_t i = 0; i < n; ++i) {
    if (yield_to_[i] < 0) continue;
    const int l = indexOf(in, yield_to_[i]);
    yield_s_[i] += in.dt;
    const bool over = l < 0 || !eligible(i) || !eligible(static_cast<std::size_t>(l)) ||
                      core::dist(in.agents[i].pos, in.agents[l].pos) > 2.0 * params_.standoff_radius ||
                      yield_s_[i] > params_.standoff_max_s;
    if (over) {
      yield_to_[i] = -1;
      yield_s_[i] = 0.0;
      stall_s_[i] = 0.0;  // a fresh standoff needs standoff_s again
    }
  }
  // New standoffs: close, both stalled long enough, neither yielding yet.
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!eligible(i) || !eligible(j) || yield_to_[i] >= 0 || yield_to_[j] >= 0) continue;
      if (stall_s_[i] < params_.standoff_s || stall_s_[j] < params_.standoff_s) continue;
      const AgentState& a = in.agents[i];
      const AgentState& b = in.agents[j];
      if (core::dist(a.pos, b.pos) >= params_.standoff_radius) continue;
      if (static_cast<int>(i) != king && static_cast<int>(j) != king &&
          out[i].mode != core::CoordMode::kFollow && out[j].mode != core::CoordMode::kFollow) {
        continue;  // two agents the King layer holds: the King's passing releases them
      }
      const double pa = priority(a), pb = priority(b);
      const bool a_leads = static_cast<int>(i) == king ||
                           (static_cast<int>(j) != king && (pa > pb || (pa == pb && a.id < b.id)));
      yield_to_[a_leads ? j : i] = a_leads ? a.id : b.id;
      ++rep.standoffs;
    }
  }
  // Yield: out of the other's path and to standoff_radius from it, then hold.
  for (std::size_t i = 0; i < n; ++i) {
    if (yield_to_[i] < 0) continue;
    const int l = indexOf(in, yield_to_[i]);
    const AgentState& a = in.agents[i];
    const AgentState& L = in.agents[l];
    buildTube(L);
    const double req = L.radius + a.radius + params_.flee_margin;
    const double d = detail::polylineClosest(tube_, a.pos, nullptr, nullptr, nullptr);
    const bool in_the_way = d < req || core::dist(a.pos, L.pos) < params_.standoff_radius;
    Vec2 u;
    if (in_the_way && fleeDirection(in, l, static_cast<int>(i), u)) {
      out[i] = core::CoordCommand{core::CoordMode::kFlee, a.pos + u * params_.flee_step, 0.0, king};
      flee_dir_[i] = u;
      ++rep.fleeing;
    } else {
      out[i] = core::CoordCommand{core::CoordMode::kHold, a.pos, 0.0, king};
      ++rep.holding;
    }
    ++rep.yielding;
  }
}

}  // namespace pecman::coord
