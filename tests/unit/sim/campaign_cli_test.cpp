// pecman-sim campaign end to end: the table depends only on the trials, never
// on --jobs, sharding or resuming; bad options are clear errors.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

struct SimRun {
  int code = -1;
  std::string output;
};

SimRun sim(const std::string& args) {
  const std::string cmd = std::string(PECMAN_SIM_EXE) + " " + args + " 2>&1";
  SimRun r;
  std::FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) r.output += buf;
  const int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The rows in key order (the header first).
std::vector<std::string> sortedRows(const fs::path& csv) {
  std::vector<std::string> lines;
  std::istringstream in(read(csv));
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  if (!lines.empty()) std::sort(lines.begin() + 1, lines.end());
  return lines;
}

// summary.json without what describes the run rather than the trials.
std::string trialsSummary(const fs::path& dir) {
  std::istringstream in(read(dir / "summary.json"));
  std::string out;
  for (std::string l; std::getline(in, l);) {
    if (l.find("\"command\"") != std::string::npos || l.find("\"machine\"") != std::string::npos ||
        l.find("\"wall_clock_s\"") != std::string::npos || l.find("\"jobs\"") != std::string::npos ||
        l.find("\"wall_clock_total_s\"") != std::string::npos || l.find("\"runs\"") != std::string::npos) {
      continue;
    }
    out += l + "\n";
  }
  return out;
}

class CampaignCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("pecman_campaign_cli_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(root_);
  }
  std::string campaign(const std::string& dir, const std::string& extra) {
    return "campaign --scenarios office,warehouse --pedestrians 10 --no-timing --no-plots --out " +
           (root_ / dir).string() + " " + extra;
  }
  fs::path root_;
};

TEST_F(CampaignCliTest, JobsShardsAndMergeGiveTheSameTable) {
  SimRun a = sim(campaign("j2", "--trials 2 --jobs 2"));
  ASSERT_EQ(a.code, 0) << a.output;
  EXPECT_NE(a.output.find("16 trials run (ok 16"), std::string::npos) << a.output;
  SimRun b = sim(campaign("j1", "--trials 2 --jobs 1"));
  ASSERT_EQ(b.code, 0) << b.output;
  for (int i = 0; i < 3; ++i) {
    SimRun s = sim(campaign(std::string("s").append(std::to_string(i)), std::string("--trials 2 --jobs 1 --shard ").append(std::to_string(i)).append("/3")));
    ASSERT_EQ(s.code, 0) << s.output;
  }
  SimRun m = sim("campaign-merge --no-plots --out " + (root_ / "merged").string() + " " +
              (root_ / "s0").string() + " " + (root_ / "s1").string() + " " + (root_ / "s2").string());
  ASSERT_EQ(m.code, 0) << m.output;
  const auto ref = sortedRows(root_ / "j2" / "trials.csv");
  ASSERT_EQ(ref.size(), 17u);
  EXPECT_EQ(sortedRows(root_ / "j1" / "trials.csv"), ref);
  EXPECT_EQ(sortedRows(root_ / "merged" / "trials.csv"), ref);
  EXPECT_EQ(trialsSummary(root_ / "j1"), trialsSummary(root_ / "j2"));
  EXPECT_EQ(trialsSummary(root_ / "merged"), trialsSummary(root_ / "j2"));
  EXPECT_NE(read(root_ / "j2" / "REPORT.md").find("| office | lazy-eager | shared | 2 |"), std::string::npos);
}

