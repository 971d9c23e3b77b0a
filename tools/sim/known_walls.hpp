// KnownWalls: which parts of each true wall an agent knows, as merged
// parameter intervals [t0, t1] along the wall (t in [0, 1]).
#pragma once

#include <utility>
#include <vector>

namespace pecman::sim {

class KnownWalls {
 public:
  explicit KnownWalls(std::size_t walls) : known_(walls) {}

  /// Marks [t0, t1] of wall w as known; appends the parts that were not
  /// known before to `fresh` (as intervals) and returns how many.
  std::size_t add(std::size_t w, double t0, double t1, std::vector<std::pair<double, double>>& fresh);
  /// Total known fraction of wall w.
  double knownFraction(std::size_t w) const;
  const std::vector<std::pair<double, double>>& intervals(std::size_t w) const { return known_[w]; }

 private:
  std::vector<std::vector<std::pair<double, double>>> known_;  // sorted, disjoint
};

}  // namespace pecman::sim
