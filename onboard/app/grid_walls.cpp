#include "onboard/app/grid_walls.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace pecman::onboard::app {
namespace {

core::Error bad(const std::string& what) { return core::makeError("OccupancyGrid: " + what); }

}  // namespace

core::Result<core::WallMap> gridToWallMap(const GridView& g, const GridWallParams& p,
                                          GridWallStats* stats) {
  const std::uint64_t cells = std::uint64_t{g.width} * g.height;
  if (cells > p.max_cells) {
    return bad("width*height = " + std::to_string(cells) + " cells exceeds the limit " +
               std::to_string(p.max_cells) + " (perception.max_map_cells)");
  }
  if (g.size != cells || (cells > 0 && g.data == nullptr)) {
    return bad("data has " + std::to_string(g.size) + " cells but width*height = " +
               std::to_string(cells));
  }
  if (!std::isfinite(g.resolution) || g.resolution <= 0.0) {
    return bad("info.resolution = " + std::to_string(g.resolution) + ": expected > 0 [m/cell]");
  }
  if (!std::isfinite(g.origin.x) || !std::isfinite(g.origin.y) || !std::isfinite(g.origin.yaw)) {
    return bad("info.origin is not finite");
  }
  const double r = g.resolution;
  const auto centre = [&](std::uint32_t x, std::uint32_t y) {
    return g.origin.apply(core::Vec2((x + 0.5) * r, (y + 0.5) * r));
  };
  // Bounds: the grid's four corners in the map frame, plus a margin.
  core::Box box{core::Vec2(1e300, 1e300), core::Vec2(-1e300, -1e300)};
  for (const core::Vec2& c : {core::Vec2(0.0, 0.0), core::Vec2(g.width * r, 0.0),
                              core::Vec2(0.0, g.height * r), core::Vec2(g.width * r, g.height * r)}) {
    const core::Vec2 q = g.origin.apply(c);
    box.min = box.min.cwiseMin(q);
    box.max = box.max.cwiseMax(q);
  }
  box.min -= core::Vec2(1.0, 1.0);
  box.max += core::Vec2(1.0, 1.0);
  core::WallMap map(box, p.index_cell_size);
  GridWallStats st;
  const auto occupied = [&](std::uint32_t x, std::uint32_t y) {
    return g.data[std::size_t{y} * g.width + x] >= p.occupied_threshold;
  };
  std::vector<std::uint8_t> covered(cells, 0);
  const auto add = [&](const core::Vec2& a, const core::Vec2& b) -> core::Result<void> {
    if (map.size() >= p.max_walls) {
      return bad("more than " + std::to_string(p.max_walls) +
                 " wall segments (perception.max_walls)");
    }
    auto w = map.addWall(core::Segment{a, b});
    if (!w) return w.error();
    return {};
  };
  for (std::uint32_t y = 0; y < g.height; ++y) {
    for (std::uint32_t x = 0; x < g.width;) {
      if (!occupied(x, y)) {
        ++x;
        continue;
      }
      std::uint32_t e = x;
      while (e + 1 < g.width && occupied(e + 1, y)) ++e;
      st.occupied += e - x + 1;
      if (e > x) {
        if (auto ok = add(centre(x, y), centre(e, y)); !ok) return ok.error();
        ++st.horizontal;
        std::fill_n(covered.begin() + static_cast<long>(std::size_t{y} * g.width + x), e - x + 1, 1);
      }
      x = e + 1;
    }
  }
  const auto open = [&](std::uint32_t x, std::uint32_t y) {
    return occupied(x, y) && covered[std::size_t{y} * g.width + x] == 0;
  };
  for (std::uint32_t x = 0; x < g.width; ++x) {
    for (std::uint32_t y = 0; y < g.height;) {
      if (!open(x, y)) {
        ++y;
        continue;
      }
      std::uint32_t e = y;
      while (e + 1 < g.height && open(x, e + 1)) ++e;
      if (auto ok = add(centre(x, y), centre(x, e)); !ok) return ok.error();
      ++st.vertical;
      y = e + 1;
    }
  }
  if (stats) *stats = st;
  return map;
}

}  // namespace pecman::onboard::app
