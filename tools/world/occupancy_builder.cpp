#include "tools/world/occupancy_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pecman::world {

core::Box OccupancyBuilder::frameBounds(const core::Box& world_box, const core::Pose2& frame_in_world,
                                        double margin) {
  const core::Pose2 inv = frame_in_world.inverse();
  const core::Vec2 corners[4] = {world_box.min, core::Vec2(world_box.max.x(), world_box.min.y()), world_box.max,
                                 core::Vec2(world_box.min.x(), world_box.max.y())};
  core::Box b{inv.apply(corners[0]), inv.apply(corners[0])};
  for (const core::Vec2& c : corners) {
    const core::Vec2 p = inv.apply(c);
    b.min = b.min.cwiseMin(p);
    b.max = b.max.cwiseMax(p);
  }
  b.min -= core::Vec2(margin, margin);
  b.max += core::Vec2(margin, margin);
  return b;
}

OccupancyBuilder::OccupancyBuilder(const core::Box& bounds, double resolution) {
  double res = resolution > 0.0 && std::isfinite(resolution) ? resolution : 0.05;
  const auto cells = [&](double extent) {
    return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(std::max(0.0, extent) / res - 1e-9)));
  };
  while (cells(bounds.width()) * cells(bounds.height()) > kMaxCells) res *= 1.25;
  grid_.resolution = res;
  grid_.width = static_cast<std::uint32_t>(cells(bounds.width()));
  grid_.height = static_cast<std::uint32_t>(cells(bounds.height()));
  grid_.origin = core::Pose2{bounds.min.x(), bounds.min.y(), 0.0};
  grid_.data.assign(std::size_t{grid_.width} * grid_.height, kUnknown);
}

bool OccupancyBuilder::cellOf(const core::Vec2& p, std::uint32_t& cx, std::uint32_t& cy) const {
  const double gx = (p.x() - grid_.origin.x) / grid_.resolution;
  const double gy = (p.y() - grid_.origin.y) / grid_.resolution;
  if (!(gx >= 0.0 && gy >= 0.0 && gx < grid_.width && gy < grid_.height)) return false;
  cx = static_cast<std::uint32_t>(gx);
  cy = static_cast<std::uint32_t>(gy);
  return true;
}

void OccupancyBuilder::set(std::size_t index, std::int8_t value) {
  std::int8_t& c = grid_.data[index];
  if (c == value) return;
  if (c == kUnknown) ++known_;
  if (value == kOccupied) ++occupied_;
  c = value;
  dirty_ = true;
}

void OccupancyBuilder::insertRay(const core::Vec2& from, const core::Vec2& to, RayEnd end) {
  const double res = grid_.resolution;
  const core::Box box{core::Vec2(grid_.origin.x, grid_.origin.y),
                      core::Vec2(grid_.origin.x + grid_.width * res, grid_.origin.y + grid_.height * res)};
  const auto clipped = core::clipToBox(core::Segment{from, to}, box);
  if (!clipped) return;
  // An end outside the grid is not this ray's end here: free through.
  if (core::dist(clipped->b, to) > 1e-9) end = RayEnd::kNoReturn;
  const auto cellCoord = [&](double v, double o, std::uint32_t n) {
    return std::clamp(static_cast<long>(std::floor((v - o) / res)), 0L, static_cast<long>(n) - 1);
  };
  const double ox = grid_.origin.x, oy = grid_.origin.y;
  long ix = cellCoord(clipped->a.x(), ox, grid_.width), iy = cellCoord(clipped->a.y(), oy, grid_.height);
  const long jx = cellCoord(clipped->b.x(), ox, grid_.width), jy = cellCoord(clipped->b.y(), oy, grid_.height);
  const double dx = clipped->b.x() - clipped->a.x(), dy = clipped->b.y() - clipped->a.y();
  const long sx = jx > ix ? 1 : -1, sy = jy > iy ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Parameter t in [0, 1] along the clipped ray at the next x / y cell border.
  const auto firstBorder = [&](double a, double d, double o, long i, long s) {
    if (std::abs(d) < 1e-15) return kInf;
    const double border = o + static_cast<double>(s > 0 ? i + 1 : i) * res;
    return (border - a) / d;
  };
  double tmx = firstBorder(clipped->a.x(), dx, ox, ix, sx), tmy = firstBorder(clipped->a.y(), dy, oy, iy, sy);
  const double tdx = std::abs(dx) < 1e-15 ? kInf : res / std::abs(dx);
  const double tdy = std::abs(dy) < 1e-15 ? kInf : res / std::abs(dy);
  long nx = std::abs(jx - ix), ny = std::abs(jy - iy);
  const std::size_t w = grid_.width;
  while (nx + ny > 0) {
    const std::size_t idx = static_cast<std::size_t>(iy) * w + static_cast<std::size_t>(ix);
    if (grid_.data[idx] != kOccupied) set(idx, kFree);
    if (ny == 0 || (nx > 0 && tmx < tmy)) {
      ix += sx;
      tmx += tdx;
      --nx;
    } else {
      iy += sy;
      tmy += tdy;
      --ny;
    }
  }
  const std::size_t last = static_cast<std::size_t>(iy) * w + static_cast<std::size_t>(ix);
  if (end == RayEnd::kWall) {
    set(last, kOccupied);
  } else if (end == RayEnd::kNoReturn && grid_.data[last] != kOccupied) {
    set(last, kFree);
  }
}

}  // namespace pecman::world
