// The multi-agent trial loop: deterministic per seed, no wall collisions,
// every agent arrives, perception modes behave as named, the King layer plugs in.
#include <gtest/gtest.h>

#include <cmath>

#include "tools/sim/corridor_layer.hpp"
#include "tools/sim/planner_cache.hpp"
#include "tools/sim/result_json.hpp"
#include "tools/sim/scenario.hpp"
#include "tools/sim/simulation.hpp"
#include "tools/sim/smart_bench.hpp"
#include "tools/sim/world_options.hpp"

namespace pecman::sim {
namespace {

TrialResult runTrial(const std::string& name, std::uint64_t seed, bool shared,
                     planner::Strategy strategy, bool king = true, int pedestrians = 30,
                     PlannerCache* cache = nullptr) {
  tools::WorldOptions w;
  w.scenario = name;
  w.seed = seed;
  w.king = king;
  w.config.seed = seed;
  w.config.shared = shared;
  w.config.strategy = strategy;
  w.config.pedestrians = pedestrians;
  Simulation sim(tools::buildScenario(w), w.config, nullptr, cache);
  const auto layer = tools::makeCorridorLayer(w);
  sim.setCorridorLayer(layer.get());
  return sim.run();
}

TEST(SimulationTest, SameSeedBitIdenticalResult) {
  const auto a = runTrial("office", 3, true, planner::Strategy::kLazyEager);
  const auto b = runTrial("office", 3, true, planner::Strategy::kLazyEager);
  EXPECT_EQ(toJson(a, false).dump(), toJson(b, false).dump());
  const auto c = runTrial("office", 4, true, planner::Strategy::kLazyEager);
  EXPECT_NE(toJson(a, false).dump(), toJson(c, false).dump());
}

TEST(SimulationTest, PlannerCacheGivesTheSameTrials) {
  // The four cells of a (scenario, seed) share their initial trees through
  // the cache; every trial must equal the one built from scratch.
  PlannerCache cache;
  for (const auto strategy : {planner::Strategy::kLazyEager, planner::Strategy::kSwift}) {
    for (const bool shared : {false, true}) {
      const auto fresh = runTrial("hospital", 2, shared, strategy);
      const auto cached = runTrial("hospital", 2, shared, strategy, true, 30, &cache);
      EXPECT_EQ(toJson(fresh, false).dump(), toJson(cached, false).dump())
          << planner::toString(strategy) << (shared ? " shared" : " independent");
    }
  }
  EXPECT_EQ(cache.misses(), 4u);  // one build per agent
  EXPECT_EQ(cache.hits(), 12u);
  // Another seed is another tree.
  runTrial("hospital", 3, true, planner::Strategy::kLazyEager, true, 30, &cache);
  EXPECT_EQ(cache.misses(), 8u);
}

struct Case {
  const char* scenario;
  bool shared;
  planner::Strategy strategy;
};

class SimulationCaseTest : public ::testing::TestWithParam<Case> {};

TEST_P(SimulationCaseTest, EveryAgentArrivesWithoutWallCollisions) {
  const Case c = GetParam();
  for (std::uint64_t seed : {1u, 2u}) {
    const TrialResult r = runTrial(c.scenario, seed, c.shared, c.strategy);
    EXPECT_TRUE(r.success) << c.scenario << " seed " << seed;
    EXPECT_EQ(r.collisions, 0) << c.scenario << " seed " << seed;
    ASSERT_EQ(r.agents.size(), 4u);
    double slowest = 0.0;
    for (const AgentResult& a : r.agents) {
      EXPECT_TRUE(a.reached);
      EXPECT_GT(a.distance_m, 10.0);  // cross mode: corner to corner of a 32 m map
      slowest = std::max(slowest, a.time_s);
      if (c.shared) {
        EXPECT_GT(a.walls_received, 0) << "shared perception delivers teammates' walls";
      } else {
        EXPECT_EQ(a.walls_received, 0) << "independent agents receive nothing";
      }
      EXPECT_GT(a.walls_discovered, 0);
    }
    EXPECT_DOUBLE_EQ(r.team_time_s, slowest);
  }
}

INSTANTIATE_TEST_SUITE_P(
    SmallMaps, SimulationCaseTest,
    ::testing::Values(Case{"building", true, planner::Strategy::kLazyEager},
                      Case{"building", false, planner::Strategy::kLazyEager},
                      Case{"office", true, planner::Strategy::kSwift},
                      Case{"warehouse", false, planner::Strategy::kSwift},
                      Case{"warehouse", true, planner::Strategy::kEager},
                      Case{"office", true, planner::Strategy::kFullRebuild}));

TEST(SimulationTest, WithoutPedestriansThereAreNoPedestrianContacts) {
  const TrialResult r = runTrial("building", 5, true, planner::Strategy::kLazyEager, true, 0);
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.ped_collisions, 0);
}

// Contacts are counted twice (issue 20 item 4): steps in contact (contact
// time / dt, *_collisions) and onsets (*_contacts: a touch counts once
// however long it lasts; robot onsets once per pair in the trial total).
// Office seed 1 (30 pedestrians) has pedestrian touches lasting several steps.
TEST(SimulationTest, ContactsCountOnsetsBesideContactSteps) {
  const TrialResult r = runTrial("office", 1, true, planner::Strategy::kLazyEager);
  ASSERT_GT(r.ped_collisions, 0) << "the trial this test relies on has no pedestrian contact any more";
  EXPECT_GE(r.ped_contacts, 1);
  EXPECT_LT(r.ped_contacts, r.ped_collisions) << "every touch lasted one step only?";
  int ped = 0, robot = 0;
  for (const AgentResult& a : r.agents) {
    EXPECT_LE(a.ped_contacts, a.ped_collisions);
    EXPECT_EQ(a.ped_contacts == 0, a.ped_collisions == 0);
    EXPECT_LE(a.robot_contacts, a.robot_collisions);
    ped += a.ped_contacts;
    robot += a.robot_contacts;
  }
  EXPECT_EQ(r.ped_contacts, ped);
  EXPECT_EQ(r.robot_contacts * 2, robot);
  const auto j = toJson(r, false);
  EXPECT_EQ(j.at("ped_contacts").get<int>(), r.ped_contacts);
  EXPECT_EQ(j.at("agents").at(0).at("ped_contacts").get<int>(), r.agents[0].ped_contacts);
}

// A robot without progress is reported stuck (issue 20 item 3), here the
// case the picker now avoids: on building_31, agent 1 arrives at its goal in
// the dead end 1.9 m before agent 0's goal and stands there; agent 0 (held
// up by pedestrians on the way, seed 1) has no way past. It is stuck once,
// from its last progress to the end; the agent that arrived never was.
TEST(SimulationTest, ARobotWithoutProgressIsReportedStuck) {
  tools::WorldOptions w;
  w.map_yaml = std::string(PECMAN_SOURCE_DIR) + "/tests/data/maps/building_31.yaml";
  w.starts = {core::Vec2(-1.55, -4.85), core::Vec2(-3.25, 4.95)};
  w.goals = {core::Vec2(-18.95, 17.15), core::Vec2(-17.05, 17.35)};
  w.agents = 2;
  w.config.time_limit = 120.0;
  Simulation sim(tools::buildScenario(w), w.config);
  const TrialResult r = sim.run();
  ASSERT_EQ(r.agents.size(), 2u);
  EXPECT_TRUE(r.agents[1].reached);
  EXPECT_EQ(r.agents[1].stuck_episodes, 0);
  ASSERT_FALSE(r.agents[0].reached) << "agent 0 got past the parked robot: the case this test relies on is gone";
  EXPECT_EQ(r.agents[0].stuck_episodes, 1);
  EXPECT_GT(r.agents[0].stuck_s, 60.0);
  EXPECT_LE(r.agents[0].stuck_s, 120.0);
  EXPECT_EQ(r.stuck_agents, 1);
  const auto j = toJson(r, false);
  EXPECT_EQ(j.at("stuck_agents").get<int>(), 1);
  EXPECT_EQ(j.at("agents").at(0).at("stuck_episodes").get<int>(), 1);
}

// A pushed robot drives to its push target at its own speed at most (issue 20
// item 4: the simulator displaced it at once, up to 5 m/s, and a pushed
// robot covered 3,000 m in 600 s). A layer that pushes agent 0 to a point
// 3 m away every step: it arrives after 3 / (2.5 m/s) = 1.2 s, never
// faster than 2.5 m/s.
TEST(SimulationTest, APushedRobotMovesAtItsOwnSpeedAtMost) {
  struct PushLayer : CorridorLayer {
    core::Vec2 target{0.0, 0.0};
    void step(double, double, std::span<const AgentView> agents, const core::WallMap&,
              std::span<core::CoordCommand> out) override {
      for (std::size_t i = 0; i < agents.size(); ++i) out[i] = core::CoordCommand{core::CoordMode::kHold, agents[i].pos, 0.0, 0};
      out[0] = core::CoordCommand{core::CoordMode::kPushed, target, 0.0, 1};
    }
  };
  core::WallMap room(core::Box{core::Vec2(0, 0), core::Vec2(20, 20)});
  auto scenario = scenarioOnWalls("room", room, 2, 1, {core::Vec2(5, 5), core::Vec2(15, 15)},
                                  {core::Vec2(15, 5), core::Vec2(5, 15)}, 0.55);
  ASSERT_TRUE(scenario) << scenario.error().message;
  SimConfig cfg;
  cfg.pedestrians = 0;
  cfg.time_limit = 3.0;
  Simulation sim(std::move(scenario).value(), cfg);
  PushLayer layer;
  layer.target = core::Vec2(5, 8);
  sim.setCorridorLayer(&layer);
  core::Vec2 last = sim.agentPos(0);
  double arrived = -1.0;
  while (sim.step()) {
    const core::Vec2 p = sim.agentPos(0);
    ASSERT_LE(core::dist(p, last), cfg.robot_speed * cfg.dt + 1e-9) << "at t = " << sim.time();
    last = p;
    if (arrived < 0.0 && core::dist(p, layer.target) < 1e-9) arrived = sim.time();
  }
  EXPECT_NEAR(arrived, 3.0 / cfg.robot_speed, cfg.dt + 1e-9);
}

TEST(SimulationTest, KingLayerOffStillRunsTheLoop) {
  const TrialResult r = runTrial("office", 2, true, planner::Strategy::kLazyEager, false);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GT(r.steps, 0);
}

TEST(SimulationTest, StepByStepMatchesRun) {
  tools::WorldOptions w;
  w.scenario = "office";
  w.seed = 9;
  w.config.seed = 9;
  Simulation a(tools::buildScenario(w), w.config);
  const auto la = tools::makeCorridorLayer(w);
  a.setCorridorLayer(la.get());
  int steps = 0;
  while (a.step()) ++steps;
  EXPECT_TRUE(a.finished());
  const TrialResult ra = a.result();
  EXPECT_EQ(toJson(ra, false).dump(), toJson(runTrial("office", 9, true, planner::Strategy::kLazyEager), false).dump());
  EXPECT_GE(ra.steps, steps);
}

// A real ROS map_server map (regression: point speckles used to be walls no
// ray could see, and auto-picked goals could sit behind gaps the planner's
// clearance cannot pass).
TEST(SimulationTest, RealMapIntelEveryAgentArrivesWithoutWallCollisions) {
  tools::WorldOptions w;
  w.map_yaml = std::string(PECMAN_SOURCE_DIR) + "/tests/data/maps/intel.yaml";
  w.agents = 3;
  w.seed = 1;
  w.config.seed = 1;
  Simulation sim(tools::buildScenario(w), w.config);
  const auto layer = tools::makeCorridorLayer(w);
  sim.setCorridorLayer(layer.get());
  const TrialResult r = sim.run();
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.collisions, 0);
  for (const AgentResult& a : r.agents) EXPECT_TRUE(a.reached);
}

// smart-bench --dt 1e-9 ran forever (1.2e11 steps per trial): a step size
// that gives more than 1e6 steps per trial is refused up front.
TEST(SmartBenchConfig, StepCountIsBounded) {
  SmartBenchConfig c;
  EXPECT_TRUE(c.validate());
  c.dt = 1e-9;
  auto v = c.validate();
  ASSERT_FALSE(v);
  EXPECT_EQ(v.error().message.rfind("dt must be in (0, 1] s and give at most 1e6 steps", 0), 0u)
      << v.error().message;
  c.dt = 1.01 * c.time_limit / SmartBenchConfig::kMaxSteps;
  EXPECT_TRUE(c.validate());
  c.dt = 0.1;
  c.robot_speed = std::nan("");
  EXPECT_FALSE(c.validate());
}

}  // namespace
}  // namespace pecman::sim
