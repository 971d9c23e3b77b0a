// Maps for the benchmarks.
#pragma once

#include <string>

#include "shared/core/rng.hpp"
#include "shared/core/walls_io.hpp"

namespace pecman::bench {

/// tests/data/building41.walls: 32 x 32 m, 41 walls.
inline core::WallMap building41() {
  auto m = core::loadWallsFile(std::string(PECMAN_SOURCE_DIR) + "/tests/data/building41.walls");
  if (!m) throw std::runtime_error(m.error().message);
  return std::move(m).value();
}

/// A square map with the 4 outer walls and `walls - 4` random axis-aligned
/// interior walls 3..12 m long (deterministic for a seed). Not guaranteed
/// solvable; used to time tree construction on a large map.
inline core::WallMap randomWalls(double size, int walls, std::uint64_t seed) {
  core::WallMap m(core::Box{core::Vec2(0, 0), core::Vec2(size, size)});
  const core::Vec2 c[4] = {{0, 0}, {size, 0}, {size, size}, {0, size}};
  for (int i = 0; i < 4; ++i) (void)m.addWall(core::Segment{c[i], c[(i + 1) % 4]});
  core::Rng rng(seed);
  while (static_cast<int>(m.size()) < walls) {
    const core::Vec2 a(rng.uniform(2, size - 2), rng.uniform(2, size - 2));
    const double len = rng.uniform(3, 12);
    core::Vec2 b = rng.uniform() < 0.5 ? core::Vec2(a.x() + len, a.y()) : core::Vec2(a.x(), a.y() + len);
    b.x() = std::min(b.x(), size - 2);
    b.y() = std::min(b.y(), size - 2);
    (void)m.addWall(core::Segment{a, b});
  }
  return m;
}

}  // namespace pecman::bench
