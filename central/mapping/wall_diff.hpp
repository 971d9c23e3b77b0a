// Wall deltas: which parts of newly extracted wall segments are not yet known.
//
// Coverage. A known segment k COVERS a point p of a new segment s when
//   - s and k are nearly parallel: the angle between their lines (mod pi) is
//     <= max_angle, and
//   - p lies in k's band: its perpendicular foot on k's line falls within k
//     and its distance to that line is <= tolerance.
// Oblique known walls (crossings, corners) never cover, so a new wall that
// crosses or meets an old one is not cut there (no gaps appear at corners).
// Zero-length known segments (points) cover no wall; a zero-length new
// segment (a point obstacle) is covered if it lies within `tolerance` of any
// known segment or point.
//
// Output. For each new segment, in input order:
//   - not covered anywhere: the segment itself, unchanged (whatever its length);
//   - covered everywhere: nothing;
//   - partly covered: each maximal uncovered piece at least `min_length` long,
//     lengthened by `overlap` into the covered parts next to it (so the new
//     piece and the known wall overlap and no crack opens between them).
// Guarantee: every point of every new segment is covered, or lies on an
// output piece, or lies on a dropped piece shorter than min_length.
//
// Everything is deterministic (same input, same output, no hash-order or
// thread dependence) and total: non-finite input segments are skipped.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "shared/core/geometry.hpp"
#include "shared/core/result.hpp"
#include "shared/core/wall_map.hpp"

namespace pecman::mapping {

struct DiffParams {
  double tolerance = 0.1;   ///< [m] band half-width around known walls, >= 0
  double max_angle = 0.35;  ///< [rad] in [0, pi/2]; about 20 degrees
  double min_length = 0.1;  ///< [m] shortest uncovered piece kept from a split segment
  double overlap = 0.1;     ///< [m] how far kept pieces reach into covered parts

  /// The defaults with tolerance = min_length = overlap = `tol`.
  static DiffParams withTolerance(double tol) { return DiffParams{tol, 0.35, tol, tol}; }
  /// Errors name the field: non-finite or negative values, max_angle > pi/2.
  core::Result<void> validate() const;
};

/// The parts of `fresh` not covered by `known`.
std::vector<core::Segment> diffWalls(std::span<const core::Segment> known,
                                     std::span<const core::Segment> fresh, const DiffParams& p);
/// Same against a WallMap (uses its spatial index; no index is built).
std::vector<core::Segment> diffWalls(const core::WallMap& known,
                                     std::span<const core::Segment> fresh, const DiffParams& p);

/// Removes duplicates inside one set: segments are taken longest first (ties
/// by input index) and each is diffed against those already accepted. The
/// result is in input order (pieces of one input stay together).
std::vector<core::Segment> dedupeWalls(std::span<const core::Segment> walls, const DiffParams& p);

/// The covered parameter intervals [t0, t1] (t in [0, 1] along s) that
/// `known` induces on `s`, merged and sorted. Exposed for tests.
std::vector<std::pair<double, double>> coveredIntervals(const core::Segment& s,
                                                        std::span<const core::Segment> known,
                                                        const DiffParams& p);

}  // namespace pecman::mapping
