// WallMap: static wall segments inside a bounding box with a uniform-grid
// spatial index.
//
// Walls are only ever added (a discovered wall never disappears); each wall
// keeps its insertion index for ever, so an index is also an "epoch": code
// that has checked something against walls [0, k) can later check only
// walls [k, size()). Queries are const and do not mutate anything, so a
// WallMap may be read from several threads as long as nobody adds walls.
//
// Units: metres, in the map's frame. A query "clear with radius r" means
// every point of the query keeps a distance >= r from every wall (for r = 0:
// touches no wall).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "shared/core/geometry.hpp"
#include "shared/core/result.hpp"

namespace pecman::core {

class WallMap {
 public:
  /// Upper bound on grid cells; large bounds get coarser cells instead of
  /// unbounded memory.
  static constexpr std::size_t kMaxCells = std::size_t{4} << 20;

  /// `bounds` must have positive, finite width and height (checked by the
  /// loaders; a degenerate box is widened to 1 mm here). `cell_size` is the
  /// requested grid resolution in metres.
  explicit WallMap(const Box& bounds, double cell_size = 1.0);

  const Box& bounds() const { return bounds_; }
  double cellSize() const { return cell_; }
  std::size_t size() const { return walls_.size(); }
  bool empty() const { return walls_.empty(); }
  const std::vector<Segment>& walls() const { return walls_; }
  const Segment& wall(std::size_t i) const { return walls_[i]; }

  /// Adds a wall and returns its index. Errors: a non-finite endpoint, or an
  /// endpoint outside the bounds (beyond 1e-6 m).
  Result<std::uint32_t> addWall(const Segment& s);

  /// True if the segment a-b keeps distance >= radius from every wall with an
  /// index >= first_wall.
  bool segmentClear(const Vec2& a, const Vec2& b, double radius,
                    std::uint32_t first_wall = 0) const;
  /// True if p keeps distance >= radius from every wall.
  bool pointClear(const Vec2& p, double radius) const;
  /// Distance from p to the nearest wall, or max_range if none is closer.
  double nearestWallDistance(const Vec2& p,
                             double max_range = std::numeric_limits<double>::infinity()) const;

  struct Hit {
    double range = 0.0;       ///< distance along the ray [m]
    std::uint32_t wall = 0;   ///< index of the wall hit
  };
  /// First wall hit by the ray origin + t*unit_dir, 0 <= t <= max_range.
  /// The origin is clamped into the bounds.
  std::optional<Hit> rayCast(const Vec2& origin, const Vec2& unit_dir, double max_range) const;

  /// Indices of walls registered in grid cells overlapping `box` (a superset
  /// of the walls meeting the box), sorted, without duplicates.
  void wallsNear(const Box& box, std::vector<std::uint32_t>& out) const;

 private:
  int cellX(double x) const;
  int cellY(double y) const;
  const std::vector<std::uint32_t>& cell(int cx, int cy) const {
    return cells_[static_cast<std::size_t>(cy) * nx_ + cx];
  }
  bool segmentClearBrute(const Segment& q, double radius, std::uint32_t first_wall) const;

  Box bounds_;
  double cell_ = 1.0;
  double inv_cell_ = 1.0;
  int nx_ = 1;
  int ny_ = 1;
  std::vector<Segment> walls_;
  std::vector<Box> boxes_;  // bounding box of each wall
  std::vector<std::vector<std::uint32_t>> cells_;
};

}  // namespace pecman::core