TEST_F(CampaignCliTest, ResumeRunsOnlyWhatIsMissing) {
  ASSERT_EQ(sim(campaign("fresh", "--trials 2 --jobs 2")).code, 0);
  ASSERT_EQ(sim(campaign("resumed", "--trials 2 --jobs 2")).code, 0);
  // As if interrupted after 8 trials: the first 8 rows, then half a line.
  {
    const auto lines = sortedRows(root_ / "resumed" / "trials.csv");
    std::ofstream f(root_ / "resumed" / "trials.csv", std::ios::trunc);
    for (std::size_t i = 0; i < 9; ++i) f << lines[i] << "\n";
    f << "office,2,4,lazy-eager,sha";
  }
  SimRun again = sim(campaign("resumed", "--trials 2 --jobs 2"));
  EXPECT_NE(again.code, 0);
  EXPECT_NE(again.output.find("--resume"), std::string::npos) << again.output;
  SimRun r = sim(campaign("resumed", "--trials 2 --jobs 2 --resume"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("dropped an incomplete last line"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("8 of 16 trials already done"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("8 trials run"), std::string::npos) << r.output;
  EXPECT_EQ(sortedRows(root_ / "resumed" / "trials.csv"), sortedRows(root_ / "fresh" / "trials.csv"));
  EXPECT_EQ(trialsSummary(root_ / "resumed"), trialsSummary(root_ / "fresh"));
  // Both runs on the directory are in runs.csv (the refused one is not) and
  // the report gives their total.
  {
    std::istringstream runs(read(root_ / "resumed" / "runs.csv"));
    std::vector<std::string> lines;
    for (std::string l; std::getline(runs, l);) lines.push_back(l);
    ASSERT_EQ(lines.size(), 3u) << read(root_ / "resumed" / "runs.csv");
    EXPECT_EQ(lines[0], "started_utc,wall_s,trials,jobs");
    EXPECT_NE(lines[1].find(",16,2"), std::string::npos) << lines[1];
    EXPECT_NE(lines[2].find(",8,2"), std::string::npos) << lines[2];
    EXPECT_NE(read(root_ / "resumed" / "REPORT.md").find("Over all 2 runs"), std::string::npos);
  }
  SimRun other = sim("campaign --scenarios office,warehouse --pedestrians 5 --no-timing --no-plots --out " +
                  (root_ / "resumed").string() + " --trials 3 --resume");
  EXPECT_NE(other.code, 0);
  EXPECT_NE(other.output.find("pedestrians=10"), std::string::npos) << other.output;
}

TEST_F(CampaignCliTest, BadOptionsAreNamed) {
  struct Bad {
    std::string args, says;
  } cases[] = {
      {"--scenarios nowhere --trials 1", "nowhere"},
      {"--scenarios office", "--trials"},
      {"--scenarios office --trials 0", "--trials"},
      {"--scenarios office --trials 1 --shard 2/2", "--shard"},
      {"--scenarios office --trials 1 --strategies quick", "--strategies"},
      {"--scenarios office --trials 1 --modes telepathic", "--modes"},
      {"--scenarios office --trials 1 --king maybe", "--king"},
      {"--scenarios office --trials 1 --frobnicate", "--frobnicate"},
  };
  for (const Bad& b : cases) {
    SimRun r = sim("campaign " + b.args + " --out " + (root_ / "bad").string());
    EXPECT_EQ(r.code, 2) << b.args << "\n" << r.output;
    EXPECT_NE(r.output.find(b.says), std::string::npos) << b.args << "\n" << r.output;
  }
  ASSERT_EQ(sim(campaign("p10", "--trials 1 --jobs 1")).code, 0);
  ASSERT_EQ(sim("campaign --scenarios office --pedestrians 3 --no-timing --no-plots --trials 1 --jobs 1 --out " +
                (root_ / "p3").string()).code, 0);
  SimRun mixed = sim("campaign-merge --no-plots --out " + (root_ / "mixed").string() + " " +
                     (root_ / "p10").string() + " " + (root_ / "p3").string());
  EXPECT_EQ(mixed.code, 2) << mixed.output;
  EXPECT_NE(mixed.output.find("pedestrians=3"), std::string::npos) << mixed.output;
  SimRun m = sim("campaign-merge --out " + (root_ / "m").string() + " " + (root_ / "nothing").string());
  EXPECT_NE(m.code, 0);
  EXPECT_NE(m.output.find("nothing"), std::string::npos) << m.output;
}

// One office trial: quick enough to run many times.
std::string oneTrial(const fs::path& dir, const std::string& extra = "",
                     const std::string& plan = "--trials 1 --strategies swift") {
  return "campaign --scenarios office --modes shared --pedestrians 5 --no-timing --no-plots --jobs "
         "1 --out " +
         dir.string() + " " + plan + " " + extra;
}

void append(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::app) << text;
}

TEST_F(CampaignCliTest, AZeroByteTableIsStartedAfresh) {
  fs::create_directories(root_ / "z");
  std::ofstream(root_ / "z" / "trials.csv").close();
  SimRun r = sim(oneTrial(root_ / "z", "--resume"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("empty (0 bytes"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 trials run"), std::string::npos) << r.output;
  const auto rows = sortedRows(root_ / "z" / "trials.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].rfind("scenario,seed,", 0), 0u) << rows[0];
  SimRun again = sim(oneTrial(root_ / "z", "--resume"));
  EXPECT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("1 of 1 trials already done"), std::string::npos) << again.output;
}

TEST_F(CampaignCliTest, ResumeKeepsOneRowPerTrialOfItsOwnPlan) {
  const fs::path d = root_ / "d", csv = d / "trials.csv";
  ASSERT_EQ(sim(oneTrial(d)).code, 0);
  const std::string row = sortedRows(csv).at(1);
  // Another plan is refused, naming what differs.
  for (const std::string& other : {std::string("--trials 2 --strategies swift"),
                                   std::string("--trials 1 --strategies swift --seed-base 7"),
                                   std::string("--trials 1 --strategies swift,lazy-eager")}) {
    SimRun r = sim(oneTrial(d, "--resume", other));
    EXPECT_EQ(r.code, 2) << other << "\n" << r.output;
    EXPECT_NE(r.output.find("records another trial plan"), std::string::npos) << other << "\n"
                                                                              << r.output;
  }
  SimRun twice =
      sim("campaign --scenarios office,office --trials 1 --out " + (root_ / "tw").string());
  EXPECT_EQ(twice.code, 2) << twice.output;
  EXPECT_NE(twice.output.find("'office' is given twice"), std::string::npos) << twice.output;
  // A repeated row is counted once.
  append(csv, row + "\n");
  SimRun rep = sim(oneTrial(d, "--resume"));
  ASSERT_EQ(rep.code, 0) << rep.output;
  EXPECT_NE(rep.output.find("1 repeated rows"), std::string::npos) << rep.output;
  EXPECT_NE(read(d / "summary.json").find("\"trials_total\": 1,"), std::string::npos)
      << read(d / "summary.json");
  EXPECT_EQ(sortedRows(csv).size(), 2u);
  // The same trial with another result: an error naming both lines.
  std::string crashed = row;
  crashed.replace(crashed.find(",ok,"), 4, ",crash,");
  append(csv, crashed + "\n");
  SimRun conflict = sim(oneTrial(d, "--resume"));
  EXPECT_EQ(conflict.code, 2) << conflict.output;
  EXPECT_NE(conflict.output.find(csv.string() + ":3"), std::string::npos) << conflict.output;
  EXPECT_NE(conflict.output.find(csv.string() + ":2"), std::string::npos) << conflict.output;
  SimRun merge =
      sim("campaign-merge --no-plots --out " + (root_ / "m").string() + " " + d.string());
  EXPECT_EQ(merge.code, 2) << merge.output;
  EXPECT_NE(merge.output.find(csv.string() + ":3"), std::string::npos) << merge.output;
  // A row of another scenario is not this campaign's.
  std::string foreign = row;
  foreign.replace(0, foreign.find(','), "building");
  const std::string header = sortedRows(csv).at(0);
  std::ofstream(csv, std::ios::trunc) << header << "\n" << row << "\n" << foreign << "\n";
  SimRun alien = sim(oneTrial(d, "--resume"));
  EXPECT_EQ(alien.code, 2) << alien.output;
  EXPECT_NE(alien.output.find(csv.string() +
                              ":3: trial building/1/swift/shared is not one of this campaign"),
            std::string::npos)
      << alien.output;
}

}  // namespace
