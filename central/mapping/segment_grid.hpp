// SegmentGrid: a uniform-grid index of segments over a fixed box, used by the
// diff/dedupe code (internal to pecman::mapping). Segments may be added at any
// time; a query returns a superset of the segments whose registered cells
// overlap the query box, each once, in a deterministic order. Not thread-safe
// (query uses a scratch stamp array).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "shared/core/geometry.hpp"

namespace pecman::mapping {

class SegmentGrid {
 public:
  static constexpr std::size_t kMaxCells = std::size_t{1} << 20;

  /// Cell size for `n` segments in a region, queried with boxes grown by
  /// `tol`: about one segment per cell, at least 4 tolerances, and coarse
  /// enough to keep <= kMaxCells cells. Units are the caller's.
  static double suggestCell(const core::Box& region, double tol, std::size_t n) {
    const double area = std::max(region.width(), 1e-3) * std::max(region.height(), 1e-3);
    return std::max({4.0 * tol, std::sqrt(area / static_cast<double>(std::max<std::size_t>(n, 1))),
                     std::sqrt(area / static_cast<double>(kMaxCells))});
  }

  SegmentGrid(const core::Box& bounds, double cell) : bounds_(bounds) {
    cell_ = (std::isfinite(cell) && cell > 0.0) ? cell : 1.0;
    const double area = std::max(bounds.width(), 1e-3) * std::max(bounds.height(), 1e-3);
    cell_ = std::max(cell_, std::sqrt(area / static_cast<double>(kMaxCells)));
    nx_ = std::max(1, static_cast<int>(std::ceil(std::max(bounds.width(), 0.0) / cell_)));
    ny_ = std::max(1, static_cast<int>(std::ceil(std::max(bounds.height(), 0.0) / cell_)));
    cells_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
  }

  /// Registers segment `id` (ids need not be dense but should be small).
  void add(std::uint32_t id, const core::Segment& s) {
    if (id >= stamp_.size()) stamp_.resize(std::size_t{id} + 1, 0);
    const int x0 = cx(std::min(s.a.x(), s.b.x())), x1 = cx(std::max(s.a.x(), s.b.x()));
    const int y0 = cy(std::min(s.a.y(), s.b.y())), y1 = cy(std::max(s.a.y(), s.b.y()));
    const bool small = x1 - x0 <= 1 || y1 - y0 <= 1;
    const double reach = 0.5 * cell_ * std::sqrt(2.0) + 1e-9;
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        if (!small) {
          const core::Vec2 c(bounds_.min.x() + (x + 0.5) * cell_,
                             bounds_.min.y() + (y + 0.5) * cell_);
          if (core::pointSegmentDistance(c, s) > reach) continue;
        }
        cells_[static_cast<std::size_t>(y) * nx_ + x].push_back(id);
      }
    }
  }

  /// Fills `out` with the ids registered in cells overlapping `box`.
  void query(const core::Box& box, std::vector<std::uint32_t>& out) {
    out.clear();
    if (++epoch_ == 0) {  // wrapped: reset the stamps
      std::fill(stamp_.begin(), stamp_.end(), 0u);
      epoch_ = 1;
    }
    const int x0 = cx(box.min.x()), x1 = cx(box.max.x());
    const int y0 = cy(box.min.y()), y1 = cy(box.max.y());
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        for (const std::uint32_t id : cells_[static_cast<std::size_t>(y) * nx_ + x]) {
          if (stamp_[id] != epoch_) {
            stamp_[id] = epoch_;
            out.push_back(id);
          }
        }
      }
    }
  }

 private:
  int cx(double x) const { return clampCell((x - bounds_.min.x()) / cell_, nx_); }
  int cy(double y) const { return clampCell((y - bounds_.min.y()) / cell_, ny_); }
  static int clampCell(double t, int n) {
    if (!(t > 0.0)) return 0;  // also NaN
    return t < n ? static_cast<int>(t) : n - 1;
  }

  core::Box bounds_;
  double cell_ = 1.0;
  int nx_ = 1;
  int ny_ = 1;
  std::vector<std::vector<std::uint32_t>> cells_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t epoch_ = 0;
};

}  // namespace pecman::mapping
