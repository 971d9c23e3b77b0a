// Plain sensor/map structs (no DDS types): what the adapters convert ROS
// messages into. Frames and units follow ROS conventions (REP 103/105).
#pragma once

#include <cstdint>
#include <vector>

#include "shared/core/pose.hpp"

namespace pecman::core {

/// nav_msgs/OccupancyGrid without the header: cell (0,0) is the grid's
/// bottom-left corner at `origin`; row-major from there, x fastest.
/// Values: -1 unknown, 0..100 occupancy probability in percent.
struct OccupancyGrid {
  std::uint32_t width = 0;     ///< cells along x
  std::uint32_t height = 0;    ///< cells along y
  double resolution = 0.05;    ///< [m/cell]
  Pose2 origin;                ///< pose of the corner of cell (0,0) in the map frame
  std::vector<std::int8_t> data;
  std::int8_t at(std::uint32_t x, std::uint32_t y) const { return data[std::size_t{y} * width + x]; }
};

/// sensor_msgs/LaserScan without the header. ranges[i] is at angle
/// angle_min + i * angle_increment in the sensor frame; values outside
/// [range_min, range_max] (or non-finite) are "no return".
struct LaserScan {
  double angle_min = 0.0;        ///< [rad]
  double angle_increment = 0.0;  ///< [rad]
  double range_min = 0.0;        ///< [m]
  double range_max = 0.0;        ///< [m]
  std::vector<float> ranges;     ///< [m]
};

}  // namespace pecman::core
