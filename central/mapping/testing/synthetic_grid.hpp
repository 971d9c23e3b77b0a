// Synthetic occupancy grids with known geometry, for tests and benchmarks
// (test-only library pecman::mapping_testing). Cell values follow
// OccupancyGrid: 100 occupied, 0 free, -1 unknown. Coordinates are cell
// indices (x right, y up, row 0 at the bottom); rectangles are half-open
// [x0, x1) x [y0, y1) and are clipped to the grid.
#pragma once

#include <cstdint>

#include "shared/core/pose.hpp"
#include "shared/core/sensor_types.hpp"

namespace pecman::mapping::testing {

/// A width x height grid filled with `value`.
core::OccupancyGrid makeGrid(std::uint32_t width, std::uint32_t height, double resolution,
                             std::int8_t value, const core::Pose2& origin = {});

void fillRect(core::OccupancyGrid& g, int x0, int y0, int x1, int y1, std::int8_t value);

/// The outline of [x0, x1) x [y0, y1), `thickness` cells thick, inside the box.
void drawRoom(core::OccupancyGrid& g, int x0, int y0, int x1, int y1, int thickness,
              std::int8_t value = 100);

/// A thick digital line between cell centres (a square brush of `thickness`).
void drawLine(core::OccupancyGrid& g, int x0, int y0, int x1, int y1, int thickness,
              std::int8_t value = 100);

struct BuildingParams {
  std::uint32_t size = 4000;  ///< cells per side
  double resolution = 0.05;   ///< [m/cell]
  int room = 120;             ///< room pitch [cells]
  int wall = 3;               ///< wall thickness [cells]
  int door = 20;              ///< door width [cells]
  int margin = 100;           ///< unknown border around the building [cells]
  double clutter = 0.5;       ///< expected furniture boxes per room
  double speckle = 1e-4;      ///< probability of an isolated occupied cell in free space
  double roughness = 0.02;    ///< probability of an extra occupied cell along wall faces
  std::uint64_t seed = 1;
};

/// A building-like SLAM map: a grid of rooms with doors, some diagonal walls,
/// furniture, speckle noise and ragged wall faces, unknown outside.
core::OccupancyGrid makeBuilding(const BuildingParams& p);

}  // namespace pecman::mapping::testing
