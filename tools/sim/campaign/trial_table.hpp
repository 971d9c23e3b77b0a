// The campaign's trial table: which trials exist, and one CSV row per trial.
//
// A trial is identified by (scenario, seed, strategy, mode). Its results
// depend only on that key (and the fixed options), never on --jobs, sharding
// or the order trials run in: the world (floor plan, starts, pedestrians) is
// drawn from (scenario, seed), so every strategy/mode pair sees the same
// world, and the planners' sampling from the same seed.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "shared/core/result.hpp"

namespace pecman::sim::campaign {

struct TrialKey {
  std::string scenario;
  std::uint64_t seed = 0;
  std::string strategy;
  std::string mode;
  std::string id() const;  ///< "scenario/seed/strategy/mode"
  bool operator<(const TrialKey& o) const;
  bool operator==(const TrialKey& o) const = default;
};

/// One CSV row. `status` is ok, crash, timeout or error; only ok rows carry
/// simulation results (the others keep zeros and a reason in `note`).
struct TrialRow {
  TrialKey key;
  int agents = 0;
  std::string status = "ok";
  bool success = false;
  double team_time_s = 0.0;
  std::vector<double> agent_time_s;
  int rebuilds = 0;
  int replans = 0;
  double replan_ms = 0.0;     ///< clock-measured (0 with --no-timing)
  int collisions = 0;         ///< wall collisions
  int ped_collisions = 0;
  int robot_collisions = 0;
  int steps = 0;
  int walls_discovered = 0;
  int walls_received = 0;
  double wall_ms = 0.0;       ///< clock-measured (0 with --no-timing)
  double cpu_ms = 0.0;        ///< the worker's CPU time for the trial (0 with --no-timing)
  std::string note;
};

/// The CSV header line (no newline).
const std::string& csvHeader();
/// One row as a CSV line (no newline). Doubles are written exactly
/// (round-trip precision), lists as ';'-separated values.
std::string toCsv(const TrialRow& r);
/// Parses one line; errors name the column.
core::Result<TrialRow> parseCsv(const std::string& line);
/// True when two rows of one key record the same result: every column but
/// the clock-measured ones (replan_ms, wall_ms, cpu_ms) is equal.
bool sameResult(const TrialRow& a, const TrialRow& b);

/// A trials.csv (or several) as one row per trial key, in first-seen order.
/// `where[i]` names the line rows[i] came from ("path:line").
struct TrialTable {
  std::vector<TrialRow> rows;
  std::vector<std::string> where;
  std::size_t repeats = 0;       ///< rows dropped as repeats of a row with the same result
  bool dropped_partial = false;  ///< a last line without newline (an interrupted write) was dropped
  std::map<TrialKey, std::size_t> index;  ///< key -> its position in rows

  /// Adds one row read at `where`: a new key is kept; a repeat with the same
  /// result is counted in `repeats` and dropped; a different result for a
  /// key already there is an error naming both lines.
  core::Result<void> add(TrialRow row, std::string where);
};

/// Parses the text of a trials.csv called `name` (used in messages) into
/// `into` (shared by resume, campaign-merge and the summary, so all three
/// agree on one row per key). The first line must be the header; an empty
/// text is an error; a last line without newline is dropped (recorded in
/// `dropped_partial`) if it is a row or a prefix of the header.
core::Result<void> parseTrialsCsv(const std::string& text, const std::string& name,
                                  TrialTable& into);
/// Reads the file at `path` with parseTrialsCsv.
core::Result<void> readTrialsCsv(const std::string& path, TrialTable& into);
/// The rows of one trials.csv, one per key (readTrialsCsv into a fresh table).
core::Result<std::vector<TrialRow>> readCsv(const std::string& path, bool* dropped_partial = nullptr);

/// All trials of a campaign in its fixed global order: scenarios (in the
/// order given) x seeds first..first+trials-1 x strategies x modes.
std::vector<TrialKey> enumerateTrials(const std::vector<std::string>& scenarios, int trials,
                                      std::uint64_t first_seed,
                                      const std::vector<std::string>& strategies,
                                      const std::vector<std::string>& modes);

/// --shard i/n: the trials whose global index is i mod n.
struct Shard {
  int index = 0;
  int count = 1;
};
core::Result<Shard> parseShard(const std::string& text);
std::vector<TrialKey> shardOf(const std::vector<TrialKey>& all, Shard s);

/// The trial plan of a campaign directory, one line in DIR/campaign.plan:
/// "scenarios=a,b trials=N seed-base=S strategies=x,y modes=m,n shard=i/n".
std::string planLine(const std::vector<std::string>& scenarios, int trials,
                     std::uint64_t first_seed, const std::vector<std::string>& strategies,
                     const std::vector<std::string>& modes, Shard shard);
/// Empty when the two plan lines agree; otherwise every field that differs,
/// e.g. "trials: recorded 2, given 3".
std::string planDifference(const std::string& recorded, const std::string& given);

}  // namespace pecman::sim::campaign
