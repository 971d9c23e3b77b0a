// KnownWalls: which parts of each true wall an agent knows.
//
// Each wall is divided into cells of `cell` metres along its length (the
// last one shorter), like the cells of a SLAM occupancy grid. A cell becomes
// known when a LiDAR ray hits the wall inside it (or a teammate reports it).
// New knowledge is handed out as maximal runs of newly known cells, i.e. as
// wall segments [first cell start, last cell end] clipped to the wall.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "shared/core/geometry.hpp"

namespace pecman::sim {

class KnownWalls {
 public:
  KnownWalls(const std::vector<core::Segment>& walls, double cell);

  /// Cell index along wall w of the point at parameter t in [0, 1].
  std::uint32_t cellAt(std::size_t w, double t) const;
  std::uint32_t cells(std::size_t w) const { return static_cast<std::uint32_t>(known_[w].size()); }
  bool known(std::size_t w, std::uint32_t c) const { return known_[w][c] != 0; }
  /// Marks cells [c0, c1] of wall w; appends the newly known cells as
  /// maximal runs (first, last) to `fresh`; returns how many runs.
  std::size_t mark(std::size_t w, std::uint32_t c0, std::uint32_t c1,
                   std::vector<std::pair<std::uint32_t, std::uint32_t>>& fresh);
  /// The wall segment covered by cells [c0, c1] of wall w.
  core::Segment piece(std::size_t w, std::uint32_t c0, std::uint32_t c1) const;
  /// Known fraction of wall w (by length).
  double knownFraction(std::size_t w) const;

 private:
  const std::vector<core::Segment>* walls_;
  double cell_;
  std::vector<std::vector<std::uint8_t>> known_;
};

}  // namespace pecman::sim
