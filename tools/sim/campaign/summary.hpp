// Campaign aggregation: summary.json, REPORT.md (with the paper's numbers
// side by side) and the plot data the figure script reads.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/sim/campaign/trial_table.hpp"

namespace pecman::sim::campaign {

struct GroupStats {
  int trials = 0;          ///< ok rows
  int failed = 0;          ///< crash / timeout / error rows
  double success_rate = 0.0;
  double team_time_median = 0.0;
  double team_time_mean = 0.0;
  double rebuilds_mean = 0.0;
  double rebuilds_median = 0.0;
  double replans_mean = 0.0;
  double fairness_gap = 0.0;   ///< slowest minus fastest agent median time (paper's definition)
  int collisions = 0;
  int ped_collisions = 0;
  int robot_collisions = 0;
  double replan_ms_mean = 0.0;
  double wall_ms_mean = 0.0;
  double cpu_ms_mean = 0.0;
};

/// Keyed by "scenario|strategy|mode".
std::map<std::string, GroupStats> aggregate(const std::vector<TrialRow>& rows);

/// Shared vs independent perception for one (scenario, strategy), paired by
/// seed (both trials ok). Differences are shared minus independent team
/// time: negative means shared perception was faster.
struct PairStats {
  int pairs = 0;
  double median_shared = 0.0, median_independent = 0.0;
  double diff_of_medians = 0.0;         ///< median(shared) - median(independent)
  double ci_low = 0.0, ci_high = 0.0;   ///< 95 % bootstrap interval of diff_of_medians
  double median_paired_diff = 0.0;      ///< median over seeds of (shared - independent)
  double shared_faster = 0.0;           ///< fraction of seeds with shared strictly faster
};

/// Keyed by "scenario|strategy". The bootstrap (2,000 resamples of the seed
/// pairs) uses a fixed generator: the same table gives the same interval.
std::map<std::string, PairStats> perceptionPairs(const std::vector<TrialRow>& rows);

struct RunInfo {
  double wall_clock_s = 0.0;        ///< this invocation
  double wall_clock_total_s = 0.0;  ///< every invocation on the directory (runs.csv); 0: unknown
  int runs = 0;                     ///< how many invocations that total covers
  int jobs = 0;
  bool interrupted = false;  ///< SIGINT/SIGTERM stopped this invocation before its last trial
  std::size_t planned = 0;   ///< trials this invocation's plan holds (reported when interrupted)
  std::string command;
  std::string machine;
};

nlohmann::json summaryJson(const std::vector<TrialRow>& rows, const RunInfo& info);
std::string reportMarkdown(const nlohmann::json& summary);

/// Writes summary.json and REPORT.md into `dir`, then the figures (PNG) with
/// the project's plot script when `plots` is set (a missing Python/matplotlib
/// is reported, not fatal). Returns a message per problem (empty: all good).
std::vector<std::string> writeOutputs(const std::string& dir, const std::vector<TrialRow>& rows,
                                      const RunInfo& info, bool plots);

}  // namespace pecman::sim::campaign
