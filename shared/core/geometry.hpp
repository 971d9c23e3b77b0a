// Plane geometry: Vec2, Segment, Circle, Box and the distance/intersection
// primitives the planner, the simulator and the perception code share.
//
// Units are metres, frames are whatever the caller uses (all inputs in one
// frame). Every function is total: degenerate input (zero-length segments,
// parallel or collinear segments, zero radius) gives the geometrically right
// answer instead of NaN. NaN inputs give unspecified (but non-crashing) results;
// callers validate at their boundary.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <optional>

namespace pecman::core {

using Vec2 = Eigen::Vector2d;

inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
inline double dist(const Vec2& a, const Vec2& b) { return (a - b).norm(); }
inline double dist2(const Vec2& a, const Vec2& b) { return (a - b).squaredNorm(); }

struct Segment {
  Vec2 a{0.0, 0.0};
  Vec2 b{0.0, 0.0};
  double length() const { return (b - a).norm(); }
  Vec2 at(double t) const { return a + t * (b - a); }
};

struct Circle {
  Vec2 c{0.0, 0.0};
  double r = 0.0;
};

/// Axis-aligned box [min, max].
struct Box {
  Vec2 min{0.0, 0.0};
  Vec2 max{0.0, 0.0};
  double width() const { return max.x() - min.x(); }
  double height() const { return max.y() - min.y(); }
  bool contains(const Vec2& p, double tol = 0.0) const {
    return p.x() >= min.x() - tol && p.x() <= max.x() + tol && p.y() >= min.y() - tol &&
           p.y() <= max.y() + tol;
  }
};

/// Parameter t in [0, 1] of the point of `s` closest to `p`.
double closestParam(const Segment& s, const Vec2& p);
/// Distance from p to segment s (distance to a if s is a point).
double pointSegmentDistance(const Vec2& p, const Segment& s);
/// True if the closed segments share at least one point (touching and
/// collinear overlap included).
bool segmentsIntersect(const Segment& s, const Segment& t);
/// The intersection point if the segments cross at a single point; for
/// collinear overlap, the point of the overlap closest to s.a; nullopt if
/// they do not meet.
std::optional<Vec2> segmentIntersection(const Segment& s, const Segment& t);
/// Smallest distance between two closed segments (0 if they intersect).
double segmentSegmentDistance(const Segment& s, const Segment& t);
/// segmentSegmentDistance(s, t) < r without square roots; for r <= 0, whether
/// the segments touch at all.
bool segmentsCloserThan(const Segment& s, const Segment& t, double r);
/// Squared distance from p to segment s.
double pointSegmentDistance2(const Vec2& p, const Segment& s);
/// True if the segment comes closer than `r` to the circle's centre plus its radius.
bool segmentHitsCircle(const Segment& s, const Circle& c, double inflate = 0.0);
/// Distance t >= 0 along the ray origin + t*dir (dir need not be unit; t is in
/// units of |dir|) to the first point of the segment, or nullopt. A ray along a
/// collinear segment hits its nearest point.
std::optional<double> raySegment(const Vec2& origin, const Vec2& dir, const Segment& s);
/// Distance along the unit ray to the first intersection with a circle, or nullopt.
std::optional<double> rayCircle(const Vec2& origin, const Vec2& unit_dir, const Circle& c);
/// Part of `s` inside the box (Liang-Barsky), nullopt if none.
std::optional<Segment> clipToBox(const Segment& s, const Box& box);

inline bool isFinite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

}  // namespace pecman::core
