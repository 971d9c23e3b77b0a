// Free space on given walls: the flood-fill grid behind reachable() and the
// automatic start/goal picker of scenarioOnWalls (walls files and real maps),
// and a real map's solid and known-free cells.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>
#include <optional>

#include "shared/core/rng.hpp"
#include "tools/sim/scenario.hpp"

namespace pecman::sim {

using core::Vec2;
namespace {

// Free space for a disc of `radius`, rasterised at `res`: every wall dilated
// by the radius (half a cell of slack) is blocked.
struct FreeGrid {
  FreeGrid(const core::WallMap& map, double radius, double resolution, const SolidFn& solid = {})
      : box(map.bounds()), res(resolution) {
    nx = std::max(1, static_cast<int>(std::ceil(box.width() / res)));
    ny = std::max(1, static_cast<int>(std::ceil(box.height() / res)));
    blocked.assign(static_cast<std::size_t>(nx) * ny, 0);
    const double reach = radius + 0.5 * res;
    for (const core::Segment& w : map.walls()) {
      const int x0 = clampX(std::min(w.a.x(), w.b.x()) - reach), x1 = clampX(std::max(w.a.x(), w.b.x()) + reach);
      const int y0 = clampY(std::min(w.a.y(), w.b.y()) - reach), y1 = clampY(std::max(w.a.y(), w.b.y()) + reach);
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          if (core::pointSegmentDistance(centre(x, y), w) < radius) blocked[index(x, y)] = 1;
        }
      }
    }
    // A disc must also stay inside the bounds, and out of solid material.
    for (int y = 0; y < ny; ++y) {
      for (int x = 0; x < nx; ++x) {
        if (!box.contains(centre(x, y), -radius) || (solid && solid(centre(x, y))))
          blocked[index(x, y)] = 1;
      }
    }
  }
  int clampX(double v) const { return std::clamp(static_cast<int>((v - box.min.x()) / res), 0, nx - 1); }
  int clampY(double v) const { return std::clamp(static_cast<int>((v - box.min.y()) / res), 0, ny - 1); }
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * nx + x; }
  std::size_t cellOf(Vec2 p) const { return index(clampX(p.x()), clampY(p.y())); }
  Vec2 centre(int x, int y) const { return Vec2(box.min.x() + (x + 0.5) * res, box.min.y() + (y + 0.5) * res); }
  Vec2 centre(std::size_t i) const { return centre(static_cast<int>(i % nx), static_cast<int>(i / nx)); }
  /// Labels 4-connected free components (0 = blocked); returns the count.
  /// `mask` (default: `blocked`) says which cells are blocked.
  int label(std::vector<int>& comp, const std::vector<std::uint8_t>* mask = nullptr) const {
    const std::vector<std::uint8_t>& closed = mask ? *mask : blocked;
    comp.assign(closed.size(), 0);
    int n = 0;
    std::deque<std::size_t> q;
    for (std::size_t s = 0; s < closed.size(); ++s) {
      if (closed[s] || comp[s]) continue;
      comp[s] = ++n;
      q.push_back(s);
      while (!q.empty()) {
        const std::size_t i = q.front();
        q.pop_front();
        const int x = static_cast<int>(i % nx), y = static_cast<int>(i / nx);
        const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k) {
          const int u = x + dx[k], v = y + dy[k];
          if (u < 0 || v < 0 || u >= nx || v >= ny) continue;
          const std::size_t j = index(u, v);
          if (closed[j] || comp[j] || !edgeClear(i, j)) continue;
          comp[j] = n;
          q.push_back(j);
        }
      }
    }
    return n;
  }
  // With `exact` set, a step between two free cells next to blocked ones
  // must itself keep the radius from every wall: between the two discs
  // around the ends of a door narrower than 2 radius the blocked lens can
  // be thinner than a cell, and free centres on either side of it would
  // otherwise connect. (Off for the generated scenarios: their worlds are
  // fixed by the seed and must not change.)
  void checkEdges(const core::WallMap* map, double radius) {
    exact = map;
    exact_radius = radius;
    near_blocked.assign(blocked.size(), 0);
    for (int y = 0; y < ny; ++y) {
      for (int x = 0; x < nx; ++x) {
        for (int v = std::max(0, y - 1); v <= std::min(ny - 1, y + 1); ++v) {
          for (int u = std::max(0, x - 1); u <= std::min(nx - 1, x + 1); ++u)
            near_blocked[index(x, y)] |= blocked[index(u, v)];
        }
      }
    }
  }
  /// True if `to` is reached from `from` with discs of `radius` around
  /// `parked` blocked as well (robots standing there).
  bool connectsAround(Vec2 from, Vec2 to, const std::vector<Vec2>& parked, double radius) const {
    std::vector<std::uint8_t> mask = blocked;
    for (const Vec2& p : parked) {
      for (int y = clampY(p.y() - radius); y <= clampY(p.y() + radius); ++y) {
        for (int x = clampX(p.x() - radius); x <= clampX(p.x() + radius); ++x) {
          if (core::dist(centre(x, y), p) < radius) mask[index(x, y)] = 1;
        }
      }
    }
    std::vector<int> comp;
    label(comp, &mask);
    return comp[cellOf(from)] != 0 && comp[cellOf(from)] == comp[cellOf(to)];
  }
  bool edgeClear(std::size_t i, std::size_t j) const {
    if (!exact || (!near_blocked[i] && !near_blocked[j])) return true;
    return exact->segmentClear(centre(i), centre(j), exact_radius);
  }
  core::Box box;
  double res;
  const core::WallMap* exact = nullptr;
  double exact_radius = 0.0;
  std::vector<std::uint8_t> near_blocked;
  int nx = 1, ny = 1;
  std::vector<std::uint8_t> blocked;
};

