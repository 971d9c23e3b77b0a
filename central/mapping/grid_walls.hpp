// Occupancy grid -> wall segments (OpenCV).
//
// Pipeline (see docs/MAPPING.md for pictures and the reasons):
//   1. a mask: by default the wall cells (value > occupied_above). With
//      unknown_is_wall the mask is FREE space (0 <= value < free_below)
//      instead: every non-free cell is then a wall, and tracing the boundary
//      of free space gives each free region one closed outline (tracing the
//      band of wall cells would give two faces per boundary, and removing the
//      duplicates can open gaps). The grid's outside counts as non-free, so an
//      outline that reaches the grid edge is closed along it;
//   2. optional morphological closing of the walls (closing_cells; an
//      opening of the free mask with unknown_is_wall) and thinning (thin,
//      default mode only);
//   3. cv::findContours (all contours, 8-connected) -> Ramer-Douglas-Peucker
//      with epsilon = tolerance (as cv::approxPolyDP) and a least-squares
//      refit of each edge (polyline.hpp) -> polygon edges. A one-cell blob
//      gives a zero-length segment (a point obstacle);
//   4. duplicates are removed with dedupeWalls (wall_diff.hpp): a wall one or
//      two cells thick yields its two faces (a one-cell line its contour there
//      and back), which collapse to one at the tolerance; with unknown_is_wall
//      only the two sides of one-cell-wide free strips (0.75 cells);
//   5. contour vertices are cell CENTRES (all of the above is done in cell
//      units), mapped through the grid origin (with its yaw) and then
//      `transform` into the planning frame.
// Accuracy: every output point lies within tolerance + 1 cell of a wall cell
// centre (with unknown_is_wall: of a free cell next to a non-free one), and
// every wall cell facing open space lies within 2 tolerances + 1 cell of an
// output segment (tests/unit/mapping check both). Walls thicker than about
// 2 tolerances keep both faces.
//
// Frames and units: metres and radians; the grid's own frame is the map
// frame of OccupancyGrid::origin; outputs are in the planning frame
// (transform ∘ origin). Deterministic; a pure function (concurrent calls on
// different inputs are fine).
#pragma once

#include <cstdint>
#include <vector>

#include "shared/core/geometry.hpp"
#include "shared/core/pose.hpp"
#include "shared/core/result.hpp"
#include "shared/core/sensor_types.hpp"
#include "shared/core/wall_map.hpp"

namespace pecman::mapping {

/// Largest grid accepted by extractWalls (cells).
inline constexpr std::uint64_t kMaxGridCells = std::uint64_t{256} << 20;

struct ExtractParams {
  /// [m] polyline tolerance (approxPolyDP epsilon) and duplicate-face
  /// tolerance; <= 0 means 1.5 cells.
  double tolerance = 0.0;
  /// [m] blobs of wall cells whose bounding-box diagonal is shorter than this
  /// are dropped (speckle removal); 0 keeps everything. Segments of kept blobs
  /// are never dropped, so outlines stay closed.
  double min_segment_length = 0.0;
  /// Everything that is not free is a wall: the outline of free space is
  /// traced (faint-wall maps such as Willow, and SLAM maps where unexplored
  /// space must not be entered).
  bool unknown_is_wall = false;
  double occupied_above = 65.0;  ///< cell value > this is occupied (0..100 scale)
  double free_below = 19.6;      ///< 0 <= cell value < this is free
  int closing_cells = 0;         ///< closing with a (2k+1)^2 square, k cells; 0 = off
  bool thin = false;             ///< thin wall cells to 1-cell lines (not with unknown_is_wall)
  bool refit = true;             ///< least-squares refit of polygon edges (polyline.hpp)
  double max_angle = 0.35;       ///< [rad] duplicate faces must be this parallel
  /// Rigid transform from the grid's map frame into the shared planning frame
  /// (the per-robot SLAM-map alignment; identity by default).
  core::Pose2 transform;

  /// Errors name the field and what was expected.
  core::Result<void> validate() const;
};

struct ExtractStats {
  std::uint64_t mask_cells =
      0;  ///< traced cells (walls; free with unknown_is_wall), after morphology
  std::uint64_t contours = 0;      ///< traced contours (after speckle removal)
  std::uint64_t raw_segments = 0;  ///< polygon edges before dedupe
};

struct ExtractedWalls {
  std::vector<core::Segment> segments;  ///< planning frame [m]
  core::Box bounds;                     ///< axis-aligned box around the transformed grid
  ExtractStats stats;
};

/// Extracts wall segments. Errors: inconsistent grid (data size != width *
/// height, zero size, too many cells), non-finite or non-positive resolution,
/// non-finite origin or transform, invalid params.
core::Result<ExtractedWalls> extractWalls(const core::OccupancyGrid& grid,
                                          const ExtractParams& params);

/// The wall cells (1 = wall), in grid order (row 0 = bottom): cells with
/// value > occupied_above, and with unknown_is_wall also the non-free cells
/// with a free 4-neighbour and the free cells on the grid edge (the cells
/// the free-space outline runs next to). Empty if the grid is inconsistent.
std::vector<std::uint8_t> wallCells(const core::OccupancyGrid& grid, const ExtractParams& params);

/// Planning-frame position of cell (x, y)'s centre.
core::Vec2 cellCentre(const core::OccupancyGrid& grid, const core::Pose2& transform, double x,
                      double y);

/// A WallMap with the extracted bounds and segments.
core::Result<core::WallMap> toWallMap(const ExtractedWalls& walls, double cell_size = 1.0);

}  // namespace pecman::mapping
