// Floor plans. Every plan starts from structure (outline, corridors, rooms,
// halls) whose wall count stays at or below the target, then adds
// furniture/partitions that keep every passage open until the exact count.
#include "tools/sim/scenario_plans.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace pecman::sim {
namespace {

using core::Box;
using core::Vec2;

constexpr double kDoor = 2.0;     // doorway [m]: a 0.5 m robot passes with room to spare
constexpr double kPassage = 1.4;  // furniture keeps this much free space [m]

// Splits [0, total] into n parts of at least `min_part`, randomly.
std::vector<double> splitRandom(double total, int n, double min_part, core::Rng& rng) {
  std::vector<double> w(n, min_part);
  double rest = total - n * min_part;
  std::vector<double> share(n);
  double sum = 0.0;
  for (double& s : share) sum += (s = rng.uniform(0.5, 1.5));
  for (int i = 0; i < n; ++i) w[i] += rest * share[i] / sum;
  return w;
}

// A wing: a rectangle with a corridor along its long axis, k rooms on each
// side (doors onto the corridor), entrances at both ends of the corridor.
// Walls: 6 (outline with two entrances) + 4k. Rooms are appended to `rooms`.
void wing(Layout& L, const Box& b, int k, double corridor, double room_door, core::Rng& rng,
          std::vector<Box>& rooms) {
  const bool horizontal = b.width() >= b.height();
  const double len = horizontal ? b.width() : b.height();
  const double depth = horizontal ? b.height() : b.width();
  const double c0 = (depth - corridor) / 2, c1 = c0 + corridor;  // corridor band
  auto P = [&](double along, double across) {
    return horizontal ? Vec2(b.min.x() + along, b.min.y() + across)
                      : Vec2(b.min.x() + across, b.min.y() + along);
  };
  // Outline: the long sides are closed, the short sides have the corridor entrance.
  L.wallWithDoors(P(0, 0), P(len, 0), {}, kDoor);
  L.wallWithDoors(P(0, depth), P(len, depth), {}, kDoor);
  L.wallWithDoors(P(0, 0), P(0, depth), {depth / 2}, corridor);
  L.wallWithDoors(P(len, 0), P(len, depth), {depth / 2}, corridor);
  for (int side = 0; side < 2; ++side) {
    const double y = side == 0 ? c0 : c1;
    const auto widths = splitRandom(len, k, 3.0, rng);
    std::vector<double> doors;
    double x = 0.0;
    for (int i = 0; i < k; ++i) {
      doors.push_back(x + widths[i] * rng.uniform(0.3, 0.7));
      const Box room = side == 0 ? Box{P(x, 0), P(x + widths[i], c0)} : Box{P(x, c1), P(x + widths[i], depth)};
      rooms.push_back(Box{room.min.cwiseMin(room.max), room.min.cwiseMax(room.max)});
      x += widths[i];
      if (i + 1 < k) L.wall(P(x, side == 0 ? 0 : c1).x(), P(x, side == 0 ? 0 : c1).y(),
                           P(x, side == 0 ? c0 : depth).x(), P(x, side == 0 ? c0 : depth).y());
    }
    L.wallWithDoors(P(0, y), P(len, y), doors, room_door);
  }
}

// A hall: a walled room with one door in the middle of each side (8 walls).
void hall(Layout& L, const Box& b, double door) {
  const Vec2 c0 = b.min, c1(b.max.x(), b.min.y()), c2 = b.max, c3(b.min.x(), b.max.y());
  L.wallWithDoors(c0, c1, {b.width() / 2}, door);
  L.wallWithDoors(c1, c2, {b.height() / 2}, door);
  L.wallWithDoors(c3, c2, {b.width() / 2}, door);
  L.wallWithDoors(c0, c3, {b.height() / 2}, door);
}

Layout planBuilding(const ScenarioSpec& s, core::Rng& rng) {
  // A corridor across the floor, rooms with doors on both sides.
  Layout L(s.size, s.size);
  L.outline();
  const double y0 = rng.uniform(12.0, 16.0), y1 = y0 + rng.uniform(3.0, 4.0);
  std::vector<Box> rooms;
  for (int side = 0; side < 2; ++side) {
    const int k = 4 + static_cast<int>(rng.below(2));
    const auto widths = splitRandom(s.size, k, 5.0, rng);
    std::vector<double> doors;
    double x = 0.0;
    for (int i = 0; i < k; ++i) {
      doors.push_back(x + widths[i] * rng.uniform(0.3, 0.7));
      rooms.push_back(side == 0 ? Box{Vec2(x, 0), Vec2(x + widths[i], y0)}
                                : Box{Vec2(x, y1), Vec2(x + widths[i], s.size)});
      x += widths[i];
      if (i + 1 < k) {
        if (side == 0) L.wall(x, 0, x, y0); else L.wall(x, y1, x, s.size);
      }
    }
    L.wallWithDoors(Vec2(0, side == 0 ? y0 : y1), Vec2(s.size, side == 0 ? y0 : y1), doors, kDoor);
  }
  L.fillTo(static_cast<std::size_t>(s.walls), rooms, rng, kPassage);
  return L;
}

Layout planOffice(const ScenarioSpec& s, core::Rng& rng) {
  // Meeting rooms along one side, an open-plan floor full of partitions.
  Layout L(s.size, s.size);
  L.outline();
  const double depth = rng.uniform(6.0, 8.0);
  const double y = s.size - depth;
  const int m = 3 + static_cast<int>(rng.below(2));
  const auto widths = splitRandom(s.size, m, 6.0, rng);
  std::vector<double> doors;
  std::vector<Box> rooms;
  double x = 0.0;
  for (int i = 0; i < m; ++i) {
    doors.push_back(x + widths[i] * rng.uniform(0.3, 0.7));
    rooms.push_back(Box{Vec2(x, y), Vec2(x + widths[i], s.size)});
    x += widths[i];
    if (i + 1 < m) L.wall(x, y, x, s.size);
  }
  L.wallWithDoors(Vec2(0, y), Vec2(s.size, y), doors, kDoor);
  // The open floor counts several times: most partitions go there.
  const Box open{Vec2(0, 0), Vec2(s.size, y)};
  for (int k = 0; k < 6; ++k) rooms.push_back(open);
  L.fillTo(static_cast<std::size_t>(s.walls), rooms, rng, 1.3);
  return L;
}

Layout planWarehouse(const ScenarioSpec& s, core::Rng& rng) {
  // Two bays of long parallel shelves with a cross aisle between them.
  Layout L(s.size, s.size);
  L.outline();
  const double aisle_y = rng.uniform(14.0, 18.0);
  const double cross = 3.5;
  const int per_bay = 9 + static_cast<int>(rng.below(2));  // 22 or 24 walls so far
  const double x0 = 4.0, x1 = s.size - 4.0;
  for (int bay = 0; bay < 2; ++bay) {
    const double ya = bay == 0 ? 3.5 : aisle_y + cross / 2;
    const double yb = bay == 0 ? aisle_y - cross / 2 : s.size - 3.5;
    for (int i = 0; i < per_bay; ++i) {
      const double x = x0 + (x1 - x0) * i / (per_bay - 1);
      L.wall(x, ya, x, yb);
    }
  }
  // Pallets and racks in the open margins complete the count.
  std::vector<Box> margins = {Box{Vec2(0, aisle_y - cross / 2), Vec2(s.size, aisle_y + cross / 2)},
                              Box{Vec2(0, 0), Vec2(s.size, 3.5)},
                              Box{Vec2(0, s.size - 3.5), Vec2(s.size, s.size)}};
  L.fillTo(static_cast<std::size_t>(s.walls), margins, rng, 1.2);
  return L;
}

// Large plans: a grid of blocks separated by halls; each block is a wing
// (corridor + rooms), a walled hall, or open ground.
struct BlockMix {
  int nx, ny;          // blocks per axis
  double street;       // width of the halls between blocks [m]
  double p_wing;       // probability of a wing
  double p_hall;       // probability of a walled hall (else open ground)
  double room_door;    // door width of rooms (wide for airport gates)
  bool outline;        // exterior wall around everything
};

Layout planBlocks(const ScenarioSpec& s, const BlockMix& mix, core::Rng& rng) {
  Layout L(s.size, s.size);
  if (mix.outline) L.outline();
  const double bw = (s.size - (mix.nx + 1) * mix.street) / mix.nx;
  const double bh = (s.size - (mix.ny + 1) * mix.street) / mix.ny;
  struct Block { Box box; int kind; };  // 0 open, 1 hall, 2 wing
  std::vector<Block> blocks;
  for (int j = 0; j < mix.ny; ++j) {
    for (int i = 0; i < mix.nx; ++i) {
      const Vec2 lo(mix.street + i * (bw + mix.street), mix.street + j * (bh + mix.street));
      const double u = rng.uniform();
      blocks.push_back({Box{lo, lo + Vec2(bw, bh)}, u < mix.p_wing ? 2 : (u < mix.p_wing + mix.p_hall ? 1 : 0)});
    }
  }
  // Rooms per side for the wings so the structure stays within the target.
  const int halls = static_cast<int>(std::count_if(blocks.begin(), blocks.end(), [](const Block& b) { return b.kind == 1; }));
  const int wings = static_cast<int>(std::count_if(blocks.begin(), blocks.end(), [](const Block& b) { return b.kind == 2; }));
  const int fixed = (mix.outline ? 4 : 0) + 8 * halls + 6 * wings;
  const int budget = static_cast<int>(0.85 * s.walls) - fixed;
  const double long_side = std::max(bw, bh);
  const int k_max = std::max(1, static_cast<int>(long_side / 4.0));
  const int k = wings > 0 ? std::clamp(budget / (4 * wings), 1, k_max) : 0;
  std::vector<Box> rooms;
  for (const Block& b : blocks) {
    if (b.kind == 2) wing(L, b.box, k, 3.0, mix.room_door, rng, rooms);
    if (b.kind == 1) {
      hall(L, b.box, 3.0);
      rooms.push_back(b.box);
      rooms.push_back(b.box);  // halls take more furniture (counters, desks)
    }
  }
  L.fillTo(static_cast<std::size_t>(s.walls), rooms, rng, 2.0);
  return L;
}

Layout planAirport(const ScenarioSpec& s, core::Rng& rng) {
  // Two long concourses of gate lounges (wide openings) north and south of a
  // terminal hall full of check-in counter rows.
  Layout L(s.size, s.size);
  L.outline();
  const double m = 10.0;
  std::vector<Box> rooms;
  const int gates = 12 + static_cast<int>(rng.below(3));
  wing(L, Box{Vec2(m, m), Vec2(s.size - m, m + 30.0)}, gates, 4.0, 4.0, rng, rooms);
  wing(L, Box{Vec2(m, s.size - m - 30.0), Vec2(s.size - m, s.size - m)}, gates, 4.0, 4.0, rng, rooms);
  const Box terminal{Vec2(2 * m, 55.0), Vec2(s.size - 2 * m, s.size - 55.0)};
  hall(L, terminal, 6.0);
  // Counter rows: 6 m counters with 3 m gaps, rows 5 m apart, an open
  // middle aisle so the doors stay connected.
  for (double y = terminal.min.y() + 5.0; y < terminal.max.y() - 4.0 &&
                                          L.count() < static_cast<std::size_t>(s.walls); y += 5.0) {
    for (double x = terminal.min.x() + 4.0; x + 6.0 < terminal.max.x() - 4.0 &&
                                            L.count() < static_cast<std::size_t>(s.walls); x += 9.0) {
      const double mid = (terminal.min.x() + terminal.max.x()) / 2;
      if (x < mid + 4.0 && x + 6.0 > mid - 4.0) continue;
      L.wall(x, y, x + 6.0, y);
    }
  }
  L.fillTo(static_cast<std::size_t>(s.walls), rooms, rng, 2.0);
  return L;
}

}  // namespace

Layout buildPlan(const ScenarioSpec& spec, core::Rng& rng) {
  const std::string name = spec.name;
  if (name == "building") return planBuilding(spec, rng);
  if (name == "office") return planOffice(spec, rng);
  if (name == "warehouse") return planWarehouse(spec, rng);
  // hospital: long wards of patient rooms in a closed building.
  if (name == "hospital") return planBlocks(spec, {2, 3, 6.0, 0.85, 0.15, kDoor, true}, rng);
  // airport: big halls with counters and wide-open gate lounges.
  if (name == "airport") return planAirport(spec, rng);
  // campus: separate buildings and open courtyards, no exterior wall.
  if (name == "campus") return planBlocks(spec, {4, 4, 8.0, 0.55, 0.15, kDoor, false}, rng);
  // university: wings and lecture halls around quads.
  return planBlocks(spec, {4, 4, 8.0, 0.6, 0.3, kDoor, true}, rng);
}

}  // namespace pecman::sim
