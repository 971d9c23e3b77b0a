#include "central/mapping/map_walls.hpp"

namespace pecman::mapping {

core::Result<core::WallMap> loadMapAsWalls(const std::string& yaml_path,
                                           const ExtractParams& params, double cell_size,
                                           std::vector<std::string>* warnings, core::OccupancyGrid* grid) {
  auto map = loadMap(yaml_path);
  if (!map) return map.error();
  if (warnings)
    warnings->insert(warnings->end(), map->yaml.warnings.begin(), map->yaml.warnings.end());
  auto walls = extractWalls(map->grid, params);
  if (!walls) return core::makeError(yaml_path + ": " + walls.error().message);
  auto wall_map = toWallMap(*walls, cell_size);
  if (!wall_map) return core::makeError(yaml_path + ": " + wall_map.error().message);
  if (grid) *grid = std::move(map->grid);
  return std::move(*wall_map);
}

}  // namespace pecman::mapping
