// Simulated 2-D LiDAR: ray casting against the true walls and the discs of
// pedestrians and other robots (all occlude). Pure; the noise generator is
// passed in.
//
// Scan layout (sensor_msgs/LaserScan in "<robot>/base_link", sensor at the
// robot's centre): ray k is at angle angle_min + k * angle_increment with
// angle_min = -pi and angle_increment = 2 pi / rays (so the last ray is at
// pi - increment). ranges[k]: the measured distance [m], +inf when nothing is
// within range_max ("no return", REP 117), -inf for a body closer than
// range_min. Measured = true distance + N(0, noise_sigma), clamped into
// [range_min, range_max].
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "shared/core/geometry.hpp"
#include "shared/core/pose.hpp"
#include "shared/core/rng.hpp"
#include "shared/core/wall_map.hpp"
#include "tools/world/occupancy_builder.hpp"
#include "tools/world/world_config.hpp"

namespace pecman::world {

/// One scan: measured ranges and what each ray ended on.
struct ScanBuffer {
  std::vector<float> ranges;     ///< [m] as published
  std::vector<RayEnd> ends;      ///< kWall, kBody or kNoReturn per ray
  std::vector<float> grid_range; ///< [m] the end used for the grid (finite; range_max for no return)
  double angle_min = 0.0;
  double angle_increment = 0.0;
};

/// Casts params.rays rays from `sensor` (world frame) and fills `out`
/// (resized once; later calls with the same ray count do not allocate).
/// `bodies` are the discs that occlude (the scanning robot's own disc must
/// not be among them). `noise` may be nullptr (exact ranges).
void castScan(const core::WallMap& walls, const core::Pose2& sensor, std::span<const core::Circle> bodies,
              const LidarParams& params, core::Rng* noise, ScanBuffer& out);

/// Inserts every ray of `scan` into the grid. `sensor_in_grid` is the
/// sensor's pose in the grid's frame (for robot i: T_i^-1 composed with the
/// world pose the scan was cast from). Rays keep their angles and lengths
/// (the transform is rigid), so the grid sees exactly what the scan saw.
void insertScan(OccupancyBuilder& grid, const ScanBuffer& scan, const core::Pose2& sensor_in_grid);

}  // namespace pecman::world
