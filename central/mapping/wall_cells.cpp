// Step 1 of grid_walls.hpp: which cells are walls. Plain loops over bytes that
// the compiler vectorises; the 4000 x 4000 case is a few milliseconds.
#include <algorithm>
#include <cmath>
#include <vector>

#include "central/mapping/grid_walls.hpp"
#include "central/mapping/wall_cells.hpp"

namespace pecman::mapping {
namespace {

// Integer thresholds equivalent to the double ones for int8 cell values.
struct Thresholds {
  int occupied_min;  // v >= this is occupied
  int free_max;      // 0 <= v <= this is free
};

Thresholds thresholdsOf(const ExtractParams& p) {
  const double occ = std::clamp(p.occupied_above, -2.0, 200.0);
  const double fre = std::clamp(p.free_below, -2.0, 200.0);
  return Thresholds{static_cast<int>(std::floor(occ)) + 1, static_cast<int>(std::ceil(fre)) - 1};
}

void occupiedRow(const std::int8_t* src, std::uint8_t* dst, std::size_t n, int occ_min) {
  for (std::size_t i = 0; i < n; ++i) dst[i] = src[i] >= occ_min ? 255 : 0;
}

// free = 1 where 0 <= v <= free_max (and not occupied). `dst` has one byte of
// zero padding on each side: dst[-1] and dst[n] stay 0.
void freeRow(const std::int8_t* src, std::uint8_t* dst, std::size_t n, const Thresholds& t) {
  for (std::size_t i = 0; i < n; ++i) {
    dst[i] = (src[i] >= 0 && src[i] <= t.free_max && src[i] < t.occupied_min) ? 1 : 0;
  }
}

// Unknown cells with a free 4-neighbour become walls, and so do occupied
// cells. `below`/`mid`/`above` are padded free rows (all zero outside the
// grid). Branch-free so that it vectorises.
void unknownBorderRow(const std::int8_t* src, const std::uint8_t* below, const std::uint8_t* mid,
                      const std::uint8_t* above, std::uint8_t* dst, std::size_t n, int occ_min) {
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t occ = src[i] >= occ_min ? 1 : 0;
    const std::uint8_t unknown = static_cast<std::uint8_t>((occ | mid[i]) ^ 1);
    const std::uint8_t near_free =
        static_cast<std::uint8_t>(mid[i - 1] | mid[i + 1] | above[i] | below[i]);
    dst[i] = static_cast<std::uint8_t>(-(occ | (unknown & near_free)));
  }
}

// The outside of the grid counts as unknown: free cells on the edge are walls.
void freeEdges(const std::uint8_t* mid, std::uint8_t* dst, std::size_t n, bool edge_row) {
  if (edge_row) {
    for (std::size_t i = 0; i < n; ++i) dst[i] = static_cast<std::uint8_t>(dst[i] | -mid[i]);
  }
  if (mid[0]) dst[0] = 255;
  if (mid[n - 1]) dst[n - 1] = 255;
}

}  // namespace

bool gridConsistent(const core::OccupancyGrid& g) {
  return g.width > 0 && g.height > 0 && std::uint64_t{g.width} * g.height <= kMaxGridCells &&
         g.data.size() == std::size_t{g.width} * g.height;
}

CellBox fillWallMask(const core::OccupancyGrid& g, const ExtractParams& p, std::uint8_t* mask) {
  const Thresholds t = thresholdsOf(p);
  const std::size_t w = g.width;
  const std::size_t h = g.height;
  if (!p.unknown_is_wall) {
    for (std::size_t y = 0; y < h; ++y) {
      occupiedRow(g.data.data() + y * w, mask + y * w, w, t.occupied_min);
    }
  } else {
    // Rolling window of three padded free rows (index y % 3) and a zero row.
    const std::size_t stride = w + 2;
    std::vector<std::uint8_t> rows(4 * stride, 0);
    auto freeOf = [&](std::size_t y) { return rows.data() + (y % 3) * stride + 1; };
    const std::uint8_t* none = rows.data() + 3 * stride + 1;
    freeRow(g.data.data(), freeOf(0), w, t);
    for (std::size_t y = 0; y < h; ++y) {
      // Slot (y + 1) % 3 held row y - 2, which is no longer needed.
      if (y + 1 < h) freeRow(g.data.data() + (y + 1) * w, freeOf(y + 1), w, t);
      const std::uint8_t* below = y > 0 ? freeOf(y - 1) : none;
      const std::uint8_t* above = y + 1 < h ? freeOf(y + 1) : none;
      unknownBorderRow(g.data.data() + y * w, below, freeOf(y), above, mask + y * w, w,
                       t.occupied_min);
      freeEdges(freeOf(y), mask + y * w, w, y == 0 || y + 1 == h);
    }
  }
  return boundingBox(mask, w, h);
}

CellBox boundingBox(const std::uint8_t* mask, std::size_t w, std::size_t h) {
  CellBox b;
  for (std::size_t y = 0; y < h; ++y) {
    const std::uint8_t* row = mask + y * w;
    std::uint8_t any = 0;
    for (std::size_t i = 0; i < w; ++i) any |= row[i];
    if (!any) continue;
    std::size_t first = 0;
    while (!row[first]) ++first;
    std::size_t last = w - 1;
    while (!row[last]) --last;
    if (b.empty()) {
      b = CellBox{static_cast<int>(first), static_cast<int>(y), static_cast<int>(last) + 1,
                  static_cast<int>(y) + 1};
    } else {
      b.x0 = std::min(b.x0, static_cast<int>(first));
      b.x1 = std::max(b.x1, static_cast<int>(last) + 1);
      b.y1 = static_cast<int>(y) + 1;
    }
  }
  return b;
}

CellBox fillFreeMask(const core::OccupancyGrid& g, const ExtractParams& p, std::uint8_t* mask) {
  const Thresholds t = thresholdsOf(p);
  const std::size_t w = g.width;
  for (std::size_t y = 0; y < g.height; ++y) {
    freeRow(g.data.data() + y * w, mask + y * w, w, t);
    for (std::size_t i = 0; i < w; ++i)
      mask[y * w + i] = static_cast<std::uint8_t>(-mask[y * w + i]);
  }
  return boundingBox(mask, w, g.height);
}

std::vector<std::uint8_t> wallCells(const core::OccupancyGrid& grid, const ExtractParams& params) {
  if (!gridConsistent(grid)) return {};
  std::vector<std::uint8_t> mask(grid.data.size());
  fillWallMask(grid, params, mask.data());
  for (auto& m : mask) m = m ? 1 : 0;
  return mask;
}

}  // namespace pecman::mapping
