// Runs one campaign trial (in a worker process) and turns it into a row.
#pragma once

#include "tools/sim/campaign/trial_table.hpp"
#include "tools/sim/planner_cache.hpp"
#include "tools/sim/world_options.hpp"

namespace pecman::sim::campaign {

/// `base` carries everything but the key: agents, pedestrians, King, time
/// limit. `timing` selects the clock for replan_ms / wall_ms (else 0).
/// `cache` (optional) shares initial planners between the trials of one
/// (scenario, seed); the row is the same with or without it, except that a
/// trial served from the cache does not pay (in wall_ms, cpu_ms) for the
/// initial trees.
TrialRow runCampaignTrial(const TrialKey& key, const tools::WorldOptions& base, bool timing,
                          PlannerCache* cache = nullptr);

}  // namespace pecman::sim::campaign
