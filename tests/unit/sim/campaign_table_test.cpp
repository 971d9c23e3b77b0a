// trials.csv: exact round trip, errors naming the column, interrupted writes,
// the global trial order and shards.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "tools/sim/campaign/trial_table.hpp"

namespace pecman::sim::campaign {
namespace {

TrialRow sampleRow() {
  TrialRow r;
  r.key = {"hospital", 17, "swift", "independent"};
  r.agents = 4;
  r.success = true;
  r.team_time_s = 0.1 + 0.2;  // not representable in short decimal form
  r.agent_time_s = {12.05, 1.0 / 3.0, 99.95, 0.0};
  r.rebuilds = 12;
  r.replans = 3456;
  r.replan_ms = 1234.5678901234;
  r.collisions = 0;
  r.ped_collisions = 7;
  r.robot_collisions = 1;
  r.steps = 2001;
  r.walls_discovered = 44;
  r.walls_received = 130;
  r.wall_ms = 987.125;
  r.cpu_ms = 455.5;
  r.note = "";
  return r;
}

TEST(CampaignTableTest, RowRoundTripsExactly) {
  const TrialRow r = sampleRow();
  const std::string line = toCsv(r);
  auto back = parseCsv(line);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->key, r.key);
  EXPECT_EQ(back->team_time_s, r.team_time_s);  // bit-exact
  EXPECT_EQ(back->agent_time_s, r.agent_time_s);
  EXPECT_EQ(back->replan_ms, r.replan_ms);
  EXPECT_EQ(back->wall_ms, r.wall_ms);
  EXPECT_EQ(back->cpu_ms, r.cpu_ms);
  EXPECT_EQ(back->rebuilds, 12);
  EXPECT_EQ(back->ped_collisions, 7);
  EXPECT_EQ(back->robot_collisions, 1);
  EXPECT_EQ(toCsv(*back), line);
}

TEST(CampaignTableTest, NotesCannotBreakTheTable) {
  TrialRow r = sampleRow();
  r.status = "crash";
  r.note = "signal 11, (Segmentation fault)\nsecond line";
  auto back = parseCsv(toCsv(r));
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->status, "crash");
  EXPECT_EQ(back->note.find(','), std::string::npos);
  EXPECT_EQ(back->note.find('\n'), std::string::npos);
  EXPECT_NE(back->note.find("Segmentation fault"), std::string::npos);
}

TEST(CampaignTableTest, BadRowsNameTheColumn) {
  std::string line = toCsv(sampleRow());
  auto cut = parseCsv("a,b,c");
  ASSERT_FALSE(cut);
  EXPECT_NE(cut.error().message.find("21 columns"), std::string::npos);
  std::string bad_seed = line;
  bad_seed.replace(bad_seed.find(",17,"), 4, ",x7,");
  auto e = parseCsv(bad_seed);
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("seed"), std::string::npos);
  std::string bad_time = line;
  bad_time.replace(bad_time.find("12.05"), 5, "12.0z");
  e = parseCsv(bad_time);
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("agent_time_s"), std::string::npos);
}

TEST(CampaignTableTest, ReadDropsAnInterruptedLastLine) {
  const auto path = std::filesystem::temp_directory_path() / "pecman_campaign_table_test.csv";
  const std::string row = toCsv(sampleRow());
  {
    std::ofstream out(path);
    out << csvHeader() << "\n" << row << "\n" << row.substr(0, row.size() / 2);
  }
  bool dropped = false;
  auto rows = readCsv(path.string(), &dropped);
  ASSERT_TRUE(rows) << rows.error().message;
  EXPECT_EQ(rows->size(), 1u);
  EXPECT_TRUE(dropped);
  {
    std::ofstream out(path);
    out << "scenario,seed\n";
  }
  rows = readCsv(path.string());
  ASSERT_FALSE(rows);
  EXPECT_NE(rows.error().message.find(":1:"), std::string::npos);
  {
    std::ofstream out(path);
    out << csvHeader() << "\n" << row << "\nnot,a,row\n";
  }
  rows = readCsv(path.string());
  ASSERT_FALSE(rows);
  EXPECT_NE(rows.error().message.find(":3:"), std::string::npos) << rows.error().message;
  std::filesystem::remove(path);
  EXPECT_FALSE(readCsv(path.string()));
}

