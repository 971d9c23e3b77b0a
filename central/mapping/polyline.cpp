#include "central/mapping/polyline.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace pecman::mapping {
namespace {

using core::Vec2;

constexpr double kMinCornerSin = 0.2588;  // sin 15 deg: flatter corners are not intersected

double chordDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  return core::pointSegmentDistance(p, core::Segment{a, b});
}

// A fitted line: centroid and unit direction.
struct Line {
  Vec2 c;
  Vec2 u;
};

// Least-squares line through the polyline pts[i] -> pts[i+1] -> ... -> pts[j]
// (indices mod n), weighting the chain uniformly by length and leaving out
// `trim` of its length at both ends (where it turns into the next edge).
Line fitChain(std::span<const Vec2> pts, std::size_t i, std::size_t j, double trim) {
  const std::size_t n = pts.size();
  double total = 0.0;
  for (std::size_t k = i; k != j; k = (k + 1) % n) total += core::dist(pts[k], pts[(k + 1) % n]);
  const Vec2 chord = pts[j] - pts[i];
  const Vec2 dir = chord.norm() > 0 ? Vec2(chord.normalized()) : Vec2(1, 0);
  if (total == 0.0) return Line{pts[i], dir};
  trim = std::min(trim, 0.25 * total);
  const double lo = trim, hi = total - trim;
  double len = 0.0, at = 0.0;
  Vec2 m1 = Vec2::Zero();
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t k = i; k != j; k = (k + 1) % n) {
    const Vec2& p0 = pts[k];
    const Vec2 d0 = pts[(k + 1) % n] - p0;
    const double l0 = d0.norm();
    const double a = std::max(lo, at), b = std::min(hi, at + l0);
    at += l0;
    if (l0 == 0.0 || b <= a) continue;
    // The part of this piece inside [lo, hi]: p + t d, t in [0, 1], length l.
    const Vec2 p = p0 + d0 * ((a - (at - l0)) / l0);
    const Vec2 d = d0 * ((b - a) / l0);
    const double l = b - a;
    m1 += l * (p + 0.5 * d);
    sxx += l * (p.x() * p.x() + p.x() * d.x() + d.x() * d.x() / 3.0);
    syy += l * (p.y() * p.y() + p.y() * d.y() + d.y() * d.y() / 3.0);
    sxy += l * (p.x() * p.y() + 0.5 * (p.x() * d.y() + d.x() * p.y()) + d.x() * d.y() / 3.0);
    len += l;
  }
  if (len == 0.0) return Line{pts[i], dir};
  const Vec2 c = m1 / len;
  const double cxx = sxx / len - c.x() * c.x();
  const double cyy = syy / len - c.y() * c.y();
  const double cxy = sxy / len - c.x() * c.y();
  const double angle = 0.5 * std::atan2(2.0 * cxy, cxx - cyy);
  Vec2 u(std::cos(angle), std::sin(angle));
  if (u.dot(chord) < 0.0) u = -u;
  return Line{c, u};
}

Vec2 project(const Line& l, const Vec2& p) {
  return l.c + l.u * l.u.dot(p - l.c);
}

// Where the fitted lines before and after vertex p meet, or p itself.
Vec2 refinedVertex(const Line& in, const Line& out, const Vec2& p, double eps) {
  const double s = core::cross(in.u, out.u);
  if (std::abs(s) > kMinCornerSin) {
    const double t = core::cross(out.c - in.c, out.u) / s;
    const Vec2 x = in.c + t * in.u;
    if (core::dist(x, p) <= eps) return x;
  }
  const Vec2 mid = 0.5 * (project(in, p) + project(out, p));
  return core::dist(mid, p) <= eps ? mid : p;
}

}  // namespace

std::vector<std::size_t> rdpClosed(std::span<const Vec2> pts, double eps) {
  const std::size_t n = pts.size();
  if (n == 0) return {};
  std::size_t far = 0;
  double far_d = 0.0;
  for (std::size_t k = 1; k < n; ++k) {
    const double d = core::dist2(pts[k], pts[0]);
    if (d > far_d) {
      far_d = d;
      far = k;
    }
  }
  if (far == 0) return {0};
  std::vector<char> keep(n, 0);
  keep[0] = keep[far] = 1;
  // Chains (i, j) with j possibly == n (meaning index 0), explicit stack.
  std::vector<std::pair<std::size_t, std::size_t>> stack = {{0, far}, {far, n}};
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    const Vec2& a = pts[i];
    const Vec2& b = pts[j % n];
    double best = -1.0;
    std::size_t m = i;
    for (std::size_t k = i + 1; k < j; ++k) {
      const double d = chordDistance(pts[k], a, b);
      if (d > best) {
        best = d;
        m = k;
      }
    }
    if (best > eps) {
      keep[m] = 1;
      stack.emplace_back(i, m);
      stack.emplace_back(m, j);
    }
  }
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < n; ++k) {
    if (keep[k]) out.push_back(k);
  }
  return out;
}

std::vector<Vec2> simplifyClosed(std::span<const Vec2> pts, double eps, bool refit) {
  const std::vector<std::size_t> idx = rdpClosed(pts, eps);
  std::vector<Vec2> out;
  out.reserve(idx.size());
  if (idx.size() <= 1 || !refit) {
    for (const std::size_t k : idx) out.push_back(pts[k]);
    return out;
  }
  const std::size_t v = idx.size();
  if (v == 2) {  // there and back: one line through the whole contour
    const Line l = fitChain(pts, idx[0], idx[1], eps);
    for (const std::size_t k : idx) {
      const Vec2 q = project(l, pts[k]);
      out.push_back(core::dist(q, pts[k]) <= eps ? q : pts[k]);
    }
    return out;
  }
  std::vector<Line> edges(v);
  for (std::size_t e = 0; e < v; ++e) edges[e] = fitChain(pts, idx[e], idx[(e + 1) % v], eps);
  for (std::size_t k = 0; k < v; ++k) {
    out.push_back(refinedVertex(edges[(k + v - 1) % v], edges[k], pts[idx[k]], eps));
  }
  return out;
}

}  // namespace pecman::mapping
