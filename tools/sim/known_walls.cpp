#include "tools/sim/known_walls.hpp"

#include <algorithm>
#include <cmath>

namespace pecman::sim {

KnownWalls::KnownWalls(const std::vector<core::Segment>& walls, double cell)
    : walls_(&walls), cell_(cell > 0.0 ? cell : 0.5), known_(walls.size()) {
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const double len = walls[w].length();
    known_[w].assign(std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(len / cell_))), 0);
  }
}

std::uint32_t KnownWalls::cellAt(std::size_t w, double t) const {
  const double len = (*walls_)[w].length();
  const auto n = static_cast<std::uint32_t>(known_[w].size());
  const double c = std::floor(std::clamp(t, 0.0, 1.0) * len / cell_);
  return std::min(n - 1, static_cast<std::uint32_t>(std::max(0.0, c)));
}

std::size_t KnownWalls::mark(std::size_t w, std::uint32_t c0, std::uint32_t c1,
                             std::vector<std::pair<std::uint32_t, std::uint32_t>>& fresh) {
  if (c1 < c0) std::swap(c0, c1);
  auto& k = known_[w];
  c1 = std::min<std::uint32_t>(c1, static_cast<std::uint32_t>(k.size() - 1));
  const std::size_t before = fresh.size();
  bool open = false;
  for (std::uint32_t c = c0; c <= c1; ++c) {
    if (k[c]) {
      open = false;
      continue;
    }
    k[c] = 1;
    if (open) {
      fresh.back().second = c;
    } else {
      fresh.emplace_back(c, c);
      open = true;
    }
  }
  return fresh.size() - before;
}

core::Segment KnownWalls::piece(std::size_t w, std::uint32_t c0, std::uint32_t c1) const {
  const core::Segment& s = (*walls_)[w];
  const double len = s.length();
  if (len <= 0.0) return s;
  const double t0 = std::min(1.0, c0 * cell_ / len);
  const double t1 = std::min(1.0, (c1 + 1) * cell_ / len);
  return core::Segment{s.at(t0), s.at(t1)};
}

double KnownWalls::knownFraction(std::size_t w) const {
  const auto& k = known_[w];
  return static_cast<double>(std::count(k.begin(), k.end(), 1)) / static_cast<double>(k.size());
}

}  // namespace pecman::sim
