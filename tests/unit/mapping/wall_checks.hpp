// Geometric checks of extracted walls against the grid they came from (used
// by the synthetic and the real-map tests). Distances are in cells.
// "Traversable" cells are those a planner may enter: non-wall cells, or with
// unknown_is_wall only free cells.
#pragma once

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "central/mapping/grid_walls.hpp"
#include "shared/core/rng.hpp"

namespace pecman::mapping::test {

class WallChecks {
 public:
  WallChecks(const core::OccupancyGrid& g, const ExtractParams& p, const ExtractedWalls& walls)
      : g_(g), walls_(walls), to_cells_(p.transform.compose(g.origin).inverse()) {
    cells_ = wallCells(g, p);
    traversable_.resize(cells_.size());
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      traversable_[i] =
          p.unknown_is_wall ? (g.data[i] >= 0 && g.data[i] < p.free_below) : !cells_[i];
    }
    cv::Mat not_wall(static_cast<int>(g.height), static_cast<int>(g.width), CV_8UC1);
    for (std::size_t i = 0; i < cells_.size(); ++i) not_wall.data[i] = cells_[i] ? 0 : 255;
    cv::distanceTransform(not_wall, dist_, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    auto map = toWallMap(walls, 1.0);
    ok_ = map.ok();
    if (ok_) map_.emplace(std::move(*map));
  }

  bool ok() const { return ok_; }
  const core::WallMap& map() const { return *map_; }
  std::size_t wallCellCount() const {
    return static_cast<std::size_t>(std::count(cells_.begin(), cells_.end(), 1));
  }

  /// Largest distance from a point of a wall (sampled every half cell) to the
  /// nearest wall cell centre.
  double wallToCells() const {
    double worst = 0.0;
    for (const core::Segment& s : walls_.segments) {
      const int n = 1 + static_cast<int>(2.0 * s.length() / g_.resolution);
      for (int k = 0; k <= n; ++k) worst = std::max(worst, pointToCells(s.at(double(k) / n)));
    }
    return worst;
  }

  /// Largest distance from a boundary wall cell (one with a traversable
  /// 4-neighbour) to the nearest wall segment.
  double boundaryToWalls() const {
    double worst = 0.0;
    const int w = static_cast<int>(g_.width), h = static_cast<int>(g_.height);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        if (!wall(x, y) ||
            !(open(x - 1, y) || open(x + 1, y) || open(x, y - 1) || open(x, y + 1))) {
          continue;
        }
        const double d = map_->nearestWallDistance(centre(x, y), 50.0 * g_.resolution);
        if (d / g_.resolution > worst) {
          worst = d / g_.resolution;
          worst_x_ = x;
          worst_y_ = y;
        }
      }
    }
    return worst;
  }

  /// The cell of the last boundaryToWalls() maximum (for failure messages).
  std::string worstCell() const {
    return "cell (" + std::to_string(worst_x_) + ", " + std::to_string(worst_y_) + ")";
  }

  /// Smallest (wall distance - distance to the nearest wall cell) over `n`
  /// random non-wall cells: how far walls intrude into space the grid leaves
  /// open. Cells further than 30 cells from any wall cell are capped there.
  double worstIntrusion(int n, std::uint64_t seed) const {
    core::Rng rng(seed);
    double worst = 1e9;
    for (int i = 0; i < n; ++i) {
      const int x = static_cast<int>(rng.below(g_.width));
      const int y = static_cast<int>(rng.below(g_.height));
      if (!open(x, y)) continue;
      const double d_cells = std::min(30.0, static_cast<double>(dist_.at<float>(y, x)));
      const double d_walls =
          map_->nearestWallDistance(centre(x, y), 31.0 * g_.resolution) / g_.resolution;
      worst = std::min(worst, d_walls - d_cells);
    }
    return worst;
  }

  /// Grid cell index of a planning-frame point (may be outside the grid).
  void cellOf(const core::Vec2& p, int& x, int& y) const {
    const core::Vec2 c = to_cells_.apply(p) / g_.resolution;
    x = static_cast<int>(std::floor(c.x()));
    y = static_cast<int>(std::floor(c.y()));
  }
  core::Vec2 centre(int x, int y) const {
    return to_cells_.inverse().apply(
        core::Vec2((x + 0.5) * g_.resolution, (y + 0.5) * g_.resolution));
  }
  bool wall(int x, int y) const {
    if (x < 0 || y < 0 || x >= static_cast<int>(g_.width) || y >= static_cast<int>(g_.height)) {
      return false;
    }
    return cells_[static_cast<std::size_t>(y) * g_.width + x] != 0;
  }
  bool open(int x, int y) const {
    if (x < 0 || y < 0 || x >= static_cast<int>(g_.width) || y >= static_cast<int>(g_.height)) {
      return false;
    }
    return traversable_[static_cast<std::size_t>(y) * g_.width + x] != 0;
  }

 private:
  double pointToCells(const core::Vec2& p) const {
    const core::Vec2 c = to_cells_.apply(p) / g_.resolution - core::Vec2(0.5, 0.5);
    const int x =
        std::clamp(static_cast<int>(std::lround(c.x())), 0, static_cast<int>(g_.width) - 1);
    const int y =
        std::clamp(static_cast<int>(std::lround(c.y())), 0, static_cast<int>(g_.height) - 1);
    return static_cast<double>(dist_.at<float>(y, x)) + (c - core::Vec2(x, y)).norm();
  }

  const core::OccupancyGrid& g_;
  const ExtractedWalls& walls_;
  core::Pose2 to_cells_;
  std::vector<std::uint8_t> cells_;
  std::vector<std::uint8_t> traversable_;
  cv::Mat dist_;
  bool ok_ = false;
  mutable int worst_x_ = -1, worst_y_ = -1;
  std::optional<core::WallMap> map_;
};

}  // namespace pecman::mapping::test
