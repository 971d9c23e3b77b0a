#include "central/mapping/wall_diff.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "central/mapping/segment_grid.hpp"

namespace pecman::mapping {
namespace {

using core::Segment;
using core::Vec2;
using Interval = std::pair<double, double>;

constexpr double kDegenerate = 1e-12;  // [m] shorter segments are points

bool finite(const Segment& s) {
  return core::isFinite(s.a) && core::isFinite(s.b);
}

// Narrows [lo_t, hi_t] to the t where lo <= c0 + t c1 <= hi. False if empty.
bool clipLinear(double c0, double c1, double lo, double hi, double& lo_t, double& hi_t) {
  if (std::abs(c1) < 1e-15) return c0 >= lo && c0 <= hi;
  double t0 = (lo - c0) / c1;
  double t1 = (hi - c0) / c1;
  if (t0 > t1) std::swap(t0, t1);
  lo_t = std::max(lo_t, t0);
  hi_t = std::min(hi_t, t1);
  return lo_t <= hi_t;
}

// The part of s (as t in [0, 1]) inside k's band, if s and k are parallel enough.
std::optional<Interval> bandInterval(const Segment& s, const Segment& k, double tol,
                                     double sin_max) {
  const Vec2 ds = s.b - s.a;
  const Vec2 dk = k.b - k.a;
  const double ls = ds.norm();
  const double lk = dk.norm();
  if (lk < kDegenerate || ls < kDegenerate) return std::nullopt;
  if (std::abs(core::cross(ds, dk)) > sin_max * ls * lk) return std::nullopt;
  const Vec2 uk = dk / lk;
  const Vec2 nk(-uk.y(), uk.x());
  const Vec2 r = s.a - k.a;
  double lo = 0.0;
  double hi = 1.0;
  if (!clipLinear(r.dot(uk), ds.dot(uk), 0.0, lk, lo, hi)) return std::nullopt;
  if (!clipLinear(r.dot(nk), ds.dot(nk), -tol, tol, lo, hi)) return std::nullopt;
  return Interval{lo, hi};
}

// Sorts and merges intervals whose gap is below eps (in t).
void mergeIntervals(std::vector<Interval>& iv, double eps) {
  std::sort(iv.begin(), iv.end());
  std::size_t w = 0;
  for (std::size_t i = 0; i < iv.size(); ++i) {
    if (w > 0 && iv[i].first <= iv[w - 1].second + eps) {
      iv[w - 1].second = std::max(iv[w - 1].second, iv[i].second);
    } else {
      iv[w++] = iv[i];
    }
  }
  iv.resize(w);
}

// Appends the uncovered pieces of s (given its merged covered intervals).
void emitPieces(const Segment& s, const std::vector<Interval>& covered, const DiffParams& p,
                std::vector<Segment>& out) {
  if (covered.empty()) {
    out.push_back(s);
    return;
  }
  const double len = s.length();
  const double grow = p.overlap / len;
  auto point = [&](double t) { return t <= 0.0 ? s.a : t >= 1.0 ? s.b : s.at(t); };
  double start = 0.0;
  auto piece = [&](double a, double b) {
    const double plen = (b - a) * len;
    if (plen <= 1e-9 || plen < p.min_length) return;
    const double a2 = a > 0.0 ? std::max(0.0, a - grow) : 0.0;
    const double b2 = b < 1.0 ? std::min(1.0, b + grow) : 1.0;
    out.push_back(Segment{point(a2), point(b2)});
  };
  for (const Interval& c : covered) {
    if (c.first > start) piece(start, std::min(c.first, 1.0));
    start = std::max(start, c.second);
  }
  if (start < 1.0) piece(start, 1.0);
}

// Diffs one new segment against the candidate known segments.
template <class Known>
void diffOne(const Segment& s, const Known& known, const std::vector<std::uint32_t>& cand,
             const DiffParams& p, double sin_max, std::vector<Interval>& scratch,
             std::vector<Segment>& out) {
  if (s.length() < kDegenerate) {
    for (const std::uint32_t k : cand) {
      if (core::pointSegmentDistance(s.a, known[k]) <= p.tolerance) return;
    }
    out.push_back(s);
    return;
  }
  scratch.clear();
  for (const std::uint32_t k : cand) {
    if (auto iv = bandInterval(s, known[k], p.tolerance, sin_max)) scratch.push_back(*iv);
  }
  mergeIntervals(scratch, 1e-9 / s.length());
  emitPieces(s, scratch, p, out);
}

core::Box boxOf(const Segment& s, double margin) {
  return core::Box{Vec2(std::min(s.a.x(), s.b.x()) - margin, std::min(s.a.y(), s.b.y()) - margin),
                   Vec2(std::max(s.a.x(), s.b.x()) + margin, std::max(s.a.y(), s.b.y()) + margin)};
}

std::optional<core::Box> boundsOf(std::span<const Segment> segs, double margin) {
  std::optional<core::Box> b;
  for (const Segment& s : segs) {
    if (!finite(s)) continue;
    const core::Box sb = boxOf(s, margin);
    if (!b) {
      b = sb;
    } else {
      b->min = b->min.cwiseMin(sb.min);
      b->max = b->max.cwiseMax(sb.max);
    }
  }
  return b;
}

bool overlaps(const core::Box& a, const core::Box& b) {
  return a.min.x() <= b.max.x() && b.min.x() <= a.max.x() && a.min.y() <= b.max.y() &&
         b.min.y() <= a.max.y();
}

double sinOf(const DiffParams& p) {
  return std::sin(std::clamp(p.max_angle, 0.0, M_PI / 2.0));
}

}  // namespace

core::Result<void> DiffParams::validate() const {
  auto bad = [](const char* name, double v) {
    return !std::isfinite(v) || v < 0.0 ? name : nullptr;
  };
  for (const char* err : {bad("tolerance", tolerance), bad("max_angle", max_angle),
                          bad("min_length", min_length), bad("overlap", overlap)}) {
    if (err)
      return core::makeError(std::string("diff parameter ") + err +
                             ": expected a finite value >= 0");
  }
  if (max_angle > M_PI / 2.0) {
    return core::makeError("diff parameter max_angle: expected at most pi/2 rad");
  }
  return {};
}

std::vector<Segment> diffWalls(std::span<const Segment> known, std::span<const Segment> fresh,
                               const DiffParams& p) {
  std::vector<Segment> out;
  const auto region = boundsOf(fresh, p.tolerance + 1e-6);
  if (!region) return out;
  // Index only the known walls that can matter.
  std::vector<Segment> near;
  for (const Segment& k : known) {
    if (finite(k) && overlaps(boxOf(k, 0.0), *region)) near.push_back(k);
  }
  SegmentGrid grid(*region, SegmentGrid::suggestCell(*region, p.tolerance, near.size()));
  for (std::size_t i = 0; i < near.size(); ++i) grid.add(static_cast<std::uint32_t>(i), near[i]);
  const double sin_max = sinOf(p);
  std::vector<std::uint32_t> cand;
  std::vector<Interval> scratch;
  for (const Segment& s : fresh) {
    if (!finite(s)) continue;
    grid.query(boxOf(s, p.tolerance), cand);
    diffOne(s, near, cand, p, sin_max, scratch, out);
  }
  return out;
}

std::vector<Segment> diffWalls(const core::WallMap& known, std::span<const Segment> fresh,
                               const DiffParams& p) {
  std::vector<Segment> out;
  const double sin_max = sinOf(p);
  std::vector<std::uint32_t> cand;
  std::vector<Interval> scratch;
  for (const Segment& s : fresh) {
    if (!finite(s)) continue;
    known.wallsNear(boxOf(s, p.tolerance), cand);
    diffOne(s, known.walls(), cand, p, sin_max, scratch, out);
  }
  return out;
}

std::vector<Segment> dedupeWalls(std::span<const Segment> walls, const DiffParams& p) {
  const auto region = boundsOf(walls, p.tolerance + 1e-6);
  if (!region) return {};
  std::vector<std::uint32_t> order(walls.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return walls[a].length() > walls[b].length();
  });
  SegmentGrid grid(*region, SegmentGrid::suggestCell(*region, p.tolerance, walls.size()));
  std::vector<Segment> accepted;
  std::vector<std::uint32_t> owner;
  const double sin_max = sinOf(p);
  std::vector<std::uint32_t> cand;
  std::vector<Interval> scratch;
  std::vector<Segment> pieces;
  for (const std::uint32_t i : order) {
    const Segment& s = walls[i];
    if (!finite(s)) continue;
    grid.query(boxOf(s, p.tolerance), cand);
    pieces.clear();
    diffOne(s, accepted, cand, p, sin_max, scratch, pieces);
    for (const Segment& piece : pieces) {
      grid.add(static_cast<std::uint32_t>(accepted.size()), piece);
      accepted.push_back(piece);
      owner.push_back(i);
    }
  }
  std::vector<std::uint32_t> idx(accepted.size());
  std::iota(idx.begin(), idx.end(), 0u);
  std::stable_sort(idx.begin(), idx.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return owner[a] < owner[b]; });
  std::vector<Segment> out;
  out.reserve(idx.size());
  for (const std::uint32_t k : idx) out.push_back(accepted[k]);
  return out;
}

std::vector<Interval> coveredIntervals(const Segment& s, std::span<const Segment> known,
                                       const DiffParams& p) {
  std::vector<Interval> iv;
  const double sin_max = sinOf(p);
  for (const Segment& k : known) {
    if (!finite(k)) continue;
    if (auto i = bandInterval(s, k, p.tolerance, sin_max)) iv.push_back(*i);
  }
  if (s.length() >= kDegenerate) mergeIntervals(iv, 1e-9 / s.length());
  return iv;
}

}  // namespace pecman::mapping
