// Small plane-geometry helpers of the coordination layer (internal).
#pragma once

#include <cmath>
#include <span>

#include "shared/core/geometry.hpp"
#include "shared/core/wall_map.hpp"

namespace pecman::coord::detail {

using core::Vec2;

/// Left normal of a direction (rotated +90 degrees).
inline Vec2 perpLeft(const Vec2& d) { return Vec2(-d.y(), d.x()); }

/// Unit vector along v, or zero if |v| is (almost) zero.
inline Vec2 unitOrZero(const Vec2& v) {
  const double n = v.norm();
  return n > 1e-12 ? Vec2(v / n) : Vec2(0.0, 0.0);
}

/// Closest point of a polyline to p. `tangent` is the unit direction of the
/// segment it lies on (zero for a single point); `param` the arc length from
/// the polyline's start to it. Returns the distance (inf for an empty line).
double polylineClosest(std::span<const Vec2> line, const Vec2& p, Vec2* closest, Vec2* tangent,
                       double* param);

/// The point `lookahead` metres along `path` beyond its point closest to
/// `pos` (the pure-pursuit carrot); `pos` itself for an empty path.
Vec2 carrot(std::span<const Vec2> path, const Vec2& pos, double lookahead);

/// The point `distance` metres along `path` from its first point (the last
/// point if the path is shorter; `fallback` if it has fewer than two points).
Vec2 alongPath(std::span<const Vec2> path, double distance, const Vec2& fallback);

/// True if a disc of radius r can slide from a to b without touching a wall
/// (walls == nullptr: always). A disc that already is closer than r to a wall
/// may move as long as it does not get closer than it is.
bool moveClear(const core::WallMap* walls, const Vec2& a, const Vec2& b, double r);

/// Smallest lambda >= 0 such that |c + lambda * d - p| >= req (d a unit vector).
inline double clearAlong(const Vec2& c, const Vec2& d, const Vec2& p, double req) {
  const Vec2 w = c - p;
  const double x = w.dot(d);
  const double h2 = std::max(0.0, w.squaredNorm() - x * x);
  if (h2 >= req * req) return 0.0;
  return std::max(0.0, std::sqrt(req * req - h2) - x);
}

}  // namespace pecman::coord::detail
