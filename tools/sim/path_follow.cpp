#include "tools/sim/path_follow.hpp"

#include <limits>

namespace pecman::sim {

core::Vec2 advanceAlong(const std::vector<core::Vec2>& polyline, double distance) {
  if (polyline.empty()) return core::Vec2(0, 0);
  double left = distance;
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
    const double seg = core::dist(polyline[i], polyline[i + 1]);
    if (left <= seg) {
      return seg > 0.0 ? core::Vec2(polyline[i] + (polyline[i + 1] - polyline[i]) * (left / seg))
                       : polyline[i];
    }
    left -= seg;
  }
  return polyline.back();
}

core::Vec2 lookaheadPoint(const std::vector<core::Vec2>& polyline, const core::Vec2& pos,
                          double lookahead) {
  if (polyline.size() < 2) return polyline.empty() ? pos : polyline.front();
  std::size_t best_i = 0;
  double best_t = 0.0, best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
    const core::Segment s{polyline[i], polyline[i + 1]};
    const double t = core::closestParam(s, pos);
    const double d = core::dist(s.at(t), pos);
    if (d < best_d) {
      best_d = d;
      best_i = i;
      best_t = t;
    }
  }
  std::vector<core::Vec2> rest;
  rest.reserve(polyline.size() - best_i);
  rest.push_back(core::Segment{polyline[best_i], polyline[best_i + 1]}.at(best_t));
  for (std::size_t i = best_i + 1; i < polyline.size(); ++i) rest.push_back(polyline[i]);
  return advanceAlong(rest, lookahead);
}

}  // namespace pecman::sim
