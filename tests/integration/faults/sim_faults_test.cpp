// Fault injection in the simulator (tools/sim/faults.hpp): lossy shared
// perception and obstacle updates, a planner that stops answering (the
// onboard e-stop must stop the robot), determinism. Full PECMAN loop with
// the King layer, Table I scenarios in cross mode, 4 agents, 30 pedestrians.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tools/sim/result_json.hpp"
#include "tools/sim/simulation.hpp"
#include "tools/sim/world_options.hpp"

namespace pecman::sim {
namespace {

struct Trace {
  TrialResult result;
  std::vector<double> t;               // time after each step [s]
  std::vector<core::Vec2> agent0;      // agent 0's position after each step
};

Trace runTrial(const std::string& scenario, std::uint64_t seed, const FaultConfig& faults, double time_limit = 600.0) {
  tools::WorldOptions w;
  w.scenario = scenario;
  w.seed = seed;
  w.config.seed = seed;
  w.config.time_limit = time_limit;
  w.config.faults = faults;
  EXPECT_TRUE(faults.validate(4).ok());
  Simulation sim(tools::buildScenario(w), w.config);
  const auto layer = tools::makeCorridorLayer(w);
  sim.setCorridorLayer(layer.get());
  Trace r;
  while (sim.step()) {
    r.t.push_back(sim.time());
    r.agent0.push_back(sim.agentPos(0));
  }
  r.result = sim.result();
  return r;
}

FaultConfig dropping(double p) {
  FaultConfig f;
  f.drop_rate = p;
  return f;
}

FaultConfig killing(double at, double restart = -1.0, double plan_timeout = 0.1) {
  FaultConfig f;
  f.kills.push_back({0, at, restart});
  f.plan_timeout = plan_timeout;
  return f;
}

// Time of the last step in [from, to) that moved agent 0 (-1: none).
double lastMove(const Trace& r, double from, double to) {
  double last = -1.0;
  for (std::size_t k = 1; k < r.t.size(); ++k) {
    if (r.t[k] < from - 1e-9 || r.t[k] >= to - 1e-9) continue;
    if (core::dist(r.agent0[k], r.agent0[k - 1]) > 1e-12) last = r.t[k];
  }
  return last;
}

// Path length agent 0 drove until `until` [m].
double travelled(const Trace& r, double until) {
  double d = 0.0;
  for (std::size_t k = 1; k < r.t.size() && r.t[k] <= until + 1e-9; ++k) d += core::dist(r.agent0[k], r.agent0[k - 1]);
  return d;
}

class DropRate : public ::testing::TestWithParam<const char*> {};

TEST_P(DropRate, TwentyPercentLossFleetStillCompletesWithoutWallCollisions) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const TrialResult r = runTrial(GetParam(), seed, dropping(0.2)).result;
    int shares = 0, offered = 0, updates = 0, received = 0;
    for (const AgentResult& a : r.agents) {
      shares += a.faults.shares_dropped;
      offered += a.faults.shares_offered;
      updates += a.faults.obstacle_updates_dropped;
      received += a.walls_received;
    }
    std::printf("%s seed %llu, drop 20%%: success %d, team %.2f s, wall collisions %d, robot contacts %d, "
                "%d of %d wall-portion messages lost (%d new portions delivered), %d obstacle updates lost\n",
                GetParam(), static_cast<unsigned long long>(seed), r.success, r.team_time_s, r.collisions,
                r.robot_collisions, shares, offered, received, updates);
    EXPECT_TRUE(r.success) << GetParam() << " seed " << seed;
    EXPECT_EQ(r.collisions, 0) << GetParam() << " seed " << seed;
    // The fault really happened, at about the configured rate.
    EXPECT_GT(shares, 0);
    EXPECT_GT(updates, 0);
    EXPECT_NEAR(static_cast<double>(shares) / std::max(1, offered), 0.2, 0.03) << shares << " lost of " << offered;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, DropRate, ::testing::Values("building", "office"));

TEST(SimFaults, TotalLossOfSharedPerceptionDeliversNoTeammateWalls) {
  const TrialResult r = runTrial("office", 1, dropping(1.0), 60.0).result;
  for (const AgentResult& a : r.agents) {
    EXPECT_EQ(a.walls_received, 0);
    EXPECT_GT(a.faults.shares_dropped, 0);
  }
  EXPECT_EQ(r.collisions, 0) << "own LiDAR alone must still keep robots off the walls";
}

TEST(SimFaults, KilledPlannerStopsTheRobotWithin150msAndItNeverMovesAgain) {
  const double kill = 5.0;
  const Trace r = runTrial("office", 1, killing(kill), 30.0);
  const AgentResult& a = r.result.agents[0];
  ASSERT_FALSE(a.reached);
  EXPECT_GT(lastMove(r, kill - 0.5, kill), 0.0) << "agent 0 must be driving when its planner dies";
  const double stopped = lastMove(r, kill, 1e9);
  std::printf("planner killed at %.2f s: last motion step ends at %.3f s (%.0f ms later), e-stop at %.3f s\n", kill,
              stopped, (stopped - kill) * 1e3, a.faults.estop_s);
  EXPECT_LE(stopped, kill + 0.15 + 1e-9) << "the robot kept moving more than 150 ms after its planner died";
  EXPECT_GE(a.faults.estop_s, kill - 1e-9);
  EXPECT_LE(a.faults.estop_s, kill + 0.15 + 1e-9);
  EXPECT_DOUBLE_EQ(lastMove(r, kill + 0.15 + 1e-6, 1e9), -1.0) << "moved again after the e-stop";
  EXPECT_GT(a.faults.estop_steps, 400);  // held for the rest of the 30 s trial
  EXPECT_NEAR(a.faults.planner_killed_s, kill, 1e-6);
}

TEST(SimFaults, WithoutTheShortPlanTimeoutTheKilledRobotWouldKeepMoving) {
  // Control for the test above: with a 1 s plan timeout the robot follows
  // its stale plan well past 150 ms, so the measurement can fail.
  const double kill = 5.0;
  const Trace r = runTrial("office", 1, killing(kill, -1.0, 1.0), 10.0);
  EXPECT_GT(lastMove(r, kill, 1e9), kill + 0.5);
  EXPECT_LE(lastMove(r, kill, 1e9), kill + 1.0 + 0.05 + 1e-9);
}

TEST(SimFaults, RestartedPlannerReleasesTheEStopAndTheFleetCompletes) {
  const Trace r = runTrial("office", 1, killing(5.0, 8.0));
  EXPECT_DOUBLE_EQ(lastMove(r, 5.2, 8.0), -1.0) << "moved while the planner was dead";
  EXPECT_GT(lastMove(r, 8.0, 1e9), 8.0) << "did not drive again after the restart";
  EXPECT_TRUE(r.result.success);
  EXPECT_EQ(r.result.collisions, 0);
  // The three seconds lost show in how far agent 0 got by the restart (its
  // arrival time need not: while it stood, the King layer let the others
  // pass, which can save it a wait later).
  const Trace free_run = runTrial("office", 1, FaultConfig{});
  EXPECT_LT(travelled(r, 8.0), travelled(free_run, 8.0) - 1.0) << "three seconds lost must show";
  EXPECT_NEAR(travelled(r, 5.0), travelled(free_run, 5.0), 1e-9) << "the runs are the same until the kill";
}

TEST(SimFaults, SameSeedSameFaultsSameResult) {
  const FaultConfig f = [] {
    FaultConfig c = dropping(0.2);
    c.kills.push_back({1, 6.0, 9.0});
    return c;
  }();
  const std::string a = toJson(runTrial("office", 3, f).result, false).dump();
  const std::string b = toJson(runTrial("office", 3, f).result, false).dump();
  EXPECT_EQ(a, b);
  EXPECT_NE(a, toJson(runTrial("office", 4, f).result, false).dump());
  EXPECT_NE(a.find("\"shares_dropped\""), std::string::npos);
  // No faults: the summary has no fault counters (identical to a build without them).
  EXPECT_EQ(toJson(runTrial("office", 3, FaultConfig{}).result, false).dump().find("faults"), std::string::npos);
}

}  // namespace
}  // namespace pecman::sim
