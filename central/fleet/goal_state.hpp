// The goals a restarted pecman-central resumes with (issue 21 item 6).
//
// Without it a restarted server starts from config/central.yaml's goals and
// every robot turns towards a goal the operator replaced long ago, until
// someone sends the goals again. With `pecman-central --state FILE` every
// goal a robot's planner accepts (config or /<robot>/goal_pose) is written to FILE (a temporary file
// renamed over it: a crash leaves the old or the new file, never half of
// one), and at start-up the goals in FILE replace the config's:
//
//   # pecman-central goal state (written by the server; safe to delete)
//   goals:
//     robot1: [10.5, -3.25]
//     robot2: [2.0, 7.0]
//
// Goals are in the planning frame. A missing file is a first start; an
// unreadable or malformed one, or a robot the config does not have, is a
// warning and the config's goals stay (a state file never stops a server
// from starting). docs/CENTRAL.md "Restarts".
#pragma once

#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "central/fleet/config.hpp"
#include "shared/core/geometry.hpp"
#include "shared/core/result.hpp"

namespace pecman::fleet {

/// Goals per robot of `config` read from state-file text (`source` names it
/// in errors); a robot without an entry gets nullopt.
core::Result<std::vector<std::optional<core::Vec2>>> parseGoalState(std::string_view text, std::string_view source,
                                                                    const FleetConfig& config);

/// The file text for `goals` (index = robot of `config`; nullopt: left out).
std::string formatGoalState(const std::vector<std::optional<core::Vec2>>& goals, const FleetConfig& config);

/// Applies the goals in `path` to config.robots[*].goal. Returns the number
/// of goals taken from the file; a message for the log in *warning when the
/// file was not usable (0 goals then).
int applyGoalState(const std::string& path, FleetConfig& config, std::string* warning);

/// Writes the goal state file (serialised: every robot's planner thread
/// saves when its planner accepts a goal).
class GoalStateFile {
 public:
  explicit GoalStateFile(std::string path) : path_(std::move(path)) {}
  core::Result<void> save(const std::vector<std::optional<core::Vec2>>& goals, const FleetConfig& config);

 private:
  std::string path_;
  std::mutex mu_;
};

}  // namespace pecman::fleet
