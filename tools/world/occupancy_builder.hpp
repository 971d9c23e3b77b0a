// OccupancyBuilder: one robot's "SLAM" map, built by ray casting from its
// scans, in the robot's own map frame "<robot>/map".
//
// Grid: nav_msgs/OccupancyGrid layout (shared/core/sensor_types.hpp): cell
// (0,0) is the bottom-left corner at `origin` (yaw 0 in "<robot>/map", as
// Cartographer publishes), row-major, x fastest; values -1 unknown, 0 free,
// 100 occupied. The grid covers the world's bounds as seen from the robot's
// frame (frameBounds) from the start, so it never grows or moves.
//
// Update rule per ray (insertRay): every cell the ray crosses before its end
// cell becomes free unless it is already occupied; the end cell becomes
// occupied if the ray hit a wall (`hit`), and is left alone otherwise (a
// pedestrian or robot, or the end of a ray without a return: then the end
// cell is free too, see insertRay). Occupied cells never turn free: walls
// are static in this world, and grazing rays would otherwise erase them.
// Cost: O(cells crossed) per ray (incremental; no full-grid pass), dirty
// flag set when any cell value changed. Single-threaded.
#pragma once

#include <cstdint>

#include "shared/core/geometry.hpp"
#include "shared/core/pose.hpp"
#include "shared/core/sensor_types.hpp"

namespace pecman::world {

enum class RayEnd : std::uint8_t {
  kWall,     ///< hit a wall: end cell occupied
  kBody,     ///< hit a pedestrian or robot: end cell unchanged
  kNoReturn, ///< nothing within range: the whole ray including its end is free
};

class OccupancyBuilder {
 public:
  static constexpr std::int8_t kUnknown = -1;
  static constexpr std::int8_t kFree = 0;
  static constexpr std::int8_t kOccupied = 100;
  /// Largest grid accepted (cells); bigger bounds get an error from create().
  static constexpr std::uint64_t kMaxCells = std::uint64_t{64} << 20;

  /// Axis-aligned box in the frame `frame_in_world` (T_i: the frame's pose
  /// in the world) that contains `world_box`, grown by `margin` [m].
  static core::Box frameBounds(const core::Box& world_box, const core::Pose2& frame_in_world, double margin);

  /// A grid of all-unknown cells over `bounds` (in the grid's frame).
  /// Preconditions (checked by the caller's config validation): resolution > 0,
  /// finite bounds; the cell count is clamped to kMaxCells by shrinking.
  OccupancyBuilder(const core::Box& bounds, double resolution);

  /// Casts one ray from `from` to `to` (both in the grid's frame); parts
  /// outside the grid are ignored.
  void insertRay(const core::Vec2& from, const core::Vec2& to, RayEnd end);

  const core::OccupancyGrid& grid() const { return grid_; }
  bool dirty() const { return dirty_; }
  void clearDirty() { dirty_ = false; }
  std::uint64_t knownCells() const { return known_; }
  std::uint64_t occupiedCells() const { return occupied_; }
  /// Cell containing p, or false if outside.
  bool cellOf(const core::Vec2& p, std::uint32_t& cx, std::uint32_t& cy) const;

 private:
  void set(std::size_t index, std::int8_t value);

  core::OccupancyGrid grid_;
  bool dirty_ = false;
  std::uint64_t known_ = 0;
  std::uint64_t occupied_ = 0;
};

}  // namespace pecman::world