// The cells of the largest labelled component (FreeGrid::label's numbering).
std::vector<std::size_t> largestComponent(const std::vector<int>& comp, int ncomp) {
  std::vector<std::size_t> size(static_cast<std::size_t>(ncomp) + 1, 0);
  for (int c : comp) ++size[static_cast<std::size_t>(c)];
  std::size_t largest = 0;
  for (std::size_t c = 1; c < size.size(); ++c) {
    if (size[c] > size[largest] || largest == 0) largest = c;
  }
  std::vector<std::size_t> pool;
  for (std::size_t i = 0; i < comp.size(); ++i) {
    if (largest > 0 && static_cast<std::size_t>(comp[i]) == largest) pool.push_back(i);
  }
  return pool;
}

// Automatic start/goal pairs (see scenarioOnWalls) in the largest component
// of `comp` (FreeGrid::label's), appended to s.starts / s.goals. `known`:
// the free space is a map's known-free cells (for the error text).
core::Result<void> pickPairs(const FreeGrid& g, const std::vector<int>& comp, int ncomp, int agents,
                             std::uint64_t seed, double robot_radius, bool known, Scenario& s) {
  const double res = g.res;
  const std::vector<std::size_t> pool = largestComponent(comp, ncomp);
  if (pool.size() < 2) {
    return core::makeError(std::string("the map has no ") + (known ? "known-" : "") +
                           "free space for a robot of radius " + std::to_string(robot_radius) + " m");
  }
  // Every start and goal keeps `apart` from every other one: robots standing
  // at their ends must not overlap (a patrol sends them back to their
  // starts). Before, goals were the farthest of 400 samples and clustered
  // in the far corners: three of 8 goals within 0.5 m of each other, so at
  // most one of those robots could ever arrive.
  const double apart = 2.0 * robot_radius + 0.5;
  // Nor may a robot standing at one of its ends cut another's way: on
  // building_31 (seed 1) a goal in a dead end lay behind another robot's goal
  // 1.9 m before it, and that robot stood there from its arrival on while
  // the other had no path for 5,860 steps. Every agent's goal must be
  // reached from its start with a disc blocked around every other agent's
  // start and goal (its body and the passing robot's clearance; a
  // patrol parks robots at both); the disc is `apart` (1.6 m for the
  // simulator's 0.55 m clearance), not the bare 2 radii, so that no path
  // has to squeeze past a standing robot (gdc-3ne, seed 1: a goal 1.6 m from
  // another's could be reached only through such a squeeze, and was not). A
  // new pair is the farthest candidate goal (or, see below, a far one) that
  // keeps this for itself and every pair placed before it; at most kChecks
  // candidates per agent are tried (each check floods the grid once per
  // placed agent).
  constexpr int kChecks = 200;
  std::vector<Vec2> taken;  // starts[0], goals[0], starts[1], ...
  const auto clear = [&](const Vec2& p) {
    return std::none_of(taken.begin(), taken.end(), [&](const Vec2& q) { return core::dist(p, q) < apart; });
  };
  // Agent k's ends, and every other end in `taken` plus extra.
  const auto free_way = [&](std::size_t k, Vec2 from, Vec2 to, std::initializer_list<Vec2> extra) {
    std::vector<Vec2> others(extra);
    for (std::size_t e = 0; e < taken.size(); ++e) {
      if (e / 2 != k) others.push_back(taken[e]);
    }
    return g.connectsAround(from, to, others, apart);
  };
  core::Rng rng(seed ^ 0xA11CE);
  for (int i = 0; i < agents; ++i) {
    const auto self = static_cast<std::size_t>(i);
    bool placed = false, cut = false;
    int checks = 0;
    for (int attempt = 0; attempt < 200 && !placed && checks < kChecks; ++attempt) {
      const Vec2 a = g.centre(pool[rng.below(pool.size())]);
      if (!clear(a)) continue;
      std::vector<Vec2> candidates;
      for (int k = 0; k < 400; ++k) {
        const Vec2 b = g.centre(pool[rng.below(pool.size())]);
        if (clear(b) && core::dist(a, b) >= apart) candidates.push_back(b);
      }
      std::stable_sort(candidates.begin(), candidates.end(),
                       [&](const Vec2& u, const Vec2& v) { return core::dist(a, u) > core::dist(a, v); });
      // The farthest three, then farther than 7/8, 3/4, 2/3 and half of
      // them: the farthest often share one dead end (a corridor's end).
      const std::size_t m = candidates.size();
      const std::size_t order[] = {0, 1, 2, m / 8, m / 4, m / 3, m / 2};
      for (std::size_t k = 0; k < std::size(order) && checks < kChecks && !placed; ++k) {
        if (order[k] >= m || (k > 0 && order[k] <= order[k - 1])) continue;
        ++checks;
        const Vec2 b = candidates[order[k]];
        bool ok = free_way(self, a, b, {});
        for (std::size_t j = 0; j < self && ok; ++j) ok = free_way(j, s.starts[j], s.goals[j], {a, b});
        if (!ok) {
          cut = true;
          continue;
        }
        s.starts.push_back(a);
        s.goals.push_back(b);
        taken.insert(taken.end(), {a, b});
        placed = true;
      }
    }
    if (!placed) {
      char region[64];
      std::snprintf(region, sizeof region, "%.1f m^2", static_cast<double>(pool.size()) * res * res);
      return core::makeError("the map's free space does not hold " + std::to_string(agents) +
                             " start/goal pairs " + std::to_string(apart) + " m apart" +
                             (cut ? " where no robot standing at its start or goal cuts another's way" : "") +
                             " (placed " + std::to_string(i) + "; the largest connected " +
                             (known ? "known-" : "") + "free region for the clearance " +
                             std::to_string(robot_radius) + " m has " + region + ")");
    }
  }
  return {};
}

}  // namespace

