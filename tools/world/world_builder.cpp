#include "tools/world/world_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "central/mapping/map_walls.hpp"
#include "shared/core/walls_io.hpp"
#include "tools/sim/scenario.hpp"

namespace pecman::world {
namespace {

std::string xy(const core::Vec2& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f)", p.x(), p.y());
  return buf;
}

// Automatic start/goal pairs of the source (may be empty).
core::Result<sim::Scenario> automatic(const WorldConfig& c, core::WallMap walls, bool need_auto,
                                      const sim::MapCells& cells) {
  const int n = static_cast<int>(c.robots.size());
  const double r = std::max_element(c.robots.begin(), c.robots.end(), [](const auto& a, const auto& b) {
                     return a.radius < b.radius;
                   })->radius;
  if (!c.world.scenario.empty()) {
    if (need_auto && n > 4) {
      return core::makeError(c.source + ": world.scenario gives starts for at most 4 robots; give robots[i].start");
    }
    auto s = sim::generateScenario(c.world.scenario, c.world.seed, std::clamp(n, 2, 4), r);
    if (!s) return core::makeError(c.source + ": world.scenario: " + s.error().message);
    return s;
  }
  const std::string name = c.world.walls_file.empty() ? c.world.map_yaml : c.world.walls_file;
  if (!need_auto) {
    sim::Scenario s;
    s.name = name;
    s.walls = std::move(walls);
    return s;
  }
  const double keep = std::max(r, c.world.start_clearance);
  auto s = sim::scenarioOnWalls(name, std::move(walls), n, c.world.seed, {}, {}, keep, std::nullopt, cells);
  if (!s) return core::makeError(c.source + ": automatic robot starts on " + name + ": " + s.error().message);
  return s;
}

// The walls of world.walls / world.map; for a map also its occupied cells as
// solid (the walls are only their outlines: no robot starts inside them) and
// its known-free cells (automatic starts and pedestrians stay in them).
core::Result<core::WallMap> loadWalls(const WorldConfig& c, std::vector<std::string>& warnings,
                                      sim::MapCells& cells) {
  if (!c.world.walls_file.empty()) {
    auto m = core::loadWallsFile(c.world.walls_file);
    if (!m) return core::makeError(c.source + ": world.walls: " + m.error().message);
    return m;
  }
  mapping::ExtractParams ep;
  ep.unknown_is_wall = c.world.unknown_is_wall;
  core::OccupancyGrid grid;
  auto m = mapping::loadMapAsWalls(c.world.map_yaml, ep, 1.0, &warnings, &grid);
  if (!m) return core::makeError(c.source + ": world.map: " + m.error().message);
  cells = sim::mapCells(std::move(grid), ep.occupied_above, ep.free_below);
  return m;
}

core::Result<void> checkStarts(const WorldConfig& c, const BuiltWorld& w, const sim::SolidFn& solid) {
  for (std::size_t i = 0; i < c.robots.size(); ++i) {
    const std::string key = c.source + ": robots[" + std::to_string(i) + "].start";
    const core::Vec2 p = w.starts[i].position();
    const double r = c.robots[i].radius;
    if (!w.walls.bounds().contains(p, -r)) {
      return core::makeError(key + " " + xy(p) + " is not inside the world bounds by the robot radius " +
                             std::to_string(r) + " m");
    }
    if (!w.walls.pointClear(p, r)) {
      return core::makeError(key + " " + xy(p) + " lies in or within the robot radius of a wall");
    }
    if (solid && solid(p)) return core::makeError(key + " " + xy(p) + " lies inside an occupied cell of the map");
    for (std::size_t j = 0; j < i; ++j) {
      if (core::dist(p, w.starts[j].position()) < r + c.robots[j].radius) {
        return core::makeError(key + " " + xy(p) + " overlaps robots[" + std::to_string(j) + "] (" +
                               c.robots[j].name + ")");
      }
    }
  }
  return {};
}

}  // namespace

core::Result<BuiltWorld> buildWorld(const WorldConfig& c) {
  if (c.robots.empty()) return core::makeError(c.source + ": robots: expected at least one robot");
  const bool need_auto = std::any_of(c.robots.begin(), c.robots.end(), [](const auto& r) { return !r.start; });
  core::WallMap walls{core::Box{}};
  std::vector<std::string> warnings;
  sim::MapCells cells;
  if (c.world.scenario.empty()) {
    auto m = loadWalls(c, warnings, cells);
    if (!m) return m.error();
    walls = std::move(m).value();
  }
  auto s = automatic(c, std::move(walls), need_auto, cells);
  if (!s) return s.error();
  BuiltWorld w;
  w.warnings = std::move(warnings);
  w.name = s->name;
  w.walls = std::move(s->walls);
  w.walkable = cells.known_free;
  for (std::size_t i = 0; i < c.robots.size(); ++i) {
    const RobotParams& r = c.robots[i];
    std::optional<core::Vec2> goal = r.goal;
    core::Pose2 start;
    if (r.start) {
      start = *r.start;
    } else {
      if (i >= s->starts.size()) {
        return core::makeError(c.source + ": robots[" + std::to_string(i) + "].start: missing and " + w.name +
                               " has no automatic start for it");
      }
      start.x = s->starts[i].x();
      start.y = s->starts[i].y();
      if (!goal && i < s->goals.size()) goal = s->goals[i];
      if (goal) start.yaw = std::atan2(goal->y() - start.y, goal->x() - start.x);
    }
    w.starts.push_back(start);
    w.goals.push_back(goal);
  }
  if (auto ok = checkStarts(c, w, cells.solid); !ok) return ok.error();
  return w;
}

}  // namespace pecman::world
