// Worker processes: a crash, a hang or an exception in one trial becomes a
// row of its own and the campaign goes on; every key gets exactly one row.
#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <map>
#include <stdexcept>

#include "tools/sim/campaign/worker_pool.hpp"

namespace pecman::sim::campaign {
namespace {

std::vector<TrialKey> keys(int n) {
  std::vector<TrialKey> out;
  for (int i = 0; i < n; ++i) out.push_back({"test", static_cast<std::uint64_t>(i), "swift", "shared"});
  return out;
}

TrialRow work(const TrialKey& k) {
  if (k.seed == 3) std::raise(SIGKILL);  // uncatchable, also under sanitizers
  if (k.seed == 5) ::pause();  // hangs until killed
  if (k.seed == 7) throw std::runtime_error("bad trial");
  if (k.seed == 8) ::_exit(3);
  TrialRow r;
  r.key = k;
  r.steps = static_cast<int>(k.seed) * 10;
  r.success = true;
  return r;
}

std::map<std::uint64_t, TrialRow> runAll(int n, int jobs) {
  std::map<std::uint64_t, TrialRow> rows;
  PoolOptions opt;
  opt.jobs = jobs;
  opt.trial_timeout_s = 1.0;
  const bool ok = runTrials(keys(n), work,
                            [&](const TrialRow& r) {
                              EXPECT_TRUE(rows.emplace(r.key.seed, r).second) << "duplicate row " << r.key.id();
                              return true;
                            },
                            opt);
  EXPECT_TRUE(ok);
  return rows;
}

void expectRows(const std::map<std::uint64_t, TrialRow>& rows, int n) {
  ASSERT_EQ(static_cast<int>(rows.size()), n);
  for (const auto& [seed, r] : rows) {
    switch (seed) {
      case 3:
        EXPECT_EQ(r.status, "crash");
        EXPECT_NE(r.note.find("signal 9"), std::string::npos) << r.note;
        break;
      case 5:
        EXPECT_EQ(r.status, "timeout");
        break;
      case 7:
        EXPECT_EQ(r.status, "error");
        EXPECT_EQ(r.note, "bad trial");
        break;
      case 8:
        EXPECT_EQ(r.status, "crash");
        EXPECT_NE(r.note.find("exit 3"), std::string::npos) << r.note;
        break;
      default:
        EXPECT_EQ(r.status, "ok") << seed;
        EXPECT_EQ(r.steps, static_cast<int>(seed) * 10);
        EXPECT_TRUE(r.success);
    }
  }
}

TEST(CampaignPoolTest, FailuresAreRowsAndTheRestRuns) { expectRows(runAll(12, 2), 12); }
TEST(CampaignPoolTest, OneWorkerGivesTheSameRows) { expectRows(runAll(12, 1), 12); }
TEST(CampaignPoolTest, MoreWorkersThanTrials) { expectRows(runAll(3, 8), 3); }

TEST(CampaignPoolTest, RowCallbackCanStopTheCampaign) {
  int seen = 0;
  PoolOptions opt;
  opt.jobs = 2;
  const bool ok = runTrials(keys(40), [](const TrialKey& k) { TrialRow r; r.key = k; return r; },
                            [&](const TrialRow&) { return ++seen < 5; }, opt);
  EXPECT_FALSE(ok);
  EXPECT_GE(seen, 5);
  EXPECT_LT(seen, 40);
}

}  // namespace
}  // namespace pecman::sim::campaign
