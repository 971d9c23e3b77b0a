// End to end on sim::Simulation: the corridor stress test with the King
// layer (every agent through, no contact, each agent King once) and the
// determinism of a trial.
#include <gtest/gtest.h>

#include "tools/sim/corridor/corridor_trial.hpp"

namespace pecman::sim::corridor {
namespace {

TEST(CorridorTrial, KingSequencingGetsSixAgentsThroughWithoutContact) {
  TrialConfig cfg;
  cfg.policy = Policy::kKing;
  cfg.agents = 6;
  cfg.seed = 5;
  cfg.sim.pedestrians = 0;
  cfg.sim.time_limit = 120.0;
  cfg.record = true;
  const CorridorTrial t = runCorridorTrial(cfg, nullptr);
  ASSERT_TRUE(t.error.empty()) << t.error;
  EXPECT_TRUE(t.success);
  EXPECT_FALSE(t.deadlock);
  EXPECT_EQ(t.reached, 6);
  EXPECT_EQ(t.robot_contacts, 0);
  EXPECT_EQ(t.wall_collisions, 0);
  EXPECT_EQ(t.kings.size(), 6u) << "every agent was King once, in turn";
  EXPECT_LT(t.time_s, 60.0);
  EXPECT_FALSE(t.frames.empty());
}

// The 100-trial stress test (seed 1) had a contact in exactly these trials,
// all at the hand-over between the first and second King: a robot the King
// moved was put where a holding robot stood (docs/COORDINATION.md).
TEST(CorridorTrial, TheTrialsWhoseKingHandOverGrazedHaveNoContact) {
  for (const std::uint64_t seed : {1, 7, 12, 26, 59, 68, 90}) {
    TrialConfig cfg;
    cfg.policy = Policy::kKing;
    cfg.agents = 6;
    cfg.seed = seed;
    cfg.sim.pedestrians = 0;
    cfg.sim.time_limit = 120.0;
    const CorridorTrial t = runCorridorTrial(cfg, nullptr);
    ASSERT_TRUE(t.error.empty()) << t.error;
    EXPECT_TRUE(t.success) << "seed " << seed;
    EXPECT_EQ(t.robot_contacts, 0) << "seed " << seed << ", smallest gap " << t.min_gap_m << " m";
  }
}

TEST(CorridorTrial, SameSeedSameTrial) {
  TrialConfig cfg;
  cfg.policy = Policy::kKing;
  cfg.agents = 4;
  cfg.seed = 9;
  cfg.sim.pedestrians = 0;
  const CorridorTrial a = runCorridorTrial(cfg, nullptr);
  const CorridorTrial b = runCorridorTrial(cfg, nullptr);
  EXPECT_EQ(a.success, b.success);
  EXPECT_DOUBLE_EQ(a.time_s, b.time_s);
  EXPECT_EQ(a.kings, b.kings);
  EXPECT_EQ(a.pushes, b.pushes);
  EXPECT_EQ(a.steps, b.steps);
}

TEST(CorridorTrial, BadSetupIsAnError) {
  TrialConfig cfg;
  cfg.agents = 12;
  const CorridorTrial t = runCorridorTrial(cfg, nullptr);
  EXPECT_FALSE(t.error.empty());
  EXPECT_FALSE(t.success);
}

}  // namespace
}  // namespace pecman::sim::corridor