bool reachable(const core::WallMap& map, Vec2 from, Vec2 to, double radius, double resolution) {
  const FreeGrid g(map, radius, resolution);
  const std::size_t s = g.cellOf(from), t = g.cellOf(to);
  if (g.blocked[s] || g.blocked[t]) return false;
  std::vector<int> comp;
  g.label(comp);
  return comp[s] == comp[t];
}

MapCells mapCells(core::OccupancyGrid grid, double occupied_above, double free_below) {
  auto g = std::make_shared<const core::OccupancyGrid>(std::move(grid));
  // The cell under p (map frame), or nothing outside the grid.
  const double c = std::cos(g->origin.yaw), s = std::sin(g->origin.yaw);
  const auto cell = [g, c, s](core::Vec2 p) -> std::optional<std::int8_t> {
    const double dx = p.x() - g->origin.x, dy = p.y() - g->origin.y;
    const double gx = (c * dx + s * dy) / g->resolution, gy = (-s * dx + c * dy) / g->resolution;
    if (!(gx >= 0.0 && gy >= 0.0 && gx < g->width && gy < g->height)) return std::nullopt;
    return g->at(static_cast<std::uint32_t>(gx), static_cast<std::uint32_t>(gy));
  };
  MapCells m;
  m.solid = [cell, occupied_above](core::Vec2 p) {
    const auto v = cell(p);
    return v && *v > occupied_above;
  };
  m.known_free = [cell, free_below](core::Vec2 p) {
    const auto v = cell(p);
    return v && *v >= 0 && *v < free_below;
  };
  return m;
}

