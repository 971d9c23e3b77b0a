// ORCA baseline: the linear programs, the half-planes, and two agents
// head-on in the open and in a corridor.
#include <gtest/gtest.h>

#include <vector>

#include "tools/sim/corridor/orca.hpp"

namespace pecman::sim::corridor {
namespace {

TEST(OrcaLp, PreferredVelocityInsideEveryPlaneIsKept) {
  const std::vector<HalfPlane> planes = {{Vec2(1, 0), -1.0}, {Vec2(0, 1), -2.0}};
  Vec2 v;
  EXPECT_EQ(solveLp2(planes, 3.0, Vec2(0.5, 0.5), false, v), planes.size());
  EXPECT_NEAR(v.x(), 0.5, 1e-12);
  EXPECT_NEAR(v.y(), 0.5, 1e-12);
}

TEST(OrcaLp, AViolatedPlaneProjectsOntoItsLineAndTheSpeedDisc) {
  // v.x >= 1; preferred (0, 0.5): closest allowed is (1, 0.5).
  std::vector<HalfPlane> planes = {{Vec2(1, 0), 1.0}};
  Vec2 v;
  ASSERT_EQ(solveLp2(planes, 3.0, Vec2(0, 0.5), false, v), 1u);
  EXPECT_NEAR(v.x(), 1.0, 1e-12);
  EXPECT_NEAR(v.y(), 0.5, 1e-12);
  // Preferred far outside the speed disc: clipped to it on the line.
  ASSERT_EQ(solveLp2(planes, 2.0, Vec2(0, 10), false, v), 1u);
  EXPECT_NEAR(v.x(), 1.0, 1e-12);
  EXPECT_NEAR(v.norm(), 2.0, 1e-9);
  // Two planes: v.x >= 1 and v.y >= 1, preferred 0: the corner.
  planes.push_back({Vec2(0, 1), 1.0});
  ASSERT_EQ(solveLp2(planes, 3.0, Vec2(0, 0), false, v), 2u);
  EXPECT_NEAR(v.x(), 1.0, 1e-9);
  EXPECT_NEAR(v.y(), 1.0, 1e-9);
}

TEST(OrcaLp, InfeasibleSoftPlanesGiveTheLeastPenetration) {
  // v.x >= 1 and v.x <= -1 cannot both hold: the 3-D program splits the
  // difference (x = 0, penetration 1 into each).
  const std::vector<HalfPlane> planes = {{Vec2(1, 0), 1.0}, {Vec2(-1, 0), 1.0}};
  Vec2 v;
  const std::size_t ok = solveLp2(planes, 3.0, Vec2(0.3, 0.2), false, v);
  ASSERT_EQ(ok, 1u);
  std::vector<HalfPlane> scratch;
  solveLp3(planes, 0, ok, 3.0, v, scratch);
  EXPECT_NEAR(v.x(), 0.0, 1e-9);
  EXPECT_NEAR(planes[0].violation(v), planes[1].violation(v), 1e-9);
  // With the first plane hard, all the penetration goes into the second.
  v = Vec2(0.3, 0.2);
  solveLp3(planes, 1, 1, 3.0, v, scratch);
  EXPECT_GE(v.x(), 1.0 - 1e-9);
}

TEST(OrcaPlanes, HeadOnNeighbourForbidsApproachingIt) {
  OrcaAgent a{Vec2(0, 0), Vec2(1, 0), Vec2(1, 0), 0.5, 2.0, true};
  OrcaAgent b{Vec2(4, 0), Vec2(-1, 0), Vec2(-1, 0), 0.5, 2.0, true};
  const HalfPlane h = Orca::agentPlane(a, b, 1.0, 2.0, 0.05);
  EXPECT_GT(h.violation(a.vel), 0.0) << "the current head-on velocity collides within tau";
  EXPECT_LE(h.violation(Vec2(0, 0)), 0.0) << "standing still is allowed";
  const HalfPlane w = Orca::wallPlane(Vec2(0, 0.2), 0.5, Vec2(0, 1.0), 1.0, 0.05);
  EXPECT_GT(w.violation(Vec2(0, 1.0)), 0.0) << "towards the wall at 1 m/s: too fast";
  EXPECT_LE(w.violation(Vec2(1.0, 0.0)), 0.0) << "along the wall: fine";
}

// Steps agents with ORCA; returns the smallest gap between discs and the
// smallest wall clearance (centre distance minus radius) seen.
struct OrcaRun {
  double min_gap = 1e9;
  double min_wall = 1e9;
  double max_lateral = 0.0;
};

OrcaRun simulate(std::vector<OrcaAgent>& agents, const std::vector<Vec2>& goals,
             const core::WallMap* walls, double seconds, OrcaParams params = {}) {
  Orca orca(params);
  const double dt = 0.05;
  OrcaRun run;
  std::vector<Vec2> next(agents.size());
  for (int s = 0; s < static_cast<int>(seconds / dt); ++s) {
    for (std::size_t i = 0; i < agents.size(); ++i) {
      const Vec2 to_goal = goals[i] - agents[i].pos;
      const double d = to_goal.norm();
      agents[i].pref_vel = d > 1e-9 ? Vec2(to_goal / d * std::min(agents[i].max_speed, d / dt))
                                    : Vec2(0, 0);
    }
    for (std::size_t i = 0; i < agents.size(); ++i) next[i] = orca.velocity(agents, i, walls, dt);
    for (std::size_t i = 0; i < agents.size(); ++i) {
      agents[i].vel = next[i];
      agents[i].pos += next[i] * dt;
      run.max_lateral = std::max(run.max_lateral, std::abs(agents[i].pos.y()));
      if (walls) {
        run.min_wall = std::min(run.min_wall,
                                walls->nearestWallDistance(agents[i].pos) - agents[i].radius);
      }
    }
    for (std::size_t i = 0; i < agents.size(); ++i) {
      for (std::size_t j = i + 1; j < agents.size(); ++j) {
        run.min_gap = std::min(run.min_gap, core::dist(agents[i].pos, agents[j].pos) -
                                                agents[i].radius - agents[j].radius);
      }
    }
  }
  return run;
}

TEST(Orca, TwoAgentsHeadOnInTheOpenAvoidEachOtherAndArrive) {
  std::vector<OrcaAgent> agents = {{Vec2(-5, 0), Vec2(0, 0), Vec2(0, 0), 0.5, 2.5, true},
                                   {Vec2(5, 0), Vec2(0, 0), Vec2(0, 0), 0.5, 2.5, true}};
  const std::vector<Vec2> goals = {Vec2(5, 0), Vec2(-5, 0)};
  const OrcaRun run = simulate(agents, goals, nullptr, 12.0);
  EXPECT_LT(core::dist(agents[0].pos, goals[0]), 0.05);
  EXPECT_LT(core::dist(agents[1].pos, goals[1]), 0.05);
  EXPECT_GT(run.min_gap, -0.01) << "no overlap (1 cm tolerance for the discrete step)";
  EXPECT_GT(run.max_lateral, 0.3) << "they went round each other, not through";
}

core::WallMap corridor(double half_width) {
  core::WallMap w(core::Box{Vec2(-10, -5), Vec2(10, 5)}, 0.5);
  EXPECT_TRUE(w.addWall({Vec2(-10, half_width), Vec2(10, half_width)}).ok());
  EXPECT_TRUE(w.addWall({Vec2(-10, -half_width), Vec2(10, -half_width)}).ok());
  return w;
}

TEST(Orca, SymmetricHeadOnInANarrowCorridorStallsWithoutCollision) {
  // 1.8 m wide corridor, discs of 1 m: they cannot pass. ORCA keeps them
  // apart and off the walls, and neither gets through (a deadlock).
  const core::WallMap walls = corridor(0.9);
  std::vector<OrcaAgent> agents = {{Vec2(-6, 0), Vec2(0, 0), Vec2(0, 0), 0.5, 2.5, true},
                                   {Vec2(6, 0), Vec2(0, 0), Vec2(0, 0), 0.5, 2.5, true}};
  const std::vector<Vec2> goals = {Vec2(8, 0), Vec2(-8, 0)};
  const OrcaRun run = simulate(agents, goals, &walls, 20.0);
  EXPECT_GT(run.min_gap, -0.01);
  EXPECT_GT(run.min_wall, -0.01);
  EXPECT_LT(agents[0].pos.x(), agents[1].pos.x()) << "nobody passed";
  EXPECT_LT(agents[0].vel.norm() + agents[1].vel.norm(), 0.1) << "stalled";
}

TEST(Orca, HeadOnInATwoMetreCorridor) {
  // The stress test's corridor: exactly two disc diameters wide. Record what
  // ORCA does with and without a 5 cm safety margin; both must stay safe.
  const core::WallMap walls = corridor(1.0);
  for (const double margin : {0.0, 0.05}) {
    std::vector<OrcaAgent> agents = {{Vec2(-6, 0), Vec2(0, 0), Vec2(0, 0), 0.5, 2.5, true},
                                     {Vec2(6, 0), Vec2(0, 0), Vec2(0, 0), 0.5, 2.5, true}};
    const std::vector<Vec2> goals = {Vec2(8, 0), Vec2(-8, 0)};
    OrcaParams p;
    p.radius_margin = margin;
    const OrcaRun run = simulate(agents, goals, &walls, 20.0, p);
    EXPECT_GT(run.min_gap, -0.01) << margin;
    EXPECT_GT(run.min_wall, -0.01) << margin;
    const bool passed = agents[0].pos.x() > agents[1].pos.x();
    RecordProperty(margin == 0.0 ? "passed_margin_0" : "passed_margin_5cm", passed ? 1 : 0);
    std::printf("2 m corridor, margin %.2f m: %s (A %.3f,%.3f  B %.3f,%.3f)\n", margin,
                passed ? "passed" : "stalled", agents[0].pos.x(), agents[0].pos.y(),
                agents[1].pos.x(), agents[1].pos.y());
    if (margin > 0.0) {
      EXPECT_FALSE(passed) << "with a margin there is no room to pass";
    }
  }
}

}  // namespace
}  // namespace pecman::sim::corridor
