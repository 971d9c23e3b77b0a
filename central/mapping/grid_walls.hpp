// Occupancy grid -> wall segments (OpenCV).
//
// Pipeline (see docs/MAPPING.md for pictures and the reasons):
//   1. wall cells: cells with value > occupied_above; with unknown_is_wall
//      also unknown cells that have a free 4-neighbour, and free cells on the
//      grid's edge (the outside of the grid counts as unknown, so an outline
//      that reaches the edge is closed there);
//   2. optional morphological closing (closing_cells) and thinning (thin);
//   3. cv::findContours (all contours, 8-connected) -> Ramer-Douglas-Peucker
//      with epsilon = tolerance (as cv::approxPolyDP) and a least-squares
//      refit of each edge (polyline.hpp) -> polygon edges. A one-cell blob
//      gives a zero-length segment (a point obstacle);
//   4. contour vertices are cell CENTRES, mapped through the grid origin
//      (with its yaw) and then `transform` into the planning frame;
//   5. duplicates are removed with dedupeWalls (wall_diff.hpp) at the same
//      tolerance: a wall one or two cells thick yields its two faces (or a
//      one-cell line its contour there and back), which collapse to one.
// Accuracy: every output point lies within `tolerance` of a wall cell's
// centre. Walls thicker than about 2 tolerances keep both faces.
//
// Frames and units: metres and radians; the grid's own frame is the map
// frame of OccupancyGrid::origin; outputs are in the planning frame
// (transform ∘ origin). Deterministic; not thread-safe per call (pure
// function: concurrent calls on different inputs are fine).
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
  /// Unknown cells next to free space are walls (faint-wall maps such as
  /// Willow, and SLAM maps where unexplored space must not be entered).
  bool unknown_is_wall = false;
  double occupied_above = 65.0;  ///< cell value > this is occupied (0..100 scale)
  double free_below = 19.6;      ///< 0 <= cell value < this is free
  int closing_cells = 0;         ///< closing with a (2k+1)^2 square, k cells; 0 = off
  bool thin = false;             ///< thin wall cells to 1-cell lines before tracing
  bool refit = true;             ///< least-squares refit of polygon edges (polyline.hpp)
  double max_angle = 0.35;       ///< [rad] duplicate faces must be this parallel
  /// Rigid transform from the grid's map frame into the shared planning frame
  /// (the per-robot SLAM-map alignment; identity by default).
  core::Pose2 transform;

  /// Errors name the field and what was expected.
  core::Result<void> validate() const;
};

struct ExtractStats {
  std::uint64_t wall_cells = 0;     ///< after closing/thinning
  std::uint64_t contours = 0;       ///< traced contours (after speckle removal)
  std::uint64_t raw_segments = 0;   ///< polygon edges before dedupe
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

/// The wall-cell mask of step 1 (1 = wall), in grid order (row 0 = bottom).
/// Empty if the grid is inconsistent.
std::vector<std::uint8_t> wallCells(const core::OccupancyGrid& grid, const ExtractParams& params);

/// Planning-frame position of cell (x, y)'s centre.
core::Vec2 cellCentre(const core::OccupancyGrid& grid, const core::Pose2& transform, double x,
                      double y);

/// A WallMap with the extracted bounds and segments.
core::Result<core::WallMap> toWallMap(const ExtractedWalls& walls, double cell_size = 1.0);

}  // namespace pecman::mapping
