// Aggregation: medians, means, success, fairness gap, failed rows, order
// independence; the report carries the paper's numbers.
#include <gtest/gtest.h>

#include <algorithm>

#include "tools/sim/campaign/summary.hpp"

namespace pecman::sim::campaign {
namespace {

TrialRow row(const char* scenario, std::uint64_t seed, const char* strategy, const char* mode,
             double team, std::vector<double> agents, int rebuilds, bool success = true) {
  TrialRow r;
  r.key = {scenario, seed, strategy, mode};
  r.agents = static_cast<int>(agents.size());
  r.team_time_s = team;
  r.agent_time_s = std::move(agents);
  r.rebuilds = rebuilds;
  r.success = success;
  return r;
}

std::vector<TrialRow> table() {
  std::vector<TrialRow> rows = {
      row("hospital", 1, "swift", "shared", 10.0, {10.0, 4.0}, 3),
      row("hospital", 2, "swift", "shared", 30.0, {30.0, 6.0}, 5),
      row("hospital", 3, "swift", "shared", 20.0, {20.0, 8.0}, 10, false),
      row("hospital", 1, "lazy-eager", "shared", 12.0, {12.0, 2.0}, 1),
  };
  TrialRow crashed = row("hospital", 4, "swift", "shared", 0.0, {}, 0, false);
  crashed.status = "crash";
  rows.push_back(crashed);
  return rows;
}

TEST(CampaignSummaryTest, GroupStatistics) {
  const auto g = aggregate(table());
  ASSERT_EQ(g.size(), 2u);
  const GroupStats& s = g.at("hospital|swift|shared");
  EXPECT_EQ(s.trials, 3);
  EXPECT_EQ(s.failed, 1);
  EXPECT_DOUBLE_EQ(s.success_rate, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.team_time_median, 20.0);
  EXPECT_DOUBLE_EQ(s.team_time_mean, 20.0);
  EXPECT_DOUBLE_EQ(s.rebuilds_mean, 6.0);
  EXPECT_DOUBLE_EQ(s.rebuilds_median, 5.0);
  // Agent medians: 20 and 6 -> gap 14.
  EXPECT_DOUBLE_EQ(s.fairness_gap, 14.0);
  EXPECT_EQ(g.at("hospital|lazy-eager|shared").trials, 1);
}

TEST(CampaignSummaryTest, RowOrderDoesNotChangeTheSummary) {
  auto rows = table();
  RunInfo info;
  const std::string a = summaryJson(rows, info).dump();
  std::reverse(rows.begin(), rows.end());
  EXPECT_EQ(summaryJson(rows, info).dump(), a);
}

TEST(CampaignSummaryTest, ReportShowsOursAndThePapers) {
  RunInfo info;
  info.command = "pecman-sim campaign --trials 3";
  const std::string md = reportMarkdown(summaryJson(table(), info));
  EXPECT_NE(md.find("hospital"), std::string::npos);
  EXPECT_NE(md.find("102.7"), std::string::npos);  // the paper's Swift rebuilds on Hospital
  EXPECT_NE(md.find("34.0"), std::string::npos);
  EXPECT_NE(md.find("--trials 3"), std::string::npos);
}

}  // namespace
}  // namespace pecman::sim::campaign
