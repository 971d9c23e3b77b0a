#include "shared/core/geometry.hpp"

namespace pecman::core {
namespace {

// Sign of the orientation with a tolerance relative to the magnitudes, so
// nearly collinear configurations count as collinear.
int orientSign(const Vec2& a, const Vec2& b, const Vec2& c) {
  const Vec2 ab = b - a;
  const Vec2 ac = c - a;
  const double o = cross(ab, ac);
  const double scale = ab.squaredNorm() + ac.squaredNorm();
  const double eps = 1e-12 * scale;
  if (o > eps) return 1;
  if (o < -eps) return -1;
  return 0;
}

bool onSegmentCollinear(const Vec2& a, const Vec2& b, const Vec2& p) {
  return p.x() >= std::min(a.x(), b.x()) - 1e-12 && p.x() <= std::max(a.x(), b.x()) + 1e-12 &&
         p.y() >= std::min(a.y(), b.y()) - 1e-12 && p.y() <= std::max(a.y(), b.y()) + 1e-12;
}

}  // namespace

double closestParam(const Segment& s, const Vec2& p) {
  const Vec2 d = s.b - s.a;
  const double len2 = d.squaredNorm();
  if (len2 <= 0.0) return 0.0;
  return std::clamp((p - s.a).dot(d) / len2, 0.0, 1.0);
}

double pointSegmentDistance(const Vec2& p, const Segment& s) {
  return std::sqrt(pointSegmentDistance2(p, s));
}

double pointSegmentDistance2(const Vec2& p, const Segment& s) {
  const double dx = s.b.x() - s.a.x(), dy = s.b.y() - s.a.y();
  const double px = p.x() - s.a.x(), py = p.y() - s.a.y();
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? (px * dx + py * dy) / len2 : 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  const double ex = px - t * dx, ey = py - t * dy;
  return ex * ex + ey * ey;
}

bool segmentsIntersect(const Segment& s, const Segment& t) {
  const int o1 = orientSign(s.a, s.b, t.a);
  const int o2 = orientSign(s.a, s.b, t.b);
  const int o3 = orientSign(t.a, t.b, s.a);
  const int o4 = orientSign(t.a, t.b, s.b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  if (o1 == 0 && onSegmentCollinear(s.a, s.b, t.a)) return true;
  if (o2 == 0 && onSegmentCollinear(s.a, s.b, t.b)) return true;
  if (o3 == 0 && onSegmentCollinear(t.a, t.b, s.a)) return true;
  if (o4 == 0 && onSegmentCollinear(t.a, t.b, s.b)) return true;
  return false;
}

std::optional<Vec2> segmentIntersection(const Segment& s, const Segment& t) {
  if (!segmentsIntersect(s, t)) return std::nullopt;
  const Vec2 r = s.b - s.a;
  const Vec2 q = t.b - t.a;
  const double den = cross(r, q);
  const double scale = r.norm() * q.norm();
  if (scale > 0.0 && std::abs(den) > 1e-12 * scale) {
    return s.at(std::clamp(cross(t.a - s.a, q) / den, 0.0, 1.0));
  }
  // Collinear overlap or a degenerate segment: of the endpoints lying on both
  // segments, the one closest to s.a.
  const double tol = 1e-9 * std::max({1.0, r.norm(), q.norm()});
  std::optional<Vec2> best;
  double best_param = 2.0;
  for (const Vec2& p : {s.a, s.b, t.a, t.b}) {
    if (pointSegmentDistance(p, s) <= tol && pointSegmentDistance(p, t) <= tol) {
      const double param = closestParam(s, p);
      if (param < best_param) {
        best_param = param;
        best = p;
      }
    }
  }
  return best ? best : std::optional<Vec2>(s.a);
}

double segmentSegmentDistance(const Segment& s, const Segment& t) {
  const int o1 = orientSign(s.a, s.b, t.a);
  const int o2 = orientSign(s.a, s.b, t.b);
  const int o3 = orientSign(t.a, t.b, s.a);
  const int o4 = orientSign(t.a, t.b, s.b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return 0.0;
  return std::min(std::min(pointSegmentDistance(s.a, t), pointSegmentDistance(s.b, t)),
                  std::min(pointSegmentDistance(t.a, s), pointSegmentDistance(t.b, s)));
}

bool segmentsCloserThan(const Segment& s, const Segment& t, double r) {
  if (r <= 0.0) return segmentsIntersect(s, t);  // a point robot may not touch a wall
  const double r2 = r * r;
  if (pointSegmentDistance2(s.a, t) < r2 || pointSegmentDistance2(s.b, t) < r2 ||
      pointSegmentDistance2(t.a, s) < r2 || pointSegmentDistance2(t.b, s) < r2) {
    return true;
  }
  const int o1 = orientSign(s.a, s.b, t.a);
  const int o2 = orientSign(s.a, s.b, t.b);
  const int o3 = orientSign(t.a, t.b, s.a);
  const int o4 = orientSign(t.a, t.b, s.b);
  return o1 * o2 < 0 && o3 * o4 < 0;
}

bool segmentHitsCircle(const Segment& s, const Circle& c, double inflate) {
  return pointSegmentDistance(c.c, s) < c.r + inflate;
}

std::optional<double> raySegment(const Vec2& origin, const Vec2& dir, const Segment& s) {
  const Vec2 q = s.b - s.a;
  const double den = cross(dir, q);
  const Vec2 w = s.a - origin;
  const double scale = dir.norm() * std::max(q.norm(), 1e-300);
  if (std::abs(den) > 1e-12 * scale) {
    const double t = cross(w, q) / den;
    const double u = cross(w, dir) / den;
    if (t >= 0.0 && u >= -1e-12 && u <= 1.0 + 1e-12) return t;
    return std::nullopt;
  }
  // Parallel. Only a collinear segment (or a point on the ray) can be hit.
  const double d2 = dir.squaredNorm();
  if (d2 <= 0.0) return std::nullopt;
  if (std::abs(cross(w, dir)) > 1e-12 * std::max(1.0, w.norm()) * dir.norm()) return std::nullopt;
  const double ta = w.dot(dir) / d2;
  const double tb = (s.b - origin).dot(dir) / d2;
  if (ta < 0.0 && tb < 0.0) return std::nullopt;
  if (ta <= 0.0 || tb <= 0.0) return 0.0;  // origin lies on the segment
  return std::min(ta, tb);
}

std::optional<double> rayCircle(const Vec2& origin, const Vec2& unit_dir, const Circle& c) {
  const Vec2 m = origin - c.c;
  const double b = m.dot(unit_dir);
  const double cc = m.squaredNorm() - c.r * c.r;
  if (cc > 0.0 && b > 0.0) return std::nullopt;
  const double disc = b * b - cc;
  if (disc < 0.0) return std::nullopt;
  const double t = -b - std::sqrt(disc);
  return t < 0.0 ? 0.0 : t;
}

std::optional<Segment> clipToBox(const Segment& s, const Box& box) {
  double t0 = 0.0;
  double t1 = 1.0;
  const Vec2 d = s.b - s.a;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {s.a.x() - box.min.x(), box.max.x() - s.a.x(), s.a.y() - box.min.y(),
                       box.max.y() - s.a.y()};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return std::nullopt;
      continue;
    }
    const double r = q[i] / p[i];
    if (p[i] < 0.0) {
      t0 = std::max(t0, r);
    } else {
      t1 = std::min(t1, r);
    }
    if (t0 > t1) return std::nullopt;
  }
  return Segment{s.at(t0), s.at(t1)};
}

}  // namespace pecman::core
