#include "tools/sim/corridor/orca_lp.hpp"

#include <algorithm>
#include <cmath>

namespace pecman::sim::corridor {

namespace {

constexpr double kEps = 1e-9;

// Optimum on the boundary line of planes[i], subject to planes[0..i) and the
// speed disc. False if that line has no feasible point.
bool solveOnLine(std::span<const HalfPlane> planes, std::size_t i, double max_speed,
                 const Vec2& pref, bool maximise_along, Vec2& v) {
  const HalfPlane& h = planes[i];
  const Vec2 p = h.n * h.c;              // a point of the line (|n| = 1)
  const Vec2 d(h.n.y(), -h.n.x());       // its direction
  // Speed disc: |p + t d|^2 <= R^2.
  const double pd = p.dot(d);
  const double disc = pd * pd + max_speed * max_speed - p.squaredNorm();
  if (disc < 0.0) return false;
  const double root = std::sqrt(disc);
  double lo = -pd - root;
  double hi = -pd + root;
  for (std::size_t j = 0; j < i; ++j) {
    const HalfPlane& g = planes[j];
    const double a = g.n.dot(d);         // g: a * t >= g.c - g.n . p
    const double b = g.c - g.n.dot(p);
    if (std::abs(a) < kEps) {
      if (b > kEps) return false;        // parallel and on the wrong side
      continue;
    }
    if (a > 0.0) {
      lo = std::max(lo, b / a);
    } else {
      hi = std::min(hi, b / a);
    }
    if (lo > hi + kEps) return false;
  }
  hi = std::max(hi, lo);
  double t;
  if (maximise_along) {
    t = pref.dot(d) > 0.0 ? hi : lo;
  } else {
    t = std::clamp((pref - p).dot(d), lo, hi);
  }
  v = p + t * d;
  return true;
}

}  // namespace

std::size_t solveLp2(std::span<const HalfPlane> planes, double max_speed, const Vec2& pref,
                     bool maximise_along, Vec2& v) {
  if (maximise_along) {
    v = pref * max_speed;
  } else if (pref.squaredNorm() > max_speed * max_speed) {
    v = pref.normalized() * max_speed;
  } else {
    v = pref;
  }
  for (std::size_t i = 0; i < planes.size(); ++i) {
    if (planes[i].violation(v) <= kEps) continue;
    const Vec2 keep = v;
    if (!solveOnLine(planes, i, max_speed, pref, maximise_along, v)) {
      v = keep;
      return i;
    }
  }
  return planes.size();
}

void solveLp3(std::span<const HalfPlane> planes, std::size_t hard, std::size_t first_failed,
              double max_speed, Vec2& v, std::vector<HalfPlane>& scratch) {
  double worst = 0.0;  // largest violation among the soft planes handled so far
  for (std::size_t i = first_failed; i < planes.size(); ++i) {
    const HalfPlane& hi = planes[i];
    if (hi.violation(v) <= worst + kEps) continue;
    // Keep the hard planes; for each earlier soft plane j, require that v
    // violates j no more than i: (n_j - n_i) . v >= c_j - c_i.
    scratch.assign(planes.begin(), planes.begin() + static_cast<std::ptrdiff_t>(hard));
    for (std::size_t j = hard; j < i; ++j) {
      const HalfPlane& hj = planes[j];
      const Vec2 n = hj.n - hi.n;
      const double len = n.norm();
      if (len < kEps) continue;  // parallel, same side: j never violated more than i here
      scratch.push_back(HalfPlane{n / len, (hj.c - hi.c) / len});
    }
    Vec2 candidate = v;
    // Maximise n_i . v: the least violation of plane i under those limits.
    if (solveLp2(scratch, max_speed, hi.n, true, candidate) == scratch.size()) v = candidate;
    worst = hi.violation(v);
  }
}

}  // namespace pecman::sim::corridor
