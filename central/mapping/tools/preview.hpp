// Preview images for pecman-map2walls and docs/MAPPING.md: the map image (or
// the occupancy grid: white free, grey unknown, black occupied) with the
// extracted walls drawn over it in red, as PNG bytes.
#pragma once

#include <cstdint>
#include <vector>

#include "central/mapping/map_image.hpp"
#include "shared/core/geometry.hpp"
#include "shared/core/pose.hpp"
#include "shared/core/result.hpp"
#include "shared/core/sensor_types.hpp"

namespace pecman::mapping::tools {

struct PreviewParams {
  int max_side = 1200;    ///< the longer image side [px]; small maps are enlarged up to 3x
  core::Pose2 transform;  ///< the transform the walls were extracted with
  /// The map's own image as background (shows faint walls the thresholds
  /// miss); nullptr: the grid's cell values. Must match the grid's size.
  const MapImage* image = nullptr;
};

/// PNG bytes of the preview, oriented like the map image (row 0 at the top).
/// `walls` are in the planning frame (transform ∘ grid.origin).
core::Result<std::vector<std::uint8_t>> renderPreview(const core::OccupancyGrid& grid,
                                                      const std::vector<core::Segment>& walls,
                                                      const PreviewParams& params);

}  // namespace pecman::mapping::tools
