// One call from a map_server map to a WallMap: what `pecman-sim --map` and
// tests need (loadMap + extractWalls + toWallMap).
#pragma once

#include <string>
#include <vector>

#include "central/mapping/grid_walls.hpp"
#include "central/mapping/map_loader.hpp"
#include "shared/core/wall_map.hpp"

namespace pecman::mapping {

/// The walls of the map_server map `yaml_path` in the planning frame of
/// `params.transform`, with the grid's bounds. `cell_size` is the WallMap
/// index resolution [m]. Errors name the YAML (or image) file. The YAML's
/// warnings (MapYaml::warnings: unknown keys) are appended to `warnings`;
/// `grid` (if given) receives the occupancy grid the walls came from.
core::Result<core::WallMap> loadMapAsWalls(const std::string& yaml_path,
                                           const ExtractParams& params = {}, double cell_size = 1.0,
                                           std::vector<std::string>* warnings = nullptr,
                                           core::OccupancyGrid* grid = nullptr);

}  // namespace pecman::mapping
