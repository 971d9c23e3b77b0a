// Floor-plan generators for the Table I scenarios (docs/REPRODUCTION.md; `pecman-sim render` draws them).
#pragma once

#include "shared/core/rng.hpp"
#include "tools/sim/layout.hpp"
#include "tools/sim/scenario.hpp"

namespace pecman::sim {

/// One random floor plan of the scenario's kind with exactly spec.walls walls
/// when it succeeds (the caller checks the count and solvability).
Layout buildPlan(const ScenarioSpec& spec, core::Rng& rng);

}  // namespace pecman::sim
