#include "central/mapping/testing/synthetic_grid.hpp"

#include <algorithm>
#include <cstdlib>

#include "shared/core/rng.hpp"

namespace pecman::mapping::testing {

core::OccupancyGrid makeGrid(std::uint32_t width, std::uint32_t height, double resolution,
                             std::int8_t value, const core::Pose2& origin) {
  core::OccupancyGrid g;
  g.width = width;
  g.height = height;
  g.resolution = resolution;
  g.origin = origin;
  g.data.assign(std::size_t{width} * height, value);
  return g;
}

void fillRect(core::OccupancyGrid& g, int x0, int y0, int x1, int y1, std::int8_t value) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, static_cast<int>(g.width));
  y1 = std::min(y1, static_cast<int>(g.height));
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) g.data[static_cast<std::size_t>(y) * g.width + x] = value;
  }
}

void drawRoom(core::OccupancyGrid& g, int x0, int y0, int x1, int y1, int t, std::int8_t value) {
  fillRect(g, x0, y0, x1, y0 + t, value);
  fillRect(g, x0, y1 - t, x1, y1, value);
  fillRect(g, x0, y0, x0 + t, y1, value);
  fillRect(g, x1 - t, y0, x1, y1, value);
}

void drawLine(core::OccupancyGrid& g, int x0, int y0, int x1, int y1, int t, std::int8_t value) {
  const int n = std::max(std::abs(x1 - x0), std::abs(y1 - y0));
  const int lo = -(t - 1) / 2;
  for (int i = 0; i <= n; ++i) {
    const double f = n == 0 ? 0.0 : static_cast<double>(i) / n;
    const int x = x0 + static_cast<int>(std::lround(f * (x1 - x0)));
    const int y = y0 + static_cast<int>(std::lround(f * (y1 - y0)));
    fillRect(g, x + lo, y + lo, x + lo + t, y + lo + t, value);
  }
}

namespace {

// Walls of the room grid, with one door per wall (random position).
void roomWalls(core::OccupancyGrid& g, const BuildingParams& p, int lo, int hi, core::Rng& rng) {
  const int span = p.room;
  for (int a = lo; a <= hi; a += span) {
    fillRect(g, a, lo, a + p.wall, hi + p.wall, 100);  // vertical wall at x = a
    fillRect(g, lo, a, hi + p.wall, a + p.wall, 100);  // horizontal wall at y = a
  }
  for (int a = lo + span; a < hi; a += span) {
    for (int b = lo; b < hi; b += span) {
      const int room_free = span - p.wall - p.door - 4;
      if (room_free <= 0) continue;
      const int d1 =
          b + p.wall + 2 + static_cast<int>(rng.below(static_cast<std::uint64_t>(room_free)));
      const int d2 =
          b + p.wall + 2 + static_cast<int>(rng.below(static_cast<std::uint64_t>(room_free)));
      fillRect(g, a, d1, a + p.wall, d1 + p.door, 0);  // door in the vertical wall
      fillRect(g, d2, a, d2 + p.door, a + p.wall, 0);  // door in the horizontal wall
    }
  }
}

void furniture(core::OccupancyGrid& g, const BuildingParams& p, int lo, int hi, core::Rng& rng) {
  const int rooms = (hi - lo) / p.room;
  const auto boxes = static_cast<int>(p.clutter * rooms * rooms);
  for (int i = 0; i < boxes; ++i) {
    const int rx = lo + p.room * static_cast<int>(rng.below(static_cast<std::uint64_t>(rooms)));
    const int ry = lo + p.room * static_cast<int>(rng.below(static_cast<std::uint64_t>(rooms)));
    const int w = 8 + static_cast<int>(rng.below(30));
    const int h = 8 + static_cast<int>(rng.below(30));
    const int x = rx + p.wall + 10 +
                  static_cast<int>(rng.below(
                      static_cast<std::uint64_t>(std::max(1, p.room - w - 2 * p.wall - 20))));
    const int y = ry + p.wall + 10 +
                  static_cast<int>(rng.below(
                      static_cast<std::uint64_t>(std::max(1, p.room - h - 2 * p.wall - 20))));
    if (rng.below(2) == 0) {
      fillRect(g, x, y, x + w, y + h, 100);
    } else {
      drawLine(g, x, y, x + w, y + h, 2);  // a diagonal partition
    }
  }
}

void noise(core::OccupancyGrid& g, const BuildingParams& p, core::Rng& rng) {
  const std::size_t w = g.width;
  for (std::size_t i = w + 1; i + w + 1 < g.data.size(); ++i) {
    if (g.data[i] != 0) continue;
    const bool face = g.data[i - 1] == 100 || g.data[i + 1] == 100 || g.data[i - w] == 100 ||
                      g.data[i + w] == 100;
    const double prob = face ? p.roughness : p.speckle;
    if (prob > 0.0 && rng.uniform() < prob) g.data[i] = 100;
  }
}

}  // namespace

core::OccupancyGrid makeBuilding(const BuildingParams& p) {
  core::Rng rng(p.seed);
  core::OccupancyGrid g = makeGrid(p.size, p.size, p.resolution, -1);
  const int lo = p.margin;
  const int rooms = std::max(1, (static_cast<int>(p.size) - 2 * p.margin - p.wall) / p.room);
  const int hi = lo + rooms * p.room;
  fillRect(g, lo, lo, hi + p.wall, hi + p.wall, 0);
  roomWalls(g, p, lo, hi, rng);
  furniture(g, p, lo, hi, rng);
  noise(g, p, rng);
  return g;
}

}  // namespace pecman::mapping::testing
