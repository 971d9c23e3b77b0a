// The seven procedural floor plans of PECMAN Table I, cross-mode agents and
// the solvability check.
#include <cmath>

#include "tools/sim/layout.hpp"
#include "tools/sim/scenario.hpp"
#include "tools/sim/scenario_plans.hpp"

namespace pecman::sim {

using core::Vec2;

const std::vector<ScenarioSpec>& scenarioSpecs() {
  // name, size [m], walls, RRT* iterations, step [m], agents (Table I).
  static const std::vector<ScenarioSpec> specs = {
      {"building", 32, 41, 5000, 1.0, 4},     {"office", 32, 42, 5000, 1.0, 4},
      {"warehouse", 32, 28, 5000, 1.0, 4},    {"hospital", 96, 200, 30000, 1.5, 4},
      {"airport", 160, 250, 50000, 2.0, 4},   {"campus", 128, 300, 80000, 1.5, 4},
      {"university", 192, 400, 160000, 1.5, 4},
  };
  return specs;
}

const ScenarioSpec* findScenario(const std::string& name) {
  for (const ScenarioSpec& s : scenarioSpecs()) {
    if (name == s.name) return &s;
  }
  return nullptr;
}

namespace {

// Cross mode: agent i starts in a corner, its goal is the opposite corner.
// A corner point that is too close to a wall is moved inwards along the
// diagonal until it is free.
void crossMode(Scenario& s, int agents, double radius) {
  const double w = s.walls.bounds().width(), h = s.walls.bounds().height();
  const Vec2 corners[4] = {Vec2(2, 2), Vec2(w - 2, h - 2), Vec2(2, h - 2), Vec2(w - 2, 2)};
  const Vec2 centre(w / 2, h / 2);
  auto freeNear = [&](Vec2 p) {
    for (int k = 0; k < 200; ++k) {
      if (s.walls.pointClear(p, radius + 0.3)) return p;
      p += (centre - p).normalized() * 0.25;
    }
    return p;
  };
  s.starts.clear();
  s.goals.clear();
  const int opposite[4] = {1, 0, 3, 2};
  for (int i = 0; i < agents; ++i) {
    s.starts.push_back(freeNear(corners[i]));
    s.goals.push_back(freeNear(corners[opposite[i]]));
  }
}

}  // namespace

core::Result<Scenario> generateScenario(const std::string& name, std::uint64_t seed, int agents,
                                        double robot_radius) {
  const ScenarioSpec* spec = findScenario(name);
  if (!spec) {
    std::string names;
    for (const auto& s : scenarioSpecs()) names += std::string(names.empty() ? "" : ", ") + s.name;
    return core::makeError("unknown scenario '" + name + "': expected one of " + names);
  }
  if (agents < 1 || agents > spec->max_agents) {
    return core::makeError("scenario " + name + " supports 1.." + std::to_string(spec->max_agents) +
                           " agents, got " + std::to_string(agents));
  }
  core::Rng rng(seed * 0x9E3779B97F4A7C15ULL + 0xC0FFEE);
  for (int attempt = 0; attempt < 50; ++attempt) {
    Layout layout = buildPlan(*spec, rng);
    if (layout.count() != static_cast<std::size_t>(spec->walls)) continue;
    Scenario s;
    s.name = spec->name;
    s.walls = layout.toWallMap();
    s.iterations = spec->iterations;
    s.step = spec->step;
    crossMode(s, agents, robot_radius);
    bool ok = true;
    for (int i = 0; i < agents && ok; ++i) ok = reachable(s.walls, s.starts[i], s.goals[i], robot_radius);
    if (ok) return s;
  }
  return core::makeError("could not generate a solvable " + name + " layout for seed " +
                         std::to_string(seed));
}

}  // namespace pecman::sim
