// gridToWallMap: the robot's own occupancy grid as the "known static
// structure" for residual clustering, without OpenCV.
//
// Occupied cells (value >= occupied_threshold; -1 unknown and free cells are
// ignored) become short wall segments through the cell centres:
//  1. per row, every run of >= 2 consecutive occupied cells becomes one
//     horizontal segment (centre of the first to centre of the last cell);
//  2. per column, every run of occupied cells not covered by step 1 becomes
//     one vertical segment (a single isolated cell: a zero-length segment,
//     i.e. a point).
// An axis-aligned room outline therefore costs a handful of segments, a
// diagonal wall about one segment per cell. A LiDAR return on an occupied
// cell lies within resolution/sqrt(2) of its segment, so points on mapped
// walls are "explained" whenever perception.residual_distance exceeds about
// 0.71 x the map resolution (0.15 m vs 0.05 m cells by default).
//
// Cost: O(width x height) time, one byte per cell of scratch memory and the
// WallMap itself (this allocates: it runs on the perception thread once per
// received map, never on the control path). Pure: no clock, no I/O.
#pragma once

#include <cstddef>
#include <cstdint>

#include "shared/core/pose.hpp"
#include "shared/core/result.hpp"
#include "shared/core/wall_map.hpp"

namespace pecman::onboard::app {

struct GridWallParams {
  int occupied_threshold = 65;          ///< 1..100: cells >= this are walls (map_server default)
  std::uint32_t max_walls = 200000;     ///< more segments than this: the map is rejected
  double index_cell_size = 0.5;         ///< [m] WallMap spatial-index cell
  std::uint64_t max_cells = 16u << 20;  ///< width*height limit
};

/// A read-only view of nav_msgs/OccupancyGrid (row-major, x fastest, cell
/// (0,0) at `origin`, map frame).
struct GridView {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  double resolution = 0.05;  ///< [m/cell]
  core::Pose2 origin;
  const std::int8_t* data = nullptr;
  std::size_t size = 0;  ///< number of cells in data
};

struct GridWallStats {
  std::uint64_t occupied = 0;    ///< occupied cells
  std::uint32_t horizontal = 0;  ///< segments from row runs
  std::uint32_t vertical = 0;    ///< segments from column runs (incl. points)
};

/// Errors name the field: size mismatch, resolution, origin, too many cells
/// or segments.
core::Result<core::WallMap> gridToWallMap(const GridView& grid, const GridWallParams& p,
                                          GridWallStats* stats = nullptr);

}  // namespace pecman::onboard::app
