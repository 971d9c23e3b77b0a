#include "tools/sim/known_walls.hpp"

#include <algorithm>

namespace pecman::sim {

std::size_t KnownWalls::add(std::size_t w, double t0, double t1,
                            std::vector<std::pair<double, double>>& fresh) {
  if (t1 < t0) std::swap(t0, t1);
  t0 = std::clamp(t0, 0.0, 1.0);
  t1 = std::clamp(t1, 0.0, 1.0);
  auto& iv = known_[w];
  const std::size_t before = fresh.size();
  // Uncovered parts of [t0, t1].
  double cursor = t0;
  for (const auto& [a, b] : iv) {
    if (b < cursor) continue;
    if (a > t1) break;
    if (a > cursor) fresh.emplace_back(cursor, a);
    cursor = std::max(cursor, b);
    if (cursor >= t1) break;
  }
  if (cursor < t1) fresh.emplace_back(cursor, t1);
  // Merge [t0, t1] into the list.
  std::vector<std::pair<double, double>> merged;
  merged.reserve(iv.size() + 1);
  bool placed = false;
  for (const auto& seg : iv) {
    if (seg.second < t0) {
      merged.push_back(seg);
    } else if (seg.first > t1) {
      if (!placed) {
        merged.emplace_back(t0, t1);
        placed = true;
      }
      merged.push_back(seg);
    } else {
      t0 = std::min(t0, seg.first);
      t1 = std::max(t1, seg.second);
    }
  }
  if (!placed) merged.emplace_back(t0, t1);
  iv.swap(merged);
  return fresh.size() - before;
}

double KnownWalls::knownFraction(std::size_t w) const {
  double sum = 0.0;
  for (const auto& [a, b] : known_[w]) sum += b - a;
  return sum;
}

}  // namespace pecman::sim
