// The narrow-corridor stress test world (PECMAN Fig. 5): two open rooms
// joined by a corridor, agents entering from both ends, each with a goal on
// the other side.
//
//   y=H ┌──────────────┬────────────────┬──────────────┐
//       │  left room   │                │  right room  │
//       │  starts L    ├── corridor ────┤  starts R    │  corridor: width W,
//       │  goals of R  ├────────────────┤  goals of L  │  length Lc, centred
//   y=0 └──────────────┴────────────────┴──────────────┘
//       x=0          x=D             x=D+Lc        x=2D+Lc
//
// Starts: ceil(n/2) agents in the left room near the corridor mouth, the
// rest mirrored in the right room, on evenly spaced rows; goals are the
// mirrored rows near the far wall of the opposite room (row order shuffled
// per seed), so every agent must cross the corridor. Starts and goals are
// jittered by up to `jitter` metres per seed.
#pragma once

#include <cstdint>

#include "shared/core/result.hpp"
#include "tools/sim/scenario.hpp"

namespace pecman::sim::corridor {

struct CorridorSpec {
  double corridor_width = 2.0;   ///< W [m] (paper: 2 m)
  double corridor_length = 8.0;  ///< Lc [m] (paper: 8 m)
  double room_depth = 8.0;       ///< D: x extent of each room [m]
  double room_height = 10.0;     ///< H [m]
  double start_gap = 2.0;        ///< distance of the front start from the corridor mouth [m]
  double goal_gap = 2.5;         ///< distance of the goals from the far room wall [m]
  double jitter = 0.4;           ///< uniform jitter of starts and goals, per axis [m]
  int iterations = 3000;         ///< RRT* iterations per agent tree
  double step = 1.0;             ///< RRT* step [m]
  core::Result<void> validate(int agents, double robot_radius) const;
};

/// The walls (outer box, two room walls with the corridor mouths, the two
/// corridor walls) and `agents` (2..8) starts/goals for `seed`.
core::Result<Scenario> makeCorridorScenario(const CorridorSpec& spec, int agents,
                                            std::uint64_t seed, double robot_radius = 0.5);

}  // namespace pecman::sim::corridor
