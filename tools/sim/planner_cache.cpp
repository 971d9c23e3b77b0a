#include "tools/sim/planner_cache.hpp"

namespace pecman::sim {

std::unique_ptr<planner::Planner> PlannerCache::make(const planner::Params& params, const core::Box& bounds,
                                                     core::Vec2 goal, core::Rng& rng,
                                                     const core::Clock* clock) {
  planner::Params key = params;
  key.strategy = planner::Strategy::kLazyEager;
  for (const Entry& e : entries_) {
    if (e.params == key && e.bounds.min == bounds.min && e.bounds.max == bounds.max && e.goal == goal &&
        e.clock == clock && e.before == rng) {
      ++hits_;
      rng = e.after;
      return std::make_unique<planner::Planner>(e.planner->cloneWith(params.strategy, rng));
    }
  }
  ++misses_;
  const core::Rng before = rng;
  auto built = std::make_unique<planner::Planner>(params, core::WallMap(bounds), goal, rng, clock);
  if (capacity_ == 0) return built;
  if (entries_.size() >= capacity_) entries_.pop_front();
  Entry e{key, bounds, goal, clock, before, rng, std::make_unique<core::Rng>(rng), nullptr};
  e.planner = std::make_unique<planner::Planner>(built->cloneWith(params.strategy, *e.own));
  entries_.push_back(std::move(e));
  return built;
}

}  // namespace pecman::sim