TEST(CampaignTableTest, AnEmptyTableIsAnErrorAndAPartialHeaderIsDropped) {
  TrialTable t;
  auto e = parseTrialsCsv("", "d/trials.csv", t);
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("d/trials.csv: empty (0 bytes)"), std::string::npos)
      << e.error().message;
  ASSERT_TRUE(
      parseTrialsCsv(csvHeader().substr(0, 9), "d/trials.csv", t));  // cut while writing the header
  EXPECT_TRUE(t.dropped_partial);
  EXPECT_TRUE(t.rows.empty());
  e = parseTrialsCsv("garbage", "d/trials.csv", t);
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("d/trials.csv:1: not a trials.csv header"), std::string::npos);
}

TEST(CampaignTableTest, OneRowPerKeyAndAConflictNamesBothLines) {
  TrialRow a = sampleRow();
  TrialRow retimed = a;
  retimed.wall_ms += 5.0;  // clock-measured: the same result
  TrialRow other = sampleRow();
  other.key.seed = 18;
  TrialTable t;
  const std::string text = csvHeader() + "\n" + toCsv(a) + "\n" + toCsv(other) + "\n" + toCsv(a) +
                           "\n" + toCsv(retimed) + "\n";
  ASSERT_TRUE(parseTrialsCsv(text, "x.csv", t));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.repeats, 2u);
  EXPECT_EQ(t.where[0], "x.csv:2");
  EXPECT_EQ(t.where[1], "x.csv:3");
  EXPECT_EQ(t.rows[0].wall_ms, a.wall_ms);  // the first row is kept
  TrialRow crashed = a;
  crashed.status = "crash";
  crashed.success = false;
  auto e = parseTrialsCsv(csvHeader() + "\n" + toCsv(crashed) + "\n", "y.csv", t);  // a second file
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("y.csv:2"), std::string::npos) << e.error().message;
  EXPECT_NE(e.error().message.find("x.csv:2"), std::string::npos) << e.error().message;
  EXPECT_NE(e.error().message.find(a.key.id()), std::string::npos) << e.error().message;
}

TEST(CampaignTableTest, PlanDifferenceNamesEveryField) {
  const std::string p = planLine({"office", "building"}, 2, 1, {"swift"}, {"shared"}, {0, 1});
  EXPECT_EQ(
      p, "scenarios=office,building trials=2 seed-base=1 strategies=swift modes=shared shard=0/1");
  EXPECT_EQ(planDifference(p, p), "");
  const std::string q = planLine({"office", "building"}, 3, 5, {"swift"}, {"shared"}, {1, 2});
  EXPECT_EQ(planDifference(p, q),
            "trials: recorded 2, given 3; seed-base: recorded 1, given 5; shard: recorded 0/1, "
            "given 1/2");
  EXPECT_NE(planDifference("trials=2", p).find("scenarios: recorded (none)"), std::string::npos);
}

TEST(CampaignTableTest, EnumerationOrderAndShardsPartitionIt) {
  const auto all = enumerateTrials({"office", "building"}, 3, 10, {"lazy-eager", "swift"},
                                   {"shared", "independent"});
  ASSERT_EQ(all.size(), 2u * 3u * 2u * 2u);
  EXPECT_EQ(all.front(), (TrialKey{"office", 10, "lazy-eager", "shared"}));
  EXPECT_EQ(all[1], (TrialKey{"office", 10, "lazy-eager", "independent"}));
  EXPECT_EQ(all.back(), (TrialKey{"building", 12, "swift", "independent"}));
  std::set<TrialKey> seen;
  for (int i = 0; i < 5; ++i) {
    for (const TrialKey& k : shardOf(all, {i, 5})) EXPECT_TRUE(seen.insert(k).second) << k.id();
  }
  EXPECT_EQ(seen.size(), all.size());
  EXPECT_EQ(shardOf(all, {0, 1}), all);
}

TEST(CampaignTableTest, ShardSyntax) {
  auto s = parseShard("3/8");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->index, 3);
  EXPECT_EQ(s->count, 8);
  for (const char* bad : {"8/8", "-1/4", "1", "a/b", "1/0", "", "1/2/3"}) {
    auto e = parseShard(bad);
    EXPECT_FALSE(e) << bad;
    if (!e) {
      EXPECT_NE(e.error().message.find("--shard"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace pecman::sim::campaign
