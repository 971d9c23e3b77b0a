// The Table I generators: exact wall counts, solvable for every agent,
// deterministic per seed, different across seeds.
#include <gtest/gtest.h>

#include "tools/sim/scenario.hpp"
#include "tools/sim/simulation.hpp"

namespace pecman::sim {
namespace {

class ScenarioTableTest : public ::testing::TestWithParam<const char*> {};

TEST_P(ScenarioTableTest, ExactWallCountSolvableAndInside) {
  const ScenarioSpec* spec = findScenario(GetParam());
  ASSERT_NE(spec, nullptr);
  for (std::uint64_t seed : {1u, 2u}) {
    const int agents = spec->max_agents;
    auto s = generateScenario(spec->name, seed, agents);
    ASSERT_TRUE(s) << s.error().message;
    EXPECT_EQ(static_cast<int>(s->walls.size()), spec->walls) << spec->name << " seed " << seed;
    EXPECT_EQ(s->iterations, spec->iterations);
    ASSERT_EQ(static_cast<int>(s->starts.size()), agents);
    ASSERT_EQ(s->goals.size(), s->starts.size());
    for (std::size_t i = 0; i < s->starts.size(); ++i) {
      for (core::Vec2 p : {s->starts[i], s->goals[i]}) {
        EXPECT_GT(p.x(), 0.0);
        EXPECT_GT(p.y(), 0.0);
        EXPECT_LT(p.x(), spec->size);
        EXPECT_LT(p.y(), spec->size);
        EXPECT_GE(s->walls.nearestWallDistance(p), 0.5) << "agent " << i << " too close to a wall";
      }
      EXPECT_TRUE(reachable(s->walls, s->starts[i], s->goals[i], 0.5))
          << spec->name << " seed " << seed << " agent " << i;
      // Cross mode: the goal is the opposite corner's region.
      EXPECT_GT((s->goals[i] - s->starts[i]).norm(), 0.5 * spec->size);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(TableI, ScenarioTableTest,
                         ::testing::Values("building", "office", "warehouse", "hospital", "airport",
                                           "campus", "university"));

std::vector<double> flatten(const Scenario& s) {
  std::vector<double> v;
  for (const auto& w : s.walls.walls()) {
    v.insert(v.end(), {w.a.x(), w.a.y(), w.b.x(), w.b.y()});
  }
  return v;
}

// Automatic starts and goals on a walls file keep 2 radii + 0.5 m from each
// other, every start and every goal (an 8-robot soak on the Building floor
// plan had three goals within 0.5 m of each other in one corner: the
// robots blocked each other there for good), and a map too small for them
// is an error, not overlapping robots.
TEST(ScenarioOnWalls, AutomaticStartsAndGoalsAreApart) {
  auto walls = generateScenario("building", 1, 2);
  ASSERT_TRUE(walls) << walls.error().message;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    auto s = scenarioOnWalls("building", walls->walls, 8, seed, {}, {}, 0.5);
    ASSERT_TRUE(s) << s.error().message;
    std::vector<core::Vec2> ends = s->starts;
    ends.insert(ends.end(), s->goals.begin(), s->goals.end());
    ASSERT_EQ(ends.size(), 16u);
    double closest = 1e9;
    for (std::size_t i = 0; i < ends.size(); ++i) {
      for (std::size_t j = i + 1; j < ends.size(); ++j) closest = std::min(closest, core::dist(ends[i], ends[j]));
    }
    EXPECT_GE(closest, 1.5) << "seed " << seed;
  }
  core::WallMap tiny(core::Box{core::Vec2(0, 0), core::Vec2(4, 4)});
  auto crowded = scenarioOnWalls("tiny", tiny, 8, 1, {}, {}, 0.5);
  ASSERT_FALSE(crowded);
  EXPECT_NE(crowded.error().message.find("does not hold 8 start/goal pairs"), std::string::npos)
      << crowded.error().message;
}

// A SLAM-like map, 30 x 30 m at 0.1 m/cell: unknown everywhere except a
// known-free 10 x 10 m building at [10, 20]^2 (outlined by its four walls) and
// an occupied band 1 m wide along the grid's border.
struct SlamLikeMap {
  core::OccupancyGrid grid;
  core::WallMap walls{core::Box{core::Vec2(0, 0), core::Vec2(30, 30)}};
  static bool inside(core::Vec2 p) { return p.x() > 10 && p.x() < 20 && p.y() > 10 && p.y() < 20; }
  explicit SlamLikeMap(bool with_building = true) {
    grid.width = grid.height = 300;
    grid.resolution = 0.1;
    grid.data.assign(300 * 300, -1);
    for (std::uint32_t y = 0; y < 300; ++y) {
      for (std::uint32_t x = 0; x < 300; ++x) {
        const core::Vec2 c((x + 0.5) * 0.1, (y + 0.5) * 0.1);
        std::int8_t& v = grid.data[y * 300 + x];
        if (x < 10 || y < 10 || x >= 290 || y >= 290) v = 100;
        if (with_building && inside(c)) v = 0;
      }
    }
    const core::Vec2 a(10, 10), b(20, 10), c(20, 20), d(10, 20);
    for (const auto& [p, q] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, d}, std::pair{d, a}}) {
      EXPECT_TRUE(walls.addWall({p, q}));
    }
  }
  MapCells cells() const { return mapCells(grid, 65.0, 19.6); }
};

// Automatic pairs on a real map lie in its known-free cells: before, the
// flood fill saw only walls, so the unknown exterior (8 times the building)
// was the largest free region and goals landed in the bounding box's
// corners, here occupied. Pedestrians walk only on known-free cells too.
TEST(ScenarioOnWalls, AutomaticPairsAndPedestriansStayInTheKnownFreeBuilding) {
  const SlamLikeMap map;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    auto s = scenarioOnWalls("slam", map.walls, 4, seed, {}, {}, 0.55, std::nullopt, map.cells());
    ASSERT_TRUE(s) << s.error().message;
    ASSERT_EQ(s->starts.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_TRUE(SlamLikeMap::inside(s->starts[i])) << "seed " << seed << " start " << i;
      EXPECT_TRUE(SlamLikeMap::inside(s->goals[i])) << "seed " << seed << " goal " << i;
      EXPECT_GE(s->walls.nearestWallDistance(s->starts[i]), 0.55);
      EXPECT_GE(s->walls.nearestWallDistance(s->goals[i]), 0.55);
    }
    ASSERT_TRUE(s->walkable);
    SimConfig cfg;
    cfg.pedestrians = 20;
    cfg.seed = seed;
    Simulation sim(std::move(s).value(), cfg);
    for (int step = 0; step < 100 && sim.step(); ++step) {
      for (const Pedestrian& p : sim.pedestrians()) {
        ASSERT_TRUE(SlamLikeMap::inside(p.pos)) << "seed " << seed << " step " << step << ": pedestrian at ("
                                                << p.pos.x() << ", " << p.pos.y() << ")";
      }
    }
  }
  // Given pairs may lie anywhere clear of walls and solid (a user's choice).
  auto given = scenarioOnWalls("slam", map.walls, 1, 1, {core::Vec2(5, 5)}, {core::Vec2(25, 25)}, 0.55,
                               std::nullopt, map.cells());
  EXPECT_TRUE(given) << given.error().message;
  auto solid = scenarioOnWalls("slam", map.walls, 1, 1, {core::Vec2(0.5, 5)}, {core::Vec2(25, 25)}, 0.55,
                               std::nullopt, map.cells());
  EXPECT_FALSE(solid);
}

// No robot standing at its start or goal may cut another's way (on
// building_31 a goal lay in a dead end behind another robot's goal, which
// stood there for the rest of the run). In a 1.8 m corridor a standing robot
// closes the way, so two agents fit only if neither has an end of the other
// between its start and its goal; the farthest-goal draw never gives that,
// and the picker says so instead of handing out a deadlock. One agent fits.
TEST(ScenarioOnWalls, NoRobotAtItsEndsCutsAnothersWay) {
  core::WallMap corridor(core::Box{core::Vec2(0, 0), core::Vec2(30, 1.8)});
  ASSERT_TRUE(corridor.addWall({core::Vec2(0, 0), core::Vec2(30, 0)}));
  ASSERT_TRUE(corridor.addWall({core::Vec2(0, 1.8), core::Vec2(30, 1.8)}));
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    auto two = scenarioOnWalls("corridor", corridor, 2, seed, {}, {}, 0.5);
    if (two) {  // only with disjoint stretches
      const auto lo = [&](int i) { return std::min(two->starts[i].x(), two->goals[i].x()); };
      const auto hi = [&](int i) { return std::max(two->starts[i].x(), two->goals[i].x()); };
      EXPECT_TRUE(hi(0) < lo(1) || hi(1) < lo(0)) << "seed " << seed << ": agent stretches overlap";
    } else {
      EXPECT_NE(two.error().message.find("cuts another's way"), std::string::npos) << two.error().message;
    }
    EXPECT_TRUE(scenarioOnWalls("corridor", corridor, 1, seed, {}, {}, 0.5));
  }
}

