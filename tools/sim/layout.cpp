#include "tools/sim/layout.hpp"

#include <algorithm>
#include <cmath>

namespace pecman::sim {

using core::Vec2;

void Layout::wall(double x1, double y1, double x2, double y2) {
  walls_.push_back(core::Segment{Vec2(x1, y1), Vec2(x2, y2)});
}

void Layout::outline() {
  wall(0, 0, w_, 0);
  wall(w_, 0, w_, h_);
  wall(w_, h_, 0, h_);
  wall(0, h_, 0, 0);
}

void Layout::wallWithDoors(Vec2 a, Vec2 b, std::vector<double> centres, double door) {
  const double len = core::dist(a, b);
  const Vec2 u = (b - a) / len;
  std::sort(centres.begin(), centres.end());
  double cursor = 0.0;
  for (double c : centres) {
    const double d0 = c - door / 2, d1 = c + door / 2;
    if (d0 < cursor + door * 0.5 || d1 > len - door * 0.5) continue;  // too close to an end
    walls_.push_back(core::Segment{a + u * cursor, a + u * d0});
    doors_.push_back(a + u * c);
    cursor = d1;
  }
  walls_.push_back(core::Segment{a + u * cursor, b});  // never empty: d1 <= len - door / 2
}

bool Layout::placeable(const core::Segment& s, double passage) const {
  for (const core::Vec2& d : doors_) {
    if (core::pointSegmentDistance(d, s) < passage + 0.5) return false;
  }
  for (const core::Segment& w : walls_) {
    const double d = core::segmentSegmentDistance(s, w);
    if (d <= 1e-9) {
      // Touching is fine only at the piece's own end (attached to a wall).
      const double ends =
          std::min(core::pointSegmentDistance(s.a, w), core::pointSegmentDistance(s.b, w));
      if (ends > 1e-9) return false;
      continue;
    }
    if (d < passage) return false;
  }
  return true;
}

bool Layout::furniture(const core::Box& room, core::Rng& rng, double passage, double min_len,
                       double max_len, int attempts) {
  for (int k = 0; k < attempts; ++k) {
    const double len = rng.uniform(min_len, max_len);
    const double x = rng.uniform(room.min.x() + passage, room.max.x() - passage);
    const double y = rng.uniform(room.min.y() + passage, room.max.y() - passage);
    core::Segment s;
    // Most pieces stand against a wall of the room (partitions, shelves,
    // closets); the rest stand free (desks, counters).
    switch (rng.below(6)) {
      case 0: s = {Vec2(room.min.x(), y), Vec2(room.min.x() + len, y)}; break;
      case 1: s = {Vec2(room.max.x() - len, y), Vec2(room.max.x(), y)}; break;
      case 2: s = {Vec2(x, room.min.y()), Vec2(x, room.min.y() + len)}; break;
      case 3: s = {Vec2(x, room.max.y() - len), Vec2(x, room.max.y())}; break;
      case 4: s = {Vec2(x, y), Vec2(x + len, y)}; break;
      default: s = {Vec2(x, y), Vec2(x, y + len)}; break;
    }
    if (!room.contains(s.a, 1e-9) || !room.contains(s.b, 1e-9)) continue;
    if (!placeable(s, passage)) continue;
    walls_.push_back(s);
    return true;
  }
  return false;
}

void Layout::fillTo(std::size_t target, const std::vector<core::Box>& rooms, core::Rng& rng,
                    double passage) {
  if (rooms.empty()) return;
  for (int guard = 0; walls_.size() < target && guard < 20000; ++guard) {
    const core::Box& room = rooms[rng.below(rooms.size())];
    const double span = std::min(room.width(), room.height());
    if (span < 2.0 * passage + 1.0) continue;
    furniture(room, rng, passage, 0.8, std::max(1.0, std::min(4.0, span - 2.0 * passage)), 8);
  }
}

core::WallMap Layout::toWallMap() const {
  core::WallMap m(core::Box{Vec2(0, 0), Vec2(w_, h_)});
  for (const core::Segment& s : walls_) {
    core::Segment c = s;
    c.a.x() = std::clamp(c.a.x(), 0.0, w_);
    c.b.x() = std::clamp(c.b.x(), 0.0, w_);
    c.a.y() = std::clamp(c.a.y(), 0.0, h_);
    c.b.y() = std::clamp(c.b.y(), 0.0, h_);
    (void)m.addWall(c);
  }
  return m;
}

}  // namespace pecman::sim