core::Result<Scenario> scenarioOnWalls(std::string name, core::WallMap walls, int agents,
                                       std::uint64_t seed, const std::vector<Vec2>& starts,
                                       const std::vector<Vec2>& goals, double robot_radius,
                                       std::optional<int> iterations, const MapCells& cells) {
  Scenario s;
  s.name = std::move(name);
  const double area = walls.bounds().width() * walls.bounds().height();
  // Table I density: 5K iterations on 32 x 32 m; 1 m step, 1.5 m on big maps.
  s.iterations = iterations ? *iterations
                            : static_cast<int>(std::clamp(5000.0 * area / 1024.0, 3000.0, 160000.0));
  s.step = area > 4000.0 ? 1.5 : 1.0;
  s.walls = std::move(walls);
  const double res = std::max(0.1, std::sqrt(area / 4e6));
  // Given pairs need only be out of walls and solid; automatic ones also lie
  // in and connect through known-free cells, with the robot's disc on them
  // (its centre and 8 points of its rim): a SLAM map's unknown exterior is
  // the largest "free" region otherwise, and its goals were the corners of
  // the bounding box, sometimes occupied pixels; the disc test keeps them
  // off the 1-2 pixel laser rays that reach out into the unknown.
  const bool automatic = starts.empty();
  std::array<Vec2, 8> rim;
  for (std::size_t k = 0; k < rim.size(); ++k) {
    const double a = static_cast<double>(k) * M_PI / 4.0;
    rim[k] = robot_radius * Vec2(std::cos(a), std::sin(a));
  }
  const auto known_disc = [&](Vec2 p) {
    return cells.known_free(p) &&
           std::all_of(rim.begin(), rim.end(), [&](const Vec2& d) { return cells.known_free(p + d); });
  };
  const SolidFn unplaceable = [&](Vec2 p) {
    return (cells.solid && cells.solid(p)) || (automatic && cells.known_free && !known_disc(p));
  };
  FreeGrid g(s.walls, robot_radius, res, unplaceable);
  g.checkEdges(&s.walls, robot_radius);
  std::vector<int> comp;
  const int ncomp = g.label(comp);
  s.walkable = cells.known_free;
  if (!automatic) {
    for (std::size_t i = 0; i < starts.size(); ++i) {
      const std::string which = "agent " + std::to_string(i);
      for (const auto& [p, what] : {std::pair{starts[i], "start"}, std::pair{goals[i], "goal"}}) {
        if (!s.walls.bounds().contains(p)) return core::makeError(which + " " + what + " lies outside the map");
        if (g.blocked[g.cellOf(p)]) return core::makeError(which + " " + what + " lies in or next to a wall");
      }
      if (comp[g.cellOf(starts[i])] != comp[g.cellOf(goals[i])]) {
        return core::makeError(which + ": the goal cannot be reached from the start");
      }
    }
    s.starts = starts;
    s.goals = goals;
    return s;
  }
  // Automatic: start/goal pairs in the largest free component, far apart.
  if (auto e = pickPairs(g, comp, ncomp, agents, seed, robot_radius, cells.known_free != nullptr, s); !e) {
    return e.error();
  }
  return s;
}

}  // namespace pecman::sim
