// Internal to pecman::mapping: the wall-cell mask (step 1 of grid_walls.hpp).
#pragma once

#include <cstdint>

#include "central/mapping/grid_walls.hpp"

namespace pecman::mapping {

/// Half-open cell box [x0, x1) x [y0, y1); empty when x1 <= x0.
struct CellBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
};

/// width/height > 0, data size matches, at most kMaxGridCells.
bool gridConsistent(const core::OccupancyGrid& g);

/// Writes 255 (wall) / 0 into mask (width * height bytes, grid order) and
/// returns the bounding box of the wall cells. The grid must be consistent.
CellBox fillWallMask(const core::OccupancyGrid& g, const ExtractParams& p, std::uint8_t* mask);

/// Writes 255 (free) / 0 into mask and returns the bounding box of the free
/// cells (what unknown_is_wall traces).
CellBox fillFreeMask(const core::OccupancyGrid& g, const ExtractParams& p, std::uint8_t* mask);

/// Bounding box of the non-zero bytes of a w x h mask.
CellBox boundingBox(const std::uint8_t* mask, std::size_t w, std::size_t h);

}  // namespace pecman::mapping
