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

TEST(CampaignSummaryTest, AnInterruptedRunSaysSo) {
  RunInfo info;
  const auto rows = table();
  const std::string finished = reportMarkdown(summaryJson(rows, info));
  EXPECT_EQ(finished.find("nterrupted"), std::string::npos);
  EXPECT_FALSE(summaryJson(rows, info).contains("interrupted"));  // a finished summary is unchanged
  info.interrupted = true;
  info.planned = rows.size() + 13;
  const auto s = summaryJson(rows, info);
  EXPECT_TRUE(s["interrupted"].get<bool>());
  const std::string md = reportMarkdown(s);
  EXPECT_NE(md.find("**Interrupted** (SIGINT/SIGTERM): " + std::to_string(rows.size()) + " of " +
                    std::to_string(rows.size() + 13) + " planned trials"),
            std::string::npos)
      << md;
}

TEST(CampaignSummaryTest, PerceptionPairsBySeed) {
  // Seeds 1..40: shared is 10.1-13 s faster on 30 seeds and 5 s slower on 10.
  std::vector<TrialRow> rows;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const double indep = 100.0 + static_cast<double>(seed);
    const double shared = seed <= 30 ? indep - 10.0 - 0.1 * static_cast<double>(seed) : indep + 5.0;
    rows.push_back(row("campus", seed, "lazy-eager", "shared", shared, {shared}, 0));
    rows.push_back(row("campus", seed, "lazy-eager", "independent", indep, {indep}, 0));
  }
  rows.push_back(row("campus", 41, "lazy-eager", "shared", 1.0, {1.0}, 0));  // unpaired: left out
  TrialRow crashed = row("campus", 2, "swift", "shared", 0.0, {}, 0, false);
  crashed.status = "crash";
  rows.push_back(crashed);
  const auto pairs = perceptionPairs(rows);
  ASSERT_EQ(pairs.size(), 1u) << "the crashed swift trial has no pair";
  const PairStats& p = pairs.at("campus|lazy-eager");
  EXPECT_EQ(p.pairs, 40);
  EXPECT_NEAR(p.median_paired_diff, -11.05, 1e-9);  // the 20th and 21st of the sorted differences
  EXPECT_DOUBLE_EQ(p.shared_faster, 0.75);
  EXPECT_DOUBLE_EQ(p.median_independent, 120.5);
  EXPECT_DOUBLE_EQ(p.diff_of_medians, p.median_shared - p.median_independent);
  EXPECT_LE(p.ci_low, p.diff_of_medians);
  EXPECT_GE(p.ci_high, p.diff_of_medians);
  EXPECT_LT(p.ci_low, p.ci_high);
  // Deterministic: the same rows give the same interval.
  const PairStats again = perceptionPairs(rows).at("campus|lazy-eager");  // a copy: the map is a temporary
  EXPECT_EQ(again.ci_low, p.ci_low);
  EXPECT_EQ(again.ci_high, p.ci_high);
  EXPECT_NE(reportMarkdown(summaryJson(rows, RunInfo{})).find("paired by seed"), std::string::npos);
}

}  // namespace
}  // namespace pecman::sim::campaign
