// TrialResult <-> JSON (summary.json of `pecman-sim run`, campaign rows).
#pragma once

#include <nlohmann/json.hpp>

#include "tools/sim/simulation.hpp"

namespace pecman::sim {

/// Keys: success, team_time_s, agent_time_s[], rebuilds, replans,
/// replan_ms_total, collisions, steps, plus scenario, seed, strategy, mode,
/// ped_collisions, robot_collisions (contact steps), ped_contacts,
/// robot_contacts (onsets; robot ones once per pair), wall_ms and per-agent details under
/// "agents". With timing == false the two clock-measured values
/// (replan_ms_total, wall_ms) are written as 0, so the file depends only on
/// the inputs and is bit-identical for the same seed.
nlohmann::json toJson(const TrialResult& r, bool timing);

}  // namespace pecman::sim
