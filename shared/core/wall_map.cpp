#include "shared/core/wall_map.hpp"
#include "shared/core/wall_map_grid.hpp"

#include <cmath>
#include <sstream>

namespace pecman::core {

namespace {

// The constructor's grid: widened bounds, clamped cell, nx, ny.
struct GridShape {
  Box bounds;
  double cell;
  int nx, ny;
};

GridShape gridShape(const Box& bounds, double cell_size) {
  GridShape g{bounds, 1.0, 1, 1};
  if (!(g.bounds.width() > 1e-3)) g.bounds.max.x() = g.bounds.min.x() + 1e-3;
  if (!(g.bounds.height() > 1e-3)) g.bounds.max.y() = g.bounds.min.y() + 1e-3;
  g.cell = (std::isfinite(cell_size) && cell_size > 0.0) ? cell_size : 1.0;
  const double area = g.bounds.width() * g.bounds.height();
  const double min_cell = std::sqrt(area / static_cast<double>(WallMap::kMaxCells));
  g.cell = std::max(g.cell, min_cell);
  const double inv_cell = 1.0 / g.cell;
  g.nx = std::max(1, static_cast<int>(std::ceil(g.bounds.width() * inv_cell)));
  g.ny = std::max(1, static_cast<int>(std::ceil(g.bounds.height() * inv_cell)));
  return g;
}

}  // namespace

WallMap::WallMap(const Box& bounds, double cell_size) : bounds_(bounds) {
  const GridShape g = gridShape(bounds, cell_size);
  bounds_ = g.bounds;
  cell_ = g.cell;
  inv_cell_ = 1.0 / cell_;
  nx_ = g.nx;
  ny_ = g.ny;
  cells_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
}

std::size_t wallMapGridCells(const Box& bounds, double cell_size) {
  const GridShape g = gridShape(bounds, cell_size);
  return static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny);
}

int WallMap::cellX(double x) const {
  const double t = (x - bounds_.min.x()) * inv_cell_;
  if (!(t > 0.0)) return 0;  // also NaN
  return t < nx_ ? static_cast<int>(t) : nx_ - 1;
}

int WallMap::cellY(double y) const {
  const double t = (y - bounds_.min.y()) * inv_cell_;
  if (!(t > 0.0)) return 0;
  return t < ny_ ? static_cast<int>(t) : ny_ - 1;
}

Result<std::uint32_t> WallMap::addWall(const Segment& s) {
  if (!isFinite(s.a) || !isFinite(s.b)) {
    return makeError("wall endpoint is not a finite number");
  }
  constexpr double kTol = 1e-6;
  if (!bounds_.contains(s.a, kTol) || !bounds_.contains(s.b, kTol)) {
    std::ostringstream os;
    os << "wall (" << s.a.x() << ", " << s.a.y() << ")-(" << s.b.x() << ", " << s.b.y()
       << ") lies outside the bounds [" << bounds_.min.x() << ", " << bounds_.max.x() << "] x ["
       << bounds_.min.y() << ", " << bounds_.max.y() << "]";
    return makeError(os.str());
  }
  const auto index = static_cast<std::uint32_t>(walls_.size());
  walls_.push_back(s);
  boxes_.push_back(Box{Vec2(std::min(s.a.x(), s.b.x()), std::min(s.a.y(), s.b.y())),
                       Vec2(std::max(s.a.x(), s.b.x()), std::max(s.a.y(), s.b.y()))});
  // Register the wall in every cell it passes through: those cells' centres
  // are within half a cell diagonal of the segment.
  const double reach = 0.5 * cell_ * std::sqrt(2.0) + 1e-9;
  const int x0 = cellX(std::min(s.a.x(), s.b.x()));
  const int x1 = cellX(std::max(s.a.x(), s.b.x()));
  const int y0 = cellY(std::min(s.a.y(), s.b.y()));
  const int y1 = cellY(std::max(s.a.y(), s.b.y()));
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      const Vec2 centre(bounds_.min.x() + (cx + 0.5) * cell_, bounds_.min.y() + (cy + 0.5) * cell_);
      if (pointSegmentDistance(centre, s) <= reach) {
        cells_[static_cast<std::size_t>(cy) * nx_ + cx].push_back(index);
      }
    }
  }
  return index;
}

bool WallMap::segmentClearBrute(const Segment& q, double radius, std::uint32_t first_wall) const {
  // Walls whose boxes miss the query box grown by the radius cannot be
  // closer (the same exact pre-test as the grid path below).
  const double qx0 = std::min(q.a.x(), q.b.x()) - radius, qx1 = std::max(q.a.x(), q.b.x()) + radius;
  const double qy0 = std::min(q.a.y(), q.b.y()) - radius, qy1 = std::max(q.a.y(), q.b.y()) + radius;
  for (std::size_t i = first_wall; i < walls_.size(); ++i) {
    const Box& wb = boxes_[i];
    if (wb.min.x() > qx1 || wb.max.x() < qx0 || wb.min.y() > qy1 || wb.max.y() < qy0) continue;
    if (segmentsCloserThan(q, walls_[i], radius)) return false;
  }
  return true;
}

