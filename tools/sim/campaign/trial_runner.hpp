// Runs one campaign trial (in a worker process) and turns it into a row.
#pragma once

#include "tools/sim/campaign/trial_table.hpp"
#include "tools/sim/world_options.hpp"

namespace pecman::sim::campaign {

/// `base` carries everything but the key: agents, pedestrians, King, time
/// limit. `timing` selects the clock for replan_ms / wall_ms (else 0).
TrialRow runCampaignTrial(const TrialKey& key, const tools::WorldOptions& base, bool timing);

}  // namespace pecman::sim::campaign
