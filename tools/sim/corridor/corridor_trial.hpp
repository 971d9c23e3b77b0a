// One corridor stress-test trial: the corridor scenario on sim::Simulation
// with a Phase-4 policy (Global King, ORCA, or none), deadlock detection and
// an optional per-step record for rendering (see TrialMonitor for the exact
// deadlock and contact definitions). A deadlocked trial stops and fails.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "central/coord/params.hpp"
#include "shared/core/clock.hpp"
#include "tools/sim/corridor/corridor_scenario.hpp"
#include "tools/sim/corridor/orca.hpp"
#include "tools/sim/simulation.hpp"

namespace pecman::sim::corridor {

enum class Policy : std::uint8_t { kKing, kOrca, kNone };
const char* toString(Policy p);
core::Result<Policy> parsePolicy(const std::string& name);  ///< "king", "orca", "none"

struct TrialConfig {
  Policy policy = Policy::kKing;
  int agents = 6;
  std::uint64_t seed = 1;        ///< scenario jitter, planner sampling, King ties
  double deadlock_s = 10.0;      ///< T [s]
  double progress_eps = 0.1;     ///< [m]
  bool record = false;           ///< keep a Frame per step (for rendering)
  CorridorSpec spec;
  SimConfig sim;                 ///< pedestrians, dt, radius, speed ... (seed is overwritten)
  coord::Params king;            ///< (seed is overwritten)
  OrcaParams orca;
};

/// The state of one step as the corridor layer saw it (before the motion).
struct Frame {
  double t = 0.0;
  int king = -1;                          ///< agent index, -1 if none
  std::vector<core::Vec2> pos;
  std::vector<char> active;
  std::vector<core::CoordMode> mode;
  std::vector<core::Vec2> target;         ///< flee/push target
};

/// Two robots coming into contact (overlapping discs), with the commands
/// they were following in that step.
struct Contact {
  double t = 0.0;
  int a = 0, b = 0;                           ///< agent indices, a < b
  core::CoordMode mode_a = core::CoordMode::kFollow, mode_b = core::CoordMode::kFollow;
  bool parked_a = false, parked_b = false;    ///< at its goal already
  double gap_m = 0.0;                         ///< centre distance minus radii (< 0)
};

struct CorridorTrial {
  std::uint64_t seed = 0;
  bool success = false;       ///< every agent reached its goal, no deadlock, in time
  bool deadlock = false;
  bool timeout = false;       ///< hit the time limit without a deadlock
  double time_s = 0.0;        ///< until all agents were through (else when it stopped)
  int reached = 0;
  int collisions = 0;         ///< robot-robot contacts (a pair coming into contact) + wall refusals
  int robot_contacts = 0;     ///< of those, robot-robot contact onsets
  int contact_steps = 0;      ///< pair-steps in contact
  int wall_collisions = 0;    ///< motion steps refused by a wall
  double min_gap_m = 0.0;     ///< smallest centre distance minus radii over the trial
  double longest_stall_s = 0.0;       ///< longest time without progress (see TrialMonitor)
  double longest_no_arrival_s = 0.0;  ///< longest time between arrivals (from the start)
  std::vector<Contact> contact_log;  ///< the first kMaxContactLog contact onsets
  static constexpr std::size_t kMaxContactLog = 32;
  std::vector<int> kings;     ///< agent indices in the order they were crowned
  int pushes = 0, scatters = 0, king_waits = 0, flee_steps = 0;
  int standoffs = 0;  ///< follower standoffs the King layer resolved (a yield began)
  int steps = 0;
  double wall_ms = 0.0;
  std::string error;          ///< a setup or layer error (then success = false)
  std::vector<Frame> frames;  ///< if TrialConfig::record
  Scenario scenario;          ///< the world that was run
};

/// Runs one trial. `clock` times the planner (nullptr: timings 0).
CorridorTrial runCorridorTrial(const TrialConfig& cfg, const core::Clock* clock);

}  // namespace pecman::sim::corridor