TEST(ScenarioOnWalls, AMapWithoutKnownFreeSpaceIsAClearError) {
  const SlamLikeMap map(false);
  auto s = scenarioOnWalls("slam", map.walls, 2, 1, {}, {}, 0.55, std::nullopt, map.cells());
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("no known-free space"), std::string::npos) << s.error().message;
}

TEST(ScenarioTest, SameSeedSameWorldOtherSeedOtherWorld) {
  auto a = generateScenario("office", 7, 4);
  auto b = generateScenario("office", 7, 4);
  auto c = generateScenario("office", 8, 4);
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(flatten(*a), flatten(*b));
  EXPECT_NE(flatten(*a), flatten(*c));
}

TEST(ScenarioTest, TableValues) {
  const auto& specs = scenarioSpecs();
  ASSERT_EQ(specs.size(), 7u);
  const ScenarioSpec* u = findScenario("university");
  ASSERT_NE(u, nullptr);
  EXPECT_EQ(u->size, 192.0);
  EXPECT_EQ(u->walls, 400);
  EXPECT_EQ(u->iterations, 160000);
  EXPECT_EQ(findScenario("building")->walls, 41);
  EXPECT_EQ(findScenario("office")->walls, 42);
  EXPECT_EQ(findScenario("warehouse")->walls, 28);
  EXPECT_EQ(findScenario("nowhere"), nullptr);
}

TEST(ScenarioTest, BadRequestsAreErrors) {
  EXPECT_FALSE(generateScenario("nowhere", 1, 4));
  EXPECT_FALSE(generateScenario("office", 1, 0));
  EXPECT_TRUE(generateScenario("office", 1, 1));
  EXPECT_FALSE(generateScenario("office", 1, 9));
}

TEST(ScenarioTest, ReachableSeesAClosedWall) {
  core::WallMap m(core::Box{{0, 0}, {10, 10}});
  ASSERT_TRUE(m.addWall({{5, 0}, {5, 10}}));
  EXPECT_FALSE(reachable(m, {2, 5}, {8, 5}, 0.3));
  core::WallMap open(core::Box{{0, 0}, {10, 10}});
  ASSERT_TRUE(open.addWall({{5, 0}, {5, 8}}));
  EXPECT_TRUE(reachable(open, {2, 5}, {8, 5}, 0.3));
  EXPECT_FALSE(reachable(open, {2, 5}, {8, 5}, 1.2));  // the 2 m gap is too narrow for 2.4 m
}

}  // namespace
}  // namespace pecman::sim
