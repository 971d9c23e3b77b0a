// Options shared by `pecman-sim run` and `pecman-sim campaign`: where the
// world comes from and how the agents are configured.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tools/sim/cli_args.hpp"
#include "tools/sim/simulation.hpp"

namespace pecman::tools {

struct WorldOptions {
  std::string scenario;               ///< Table I name (if set)
  std::string map_yaml;               ///< ROS map_server map (if set)
  std::string walls_file;             ///< walls text file (if set)
  bool unknown_is_wall = false;       ///< for --map
  int agents = 4;
  std::uint64_t seed = 1;
  std::vector<core::Vec2> starts, goals;
  std::optional<int> iterations;
  bool king = true;                   ///< Phase 4 (Global King) on
  sim::SimConfig config;
};

/// Reads --scenario/--map/--walls, --agents, --pedestrians, --strategy,
/// --mode, --seed, --time-limit, --start, --goal, --iterations,
/// --unknown-is-wall, --king on|off. Throws CliError naming the option on bad input.
WorldOptions parseWorldOptions(CliArgs& a, bool require_seed = true);
/// Generates or loads the scenario. Throws CliError naming the input.
sim::Scenario buildScenario(const WorldOptions& w);
/// The Phase 4 layer for these options (nullptr when --king off).
std::unique_ptr<sim::CorridorLayer> makeCorridorLayer(const WorldOptions& w);

}  // namespace pecman::tools
