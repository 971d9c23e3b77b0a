#include "central/coord/geometry_util.hpp"

#include <algorithm>
#include <limits>

namespace pecman::coord::detail {

double polylineClosest(std::span<const Vec2> line, const Vec2& p, Vec2* closest, Vec2* tangent,
                       double* param) {
  double best = std::numeric_limits<double>::infinity();
  if (line.empty()) return best;
  Vec2 best_q = line.front();
  Vec2 best_t(0.0, 0.0);
  double best_s = 0.0;
  double s0 = 0.0;
  if (line.size() == 1) best = core::dist(line.front(), p);
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const core::Segment seg{line[i], line[i + 1]};
    const double len = seg.length();
    const double t = core::closestParam(seg, p);
    const Vec2 q = seg.at(t);
    const double d = core::dist(q, p);
    if (d < best - 1e-12) {
      best = d;
      best_q = q;
      best_t = unitOrZero(seg.b - seg.a);
      best_s = s0 + t * len;
    }
    s0 += len;
  }
  if (closest) *closest = best_q;
  if (tangent) *tangent = best_t;
  if (param) *param = best_s;
  return best;
}

Vec2 carrot(std::span<const Vec2> path, const Vec2& pos, double lookahead) {
  if (path.empty()) return pos;
  if (path.size() == 1) return path.front();
  double s = 0.0;
  polylineClosest(path, pos, nullptr, nullptr, &s);
  double left = s + lookahead;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double len = core::dist(path[i], path[i + 1]);
    if (left <= len) {
      return len > 0.0 ? Vec2(path[i] + (path[i + 1] - path[i]) * (left / len)) : path[i];
    }
    left -= len;
  }
  return path.back();
}

Vec2 alongPath(std::span<const Vec2> path, double distance, const Vec2& fallback) {
  if (path.size() < 2) return fallback;
  double left = distance;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double len = core::dist(path[i], path[i + 1]);
    if (left <= len) {
      return len > 0.0 ? Vec2(path[i] + (path[i + 1] - path[i]) * (left / len)) : path[i];
    }
    left -= len;
  }
  return path.back();
}

bool moveClear(const core::WallMap* walls, const Vec2& a, const Vec2& b, double r) {
  if (walls == nullptr) return true;
  if (!walls->bounds().contains(b, 1e-9)) return false;
  if (walls->segmentClear(a, b, r)) return true;
  // Already closer than r to a wall: allowed only if it gets no closer.
  const double now = walls->nearestWallDistance(a, r);
  if (now >= r) return false;
  return walls->segmentClear(a, b, std::max(0.0, now - 1e-6));
}

}  // namespace pecman::coord::detail
