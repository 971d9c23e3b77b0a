// Scenarios: the worlds the simulator runs (PECMAN Table I and real maps).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "shared/core/result.hpp"
#include "shared/core/sensor_types.hpp"
#include "shared/core/wall_map.hpp"

namespace pecman::sim {

struct Scenario {
  std::string name;                 ///< "building", ..., or the map file name
  core::WallMap walls{core::Box{}}; ///< the true map (unknown to the agents at start)
  std::vector<core::Vec2> starts;   ///< per agent
  std::vector<core::Vec2> goals;    ///< per agent
  int iterations = 5000;            ///< RRT* iterations per agent tree (Table I)
  double step = 1.0;                ///< RRT* steering step [m]
  /// Where pedestrians may walk (spawn and waypoints): on a real map its
  /// known-free cells; empty for the procedural plans and walls files
  /// (anywhere inside the bounds, away from walls).
  std::function<bool(core::Vec2)> walkable;
};

/// The seven procedural floor plans of Table I.
struct ScenarioSpec {
  const char* name;
  double size;      ///< square side [m]
  int walls;        ///< exact wall count
  int iterations;   ///< RRT* iterations
  double step;      ///< RRT* step [m]
  int max_agents;   ///< agents supported in cross mode
};
const std::vector<ScenarioSpec>& scenarioSpecs();
const ScenarioSpec* findScenario(const std::string& name);

/// Generates scenario `name` from `seed` in cross mode with `agents` agents
/// (1..max_agents): agents start at corners and go to the opposite corners. The
/// result always has exactly the table's wall count and is solvable for
/// every agent (checked; another layout is drawn if not).
core::Result<Scenario> generateScenario(const std::string& name, std::uint64_t seed, int agents,
                                        double robot_radius = 0.5);

/// True if `to` is reachable from `from` for a disc of `radius` (grid flood
/// fill at `resolution` over the map's walls).
bool reachable(const core::WallMap& map, core::Vec2 from, core::Vec2 to, double radius,
               double resolution = 0.25);

/// True where a point lies in solid material (e.g. an occupied map cell).
using SolidFn = std::function<bool(core::Vec2)>;

/// What a real map says about the space between its wall outlines (points
/// in the grid's own frame; empty predicates: a walls file, no such cells).
struct MapCells {
  /// Inside an occupied region: cell value > occupied_above (outside the
  /// grid nothing is solid). Walls extracted from a map are only the
  /// outlines of its occupied regions: this is their inside.
  SolidFn solid;
  /// Known free: 0 <= cell value < free_below (outside the grid nothing is).
  /// Unknown space around a SLAM map is not: no robot or pedestrian is
  /// placed there.
  SolidFn known_free;
};
MapCells mapCells(core::OccupancyGrid grid, double occupied_above, double free_below);

/// A scenario on given walls (a walls file or a converted real map): uses the
/// given starts/goals, or picks `agents` start/goal pairs automatically in
/// free space, far apart and mutually reachable. Free space is what keeps
/// `robot_radius` from every wall and is not `cells.solid` (walls are
/// outlines: the inside of a thick occupied blob has none); automatic pairs
/// also lie in, and connect through, `cells.known_free` (given starts and
/// goals need not). The scenario's `walkable` is `cells.known_free`.
core::Result<Scenario> scenarioOnWalls(std::string name, core::WallMap walls, int agents,
                                       std::uint64_t seed, const std::vector<core::Vec2>& starts,
                                       const std::vector<core::Vec2>& goals, double robot_radius,
                                       std::optional<int> iterations = std::nullopt,
                                       const MapCells& cells = {});

}  // namespace pecman::sim
