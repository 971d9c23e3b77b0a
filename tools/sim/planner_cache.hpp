// PlannerCache: initial planners shared by trials that differ only in the
// repair strategy or the perception mode.
//
// A campaign runs every (scenario, seed) four times (two strategies x two
// modes). Each agent's initial tree depends only on the planner parameters
// (less the strategy), the map bounds, its goal and the state of its sampling
// generator, so the four trials build the same trees: on University that is
// 4 x 160K nodes, a quarter to a third of a trial's CPU time. The cache keeps
// the freshly built planner and the generator state the build left behind,
// and hands out copies (Planner::cloneWith) — the same planner, bit for bit,
// as building it again (tests/unit/sim checks whole trials both ways).
//
// Not thread-safe; one per worker process.
#pragma once

#include <cstddef>
#include <deque>
#include <memory>

#include "central/planner/planner.hpp"
#include "shared/core/rng.hpp"

namespace pecman::sim {

class PlannerCache {
 public:
  explicit PlannerCache(std::size_t capacity = 8) : capacity_(capacity) {}

  /// A planner for `params` with an empty map of `bounds` and `goal` that
  /// samples from `rng`, as `Planner(params, WallMap(bounds), goal, rng,
  /// clock)` would make it (including the state it leaves `rng` in).
  std::unique_ptr<planner::Planner> make(const planner::Params& params, const core::Box& bounds,
                                         core::Vec2 goal, core::Rng& rng, const core::Clock* clock);

  std::size_t hits() const { return hits_; }
  std::size_t misses() const { return misses_; }

 private:
  struct Entry {
    planner::Params params;  // strategy normalised
    core::Box bounds;
    core::Vec2 goal;
    const core::Clock* clock;
    core::Rng before;  // the generator when the build started
    core::Rng after;   // ... and when it ended
    std::unique_ptr<core::Rng> own;  // what the cached planner points at
    std::unique_ptr<planner::Planner> planner;
  };
  std::size_t capacity_;
  std::deque<Entry> entries_;  // oldest first
  std::size_t hits_ = 0, misses_ = 0;
};

}  // namespace pecman::sim
