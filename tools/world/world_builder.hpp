// Builds the true world of a WorldConfig: the walls (a pecman-sim Table I
// scenario, a walls file or a map_server map) and each robot's start pose
// and goal in the world frame "map".
//
// A robot without `start` takes the source's automatic start: for a
// scenario, pecman-sim's cross mode (corners, at most 4 robots); for a walls
// file or map, pecman-sim's automatic far-apart pairs. Such a robot also
// takes the matching goal unless it has its own; its yaw faces the goal.
// Every start must lie inside the bounds, clear of walls by the robot's
// radius and not overlap another robot: errors name robots[i].start.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "shared/core/pose.hpp"
#include "shared/core/result.hpp"
#include "shared/core/wall_map.hpp"
#include "tools/sim/scenario.hpp"
#include "tools/world/world_config.hpp"

namespace pecman::world {

struct BuiltWorld {
  std::string name;                          ///< scenario name or file
  core::WallMap walls{core::Box{}};
  std::vector<core::Pose2> starts;           ///< per robot, world frame
  std::vector<std::optional<core::Vec2>> goals;
  std::vector<std::string> warnings;  ///< e.g. unknown keys of world.map's YAML
  sim::SolidFn walkable;              ///< world.map's known-free cells (pedestrians); empty otherwise
};

core::Result<BuiltWorld> buildWorld(const WorldConfig& config);

}  // namespace pecman::world
