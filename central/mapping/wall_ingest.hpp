// WallIngest: the central server's per-robot map ingest. Each call takes the
// robot's latest SLAM occupancy grid (the whole, growing map), extracts its
// walls in the shared planning frame and returns only the wall portions not
// returned before (the map delta), so repeated grids of a growing map yield
// only what is new.
//
// Thread safety: none (one ingest thread owns each instance). Deterministic:
// the same sequence of grids gives the same deltas.
#pragma once

#include <span>
#include <vector>

#include "central/mapping/grid_walls.hpp"
#include "central/mapping/wall_diff.hpp"

namespace pecman::mapping {

struct IngestParams {
  ExtractParams extract;  ///< includes the robot's SLAM-map -> planning-frame transform
  /// Coverage test against known walls. tolerance <= 0 (the default) means
  /// twice the extraction tolerance, with min_length = overlap = tolerance:
  /// re-extracting a grown map moves faces by about a cell and polyline
  /// vertices by up to the extraction tolerance.
  DiffParams diff{0.0, 0.35, 0.0, 0.0};
};

class WallIngest {
 public:
  explicit WallIngest(const IngestParams& params) : params_(params) {}

  /// The new wall portions of `grid`; they become known. Errors: those of
  /// extractWalls and DiffParams::validate (nothing becomes known then).
  core::Result<std::vector<core::Segment>> ingest(const core::OccupancyGrid& grid);

  /// Marks walls as known without returning them (e.g. a prior map).
  void addKnown(std::span<const core::Segment> walls);

  /// Everything returned or added so far, in order.
  const std::vector<core::Segment>& known() const { return known_; }

 private:
  IngestParams params_;
  std::vector<core::Segment> known_;
};

}  // namespace pecman::mapping
