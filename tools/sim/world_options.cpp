#include "tools/sim/world_options.hpp"

#include "central/mapping/map_walls.hpp"
#include "shared/core/walls_io.hpp"
#include "tools/sim/corridor/king_layer.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace pecman::tools {
namespace {

std::vector<core::Vec2> pointList(CliArgs& a, const std::string& name) {
  std::vector<core::Vec2> out;
  // X,Y pairs separated by '/' (commas separate the coordinates).
  if (const auto text = a.text(name)) {
    const std::string& item = *text;
    std::size_t start = 0;
    while (start <= item.size()) {
      const auto slash = item.find('/', start);
      const std::string p = item.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
      char* end = nullptr;
      const double x = std::strtod(p.c_str(), &end);
      if (end == p.c_str() || *end != ',') throw CliError(name + " expects X,Y[/X,Y...], got '" + p + "'");
      const char* ys = end + 1;
      const double y = std::strtod(ys, &end);
      if (end == ys || *end != '\0' || !std::isfinite(x) || !std::isfinite(y)) {
        throw CliError(name + " expects X,Y[/X,Y...], got '" + p + "'");
      }
      out.emplace_back(x, y);
      if (slash == std::string::npos) break;
      start = slash + 1;
    }
  }
  return out;
}

// Two robots of radius r closer than 2 r would start (or end) inside each other.
void refuseOverlaps(const std::vector<core::Vec2>& points, const std::string& name, double radius) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (core::dist(points[i], points[j]) < 2.0 * radius) {
        throw CliError(name + ": agents " + std::to_string(j) + " and " + std::to_string(i) +
                       " are " + std::to_string(core::dist(points[i], points[j])) +
                       " m apart, closer than two robot radii (" + std::to_string(2.0 * radius) +
                       " m)");
      }
    }
  }
}

// A --map's walls, its occupied cells as solid (the walls are only the
// outlines of occupied regions, so robots must not be placed inside them) and
// its known-free cells (automatic starts and goals, pedestrians).
struct MapWorld {
  core::WallMap walls{core::Box{}};
  sim::MapCells cells;
};

MapWorld mapWorld(const WorldOptions& w) {
  mapping::ExtractParams ep;
  ep.unknown_is_wall = w.unknown_is_wall;
  std::vector<std::string> warnings;
  core::OccupancyGrid grid;
  auto m = mapping::loadMapAsWalls(w.map_yaml, ep, 1.0, &warnings, &grid);
  if (!m) throw CliError(m.error().message);
  for (const std::string& warn : warnings) std::fprintf(stderr, "warning: %s\n", warn.c_str());
  // p in the map frame (no --transform in run)
  return {std::move(m).value(), sim::mapCells(std::move(grid), ep.occupied_above, ep.free_below)};
}

}  // namespace

WorldOptions parseWorldOptions(CliArgs& a, bool require_seed) {
  WorldOptions w;
  w.scenario = a.text("--scenario", "");
  w.map_yaml = a.text("--map", "");
  w.walls_file = a.text("--walls", "");
  w.unknown_is_wall = a.flag("--unknown-is-wall");
  const int sources = !w.scenario.empty() + !w.map_yaml.empty() + !w.walls_file.empty();
  if (sources != 1) throw CliError("give exactly one of --scenario NAME, --map FILE.yaml, --walls FILE");
  const auto agents = a.integer("--agents", 1, 16);
  w.agents = agents ? static_cast<int>(*agents) : 4;
  w.config.pedestrians = static_cast<int>(a.integer("--pedestrians", 30, 0, 10000));
  const auto strategy = planner::parseStrategy(a.text("--strategy", "lazy-eager"));
  if (!strategy) throw CliError("--strategy: " + strategy.error().message);
  w.config.strategy = *strategy;
  const std::string mode = a.text("--mode", "shared");
  if (mode != "shared" && mode != "independent") {
    throw CliError("--mode expects shared or independent, got '" + mode + "'");
  }
  w.config.shared = mode == "shared";
  const auto seed = a.integer("--seed", 0, std::numeric_limits<long long>::max());
  if (!seed && require_seed) throw CliError("missing required option --seed K");
  w.seed = seed ? static_cast<std::uint64_t>(*seed) : 1;
  w.config.seed = w.seed;
  w.config.time_limit = a.number("--time-limit", w.config.time_limit);
  if (!(w.config.time_limit > 0.0) || w.config.time_limit > 1e6) throw CliError("--time-limit must be in (0, 1e6] s");
  w.starts = pointList(a, "--start");
  w.goals = pointList(a, "--goal");
  if (w.starts.size() != w.goals.size()) throw CliError("--start and --goal must list as many points");
  if (!w.starts.empty()) {  // one agent per start/goal pair
    if (agents && *agents != static_cast<long long>(w.starts.size())) {
      throw CliError("--agents " + std::to_string(*agents) + " but --start/--goal list " +
                     std::to_string(w.starts.size()) +
                     " agents (give one start and goal per agent)");
    }
    if (w.starts.size() > 16) throw CliError("--start/--goal: at most 16 agents");
    w.agents = static_cast<int>(w.starts.size());
    refuseOverlaps(w.starts, "--start", w.config.robot_radius);
    refuseOverlaps(w.goals, "--goal", w.config.robot_radius);
  }
  if (auto it = a.integer("--iterations", 10, 10'000'000)) w.iterations = static_cast<int>(*it);
  const std::string king = a.text("--king", "on");
  if (king != "on" && king != "off") throw CliError("--king expects on or off, got '" + king + "'");
  w.king = king == "on";
  return w;
}

sim::Scenario buildScenario(const WorldOptions& w) {
  const double r = w.config.robot_radius;
  if (!w.scenario.empty()) {
    if (!w.starts.empty()) throw CliError("--start/--goal apply to --map and --walls; scenarios use cross mode");
    auto s = sim::generateScenario(w.scenario, w.seed, w.agents, r);
    if (!s) throw CliError(s.error().message);
    if (w.iterations) s->iterations = *w.iterations;
    return std::move(s).value();
  }
  core::WallMap walls(core::Box{});
  std::string name;
  sim::MapCells cells;
  if (!w.walls_file.empty()) {
    auto m = core::loadWallsFile(w.walls_file);
    if (!m) throw CliError(m.error().message);
    walls = std::move(m).value();
    name = w.walls_file;
  } else {
    MapWorld m = mapWorld(w);
    walls = std::move(m.walls);
    cells = std::move(m.cells);
    name = w.map_yaml;
  }
  // Start/goal pairs must be connected for the planner: the flood fill uses
  // the planner's own clearance (as `pecman-sim plan` does) and never joins
  // two cells across a gap narrower than twice that (see FreeGrid). Found on
  // the Intel map: a goal behind a 1.05 m gap passed a radius-only check and
  // the planner could never reach it.
  auto s = sim::scenarioOnWalls(name, std::move(walls), w.agents, w.seed, w.starts, w.goals,
                                w.config.plannerClearance(), w.iterations, cells);
  if (!s) throw CliError(s.error().message);
  return std::move(s).value();
}

}  // namespace pecman::tools

namespace pecman::tools {

std::unique_ptr<sim::CorridorLayer> makeCorridorLayer(const WorldOptions& w) {
  if (!w.king) return nullptr;
  coord::Params p;
  p.seed = w.seed;
  auto layer = sim::corridor::KingLayer::create(p);
  if (!layer) throw CliError("King layer: " + layer.error().message);
  return std::move(layer).value();
}

}  // namespace pecman::tools
