// DecodeLimits: the largest incoming messages the conversions accept.
//
// Cyclone has already deserialised a sample when we see it; these limits stop
// a huge or hostile message from being copied into (and processed as) plain
// types: a grid of 2^32 x 2^32 cells, a million-pose path, metre values of
// 1e300. Exceeding a limit is an error naming the field, never a crash.
// Cyclone's own cap, Internal/MaxSampleSize in config/dds/cyclonedds-loopback.xml,
// is sized from these limits (the largest legitimate sample; docs/DDS.md):
// change both together (DdsMaxSampleSize.* checks the pair).
#pragma once

#include <cstddef>
#include <cstdint>

namespace pecman::msg {

struct DecodeLimits {
  std::uint64_t max_grid_cells = std::uint64_t{64} << 20;  ///< width*height (64 Mi cells = 64 MiB)
  double min_resolution = 1e-3;                            ///< [m/cell], grids finer than 1 mm rejected
  double max_resolution = 100.0;                           ///< [m/cell]
  std::size_t max_scan_ranges = std::size_t{1} << 16;      ///< LaserScan ranges / intensities
  std::size_t max_path_poses = std::size_t{1} << 16;       ///< nav_msgs/Path poses
  std::size_t max_obstacles = 4096;                        ///< ObstacleArray obstacles
  std::size_t max_walls = std::size_t{1} << 16;            ///< MapDelta walls
  std::size_t max_string_length = 1024;                    ///< frame ids, names, reasons [bytes]
  double max_abs_coordinate = 1e6;                         ///< |x|, |y| of any position [m]
  double max_abs_speed = 100.0;                            ///< velocities, twists [m/s, rad/s]
};

}  // namespace pecman::msg
