#include "tools/sim/corridor/corridor_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "shared/core/rng.hpp"

namespace pecman::sim::corridor {

using core::Vec2;

core::Result<void> CorridorSpec::validate(int agents, double robot_radius) const {
  auto bad = [](const std::string& what) { return core::makeError("corridor scenario: " + what); };
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (agents < 2 || agents > 8) return bad("agents must be in 2..8, got " + std::to_string(agents));
  if (!positive(robot_radius)) return bad("robot radius must be > 0");
  if (!positive(corridor_width) || corridor_width <= 2.0 * robot_radius) {
    return bad("corridor_width must exceed the robot diameter");
  }
  if (!positive(corridor_length)) return bad("corridor_length must be > 0");
  if (!positive(room_height) || room_height < corridor_width + 2.0) {
    return bad("room_height must be at least corridor_width + 2 m");
  }
  if (!positive(room_depth) || room_depth < start_gap + goal_gap + 1.0) {
    return bad("room_depth must be at least start_gap + goal_gap + 1 m");
  }
  if (!positive(start_gap) || !positive(goal_gap)) return bad("start_gap and goal_gap must be > 0");
  if (!std::isfinite(jitter) || jitter < 0.0 || jitter > 0.5) return bad("jitter must be in 0..0.5 m");
  if (iterations < 10) return bad("iterations must be >= 10");
  if (!positive(step)) return bad("step must be > 0");
  return {};
}

namespace {

// Row y coordinates for m agents, evenly spaced over the room height.
std::vector<double> rows(int m, double height) {
  std::vector<double> y;
  const double margin = 2.0;
  for (int k = 0; k < m; ++k) {
    y.push_back(m == 1 ? height / 2 : margin + (height - 2 * margin) * k / (m - 1));
  }
  return y;
}

}  // namespace

core::Result<Scenario> makeCorridorScenario(const CorridorSpec& spec, int agents,
                                            std::uint64_t seed, double robot_radius) {
  if (auto ok = spec.validate(agents, robot_radius); !ok) return ok.error();
  const double D = spec.room_depth, L = spec.corridor_length, H = spec.room_height;
  const double X = 2 * D + L;
  const double y0 = (H - spec.corridor_width) / 2, y1 = (H + spec.corridor_width) / 2;
  Scenario s;
  s.name = "corridor";
  s.walls = core::WallMap(core::Box{Vec2(0, 0), Vec2(X, H)}, 0.5);
  const std::vector<core::Segment> walls = {
      {Vec2(0, 0), Vec2(X, 0)},       {Vec2(X, 0), Vec2(X, H)},       {Vec2(X, H), Vec2(0, H)},
      {Vec2(0, H), Vec2(0, 0)},       {Vec2(D, 0), Vec2(D, y0)},      {Vec2(D, y1), Vec2(D, H)},
      {Vec2(D + L, 0), Vec2(D + L, y0)}, {Vec2(D + L, y1), Vec2(D + L, H)},
      {Vec2(D, y0), Vec2(D + L, y0)}, {Vec2(D, y1), Vec2(D + L, y1)}};
  for (const auto& w : walls) {
    if (auto r = s.walls.addWall(w); !r) return r.error();
  }
  core::Rng rng(seed ^ 0xC022'1D02ULL);
  auto jit = [&] { return rng.uniform(-spec.jitter, spec.jitter); };
  const int left = (agents + 1) / 2;
  const int right = agents - left;
  // Left group: starts near the left mouth, goals near the right room's far wall.
  for (const auto& [count, from_left] : {std::pair{left, true}, std::pair{right, false}}) {
    const std::vector<double> ys = rows(count, H);
    std::vector<double> goal_ys = ys;
    for (std::size_t k = goal_ys.size(); k > 1; --k) std::swap(goal_ys[k - 1], goal_ys[rng.below(k)]);
    for (int k = 0; k < count; ++k) {
      // The middle row is nearest the mouth; outer rows stand a little back.
      const double back = 0.4 * std::abs(ys[k] - H / 2);
      const double sx = D - spec.start_gap - back;
      const double gx = spec.goal_gap;
      const Vec2 start = from_left ? Vec2(sx, ys[k]) : Vec2(X - sx, ys[k]);
      const Vec2 goal = from_left ? Vec2(X - gx, goal_ys[k]) : Vec2(gx, goal_ys[k]);
      s.starts.push_back(start + Vec2(jit(), jit()));
      s.goals.push_back(goal + Vec2(jit(), jit()));
    }
  }
  s.iterations = spec.iterations;
  s.step = spec.step;
  return s;
}

}  // namespace pecman::sim::corridor
