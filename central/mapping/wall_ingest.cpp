#include "central/mapping/wall_ingest.hpp"

namespace pecman::mapping {

core::Result<std::vector<core::Segment>> WallIngest::ingest(const core::OccupancyGrid& grid) {
  auto walls = extractWalls(grid, params_.extract);
  if (!walls) return walls.error();
  DiffParams dp = params_.diff;
  if (!(dp.tolerance > 0.0)) {
    const double extract_tol =
        params_.extract.tolerance > 0.0 ? params_.extract.tolerance : 1.5 * grid.resolution;
    dp.tolerance = dp.min_length = dp.overlap = 2.0 * extract_tol;
  }
  if (auto v = dp.validate(); !v) return v.error();
  std::vector<core::Segment> delta = diffWalls(known_, walls->segments, dp);
  known_.insert(known_.end(), delta.begin(), delta.end());
  return delta;
}

void WallIngest::addKnown(std::span<const core::Segment> walls) {
  known_.insert(known_.end(), walls.begin(), walls.end());
}

}  // namespace pecman::mapping
