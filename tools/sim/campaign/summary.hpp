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

struct RunInfo {
  double wall_clock_s = 0.0;
  int jobs = 0;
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
