// Standoffs between followers: two following agents that stop each other
// (face to face in a doorway, each one the other's obstacle, beyond the
// King's flee radius) would wait for ever. The lower-priority one yields to
// the other exactly as it would to the King: it flees out of the other's
// path (fleeDirection with the other as "King"), holds once it is clear,
// and follows again when the other has passed.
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
  auto following = [&](std::size_t i) {
    return in.agents[i].active && static_cast<int>(i) != king && out[i].mode == core::CoordMode::kFollow;
  };
  // End yields: the other has passed (or stopped, or the King layer took
  // over either of them), or it has lasted too long.
  for (std::size_t i = 0; i < n; ++i) {
    if (yield_to_[i] < 0) continue;
    const int l = indexOf(in, yield_to_[i]);
    yield_s_[i] += in.dt;
    const bool over = l < 0 || !following(i) || !following(static_cast<std::size_t>(l)) ||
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
      if (!following(i) || !following(j) || yield_to_[i] >= 0 || yield_to_[j] >= 0) continue;
      if (stall_s_[i] < params_.standoff_s || stall_s_[j] < params_.standoff_s) continue;
      const AgentState& a = in.agents[i];
      const AgentState& b = in.agents[j];
      if (core::dist(a.pos, b.pos) >= params_.standoff_radius) continue;
      const double pa = priority(a), pb = priority(b);
      const bool a_leads = pa > pb || (pa == pb && a.id < b.id);
      yield_to_[a_leads ? j : i] = a_leads ? a.id : b.id;
      ++rep.standoffs;
    }
  }
  // Yield: out of the other's path, then hold (as near the King).
  for (std::size_t i = 0; i < n; ++i) {
    if (yield_to_[i] < 0) continue;
    const int l = indexOf(in, yield_to_[i]);
    const AgentState& a = in.agents[i];
    const AgentState& L = in.agents[l];
    buildTube(L);
    const double req = L.radius + a.radius + params_.flee_margin;
    const double d = detail::polylineClosest(tube_, a.pos, nullptr, nullptr, nullptr);
    Vec2 u;
    if (d < req && fleeDirection(in, l, static_cast<int>(i), u)) {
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