bool WallMap::segmentClear(const Vec2& a, const Vec2& b, double radius,
                           std::uint32_t first_wall) const {
  if (first_wall >= walls_.size()) return true;
  const Segment q{a, b};
  if (walls_.size() - first_wall <= 8) return segmentClearBrute(q, radius, first_wall);
  const int x0 = cellX(std::min(a.x(), b.x()) - radius);
  const int x1 = cellX(std::max(a.x(), b.x()) + radius);
  const int y0 = cellY(std::min(a.y(), b.y()) - radius);
  const int y1 = cellY(std::max(a.y(), b.y()) + radius);
  // Query box grown by the radius: walls whose boxes miss it cannot be closer.
  const double qx0 = std::min(a.x(), b.x()) - radius, qx1 = std::max(a.x(), b.x()) + radius;
  const double qy0 = std::min(a.y(), b.y()) - radius, qy1 = std::max(a.y(), b.y()) + radius;
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      for (std::uint32_t w : cell(cx, cy)) {
        if (w < first_wall) continue;
        const Box& wb = boxes_[w];
        if (wb.min.x() > qx1 || wb.max.x() < qx0 || wb.min.y() > qy1 || wb.max.y() < qy0) continue;
        if (segmentsCloserThan(q, walls_[w], radius)) return false;
      }
    }
  }
  return true;
}

bool WallMap::pointClear(const Vec2& p, double radius) const {
  return segmentClear(p, p, radius);
}

double WallMap::nearestWallDistance(const Vec2& p, double max_range) const {
  double best = max_range;
  const int cx = cellX(p.x());
  const int cy = cellY(p.y());
  const int max_ring = std::max(nx_, ny_);
  for (int k = 0; k <= max_ring; ++k) {
    // Every cell in ring k is at least (k - 1) cells away from p.
    if ((k - 1) * cell_ >= best) break;
    for (int y = cy - k; y <= cy + k; ++y) {
      if (y < 0 || y >= ny_) continue;
      const bool edge_row = (y == cy - k || y == cy + k);
      for (int x = cx - k; x <= cx + k; x += (edge_row ? 1 : 2 * k)) {
        if (x >= 0 && x < nx_) {
          for (std::uint32_t w : cell(x, y)) best = std::min(best, pointSegmentDistance(p, walls_[w]));
        }
        if (k == 0) break;
      }
    }
  }
  return best;
}

std::optional<WallMap::Hit> WallMap::rayCast(const Vec2& origin_in, const Vec2& dir,
                                             double max_range) const {
  const Vec2 origin(std::clamp(origin_in.x(), bounds_.min.x(), bounds_.max.x()),
                    std::clamp(origin_in.y(), bounds_.min.y(), bounds_.max.y()));
  int cx = cellX(origin.x());
  int cy = cellY(origin.y());
  const int step_x = dir.x() > 0 ? 1 : -1;
  const int step_y = dir.y() > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double next_x = bounds_.min.x() + (cx + (step_x > 0 ? 1 : 0)) * cell_;
  const double next_y = bounds_.min.y() + (cy + (step_y > 0 ? 1 : 0)) * cell_;
  double t_max_x = dir.x() != 0.0 ? (next_x - origin.x()) / dir.x() : inf;
  double t_max_y = dir.y() != 0.0 ? (next_y - origin.y()) / dir.y() : inf;
  const double t_delta_x = dir.x() != 0.0 ? cell_ / std::abs(dir.x()) : inf;
  const double t_delta_y = dir.y() != 0.0 ? cell_ / std::abs(dir.y()) : inf;
  std::optional<Hit> best;
  while (true) {
    for (std::uint32_t w : cell(cx, cy)) {
      const auto t = raySegment(origin, dir, walls_[w]);
      if (t && *t <= max_range && (!best || *t < best->range)) best = Hit{*t, w};
    }
    const double t_exit = std::min(t_max_x, t_max_y);
    if (best && best->range <= t_exit) return best;
    if (t_exit > max_range) return best;
    if (t_max_x < t_max_y) {
      cx += step_x;
      t_max_x += t_delta_x;
    } else {
      cy += step_y;
      t_max_y += t_delta_y;
    }
    if (cx < 0 || cx >= nx_ || cy < 0 || cy >= ny_) return best;
  }
}

void WallMap::wallsNear(const Box& box, std::vector<std::uint32_t>& out) const {
  out.clear();
  const int x0 = cellX(box.min.x());
  const int x1 = cellX(box.max.x());
  const int y0 = cellY(box.min.y());
  const int y1 = cellY(box.max.y());
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      const auto& c = cell(cx, cy);
      out.insert(out.end(), c.begin(), c.end());
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace pecman::core
