#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "test_maps.hpp"

namespace pecman::planner {
namespace {

using testing::buildingMap;
using testing::emptyMap;
using testing::expectPathOk;
using testing::expectTreeOk;

constexpr double kClearance = 0.5;  // Params default

std::unique_ptr<Planner> hall(core::Rng& rng, int iterations = 6000) {
  Params p;
  p.iterations = iterations;
  return std::make_unique<Planner>(p, emptyMap(40, 40), Vec2(35, 20), rng);
}

std::size_t mainCount(const Planner& p) {
  std::size_t n = 0;
  for (NodeId i = 0; i < static_cast<NodeId>(p.tree().slotCount()); ++i) {
    n += p.tree().alive(i) && p.tree().inMain(i);
  }
  return n;
}

TEST(Morph, ObstacleOnThePathIsAvoided) {
  core::Rng rng(1);
  auto p = hall(rng);
  const Vec2 robot(5, 20);
  p->onObstacles({}, robot, 2.5);
  const double free_cost = p->currentPath().cost;
  const Obstacle person{Vec2(7.5, 20), Vec2(0, 0), 0.3};
  const MorphReport rep = p->onObstacles({&person, 1}, robot, 2.5);
  EXPECT_EQ(rep.cpr, 1);
  EXPECT_TRUE(rep.replanned);
  EXPECT_GT(rep.nodes_pruned + rep.edges_cut, 0);
  EXPECT_FALSE(rep.stopped);
  expectPathOk(*p, robot, "avoid", {core::Circle{person.pos, person.radius + kClearance - 1e-9}});
  EXPECT_GT(p->currentPath().cost, free_cost);
  expectTreeOk(*p, true, "after prune");
}

TEST(Morph, ObstacleOutsideTheLrzCausesNoReplanning) {
  core::Rng rng(1);
  auto p = hall(rng);
  const Obstacle far{Vec2(30, 5), Vec2(1, 0), 0.3};
  const MorphReport rep = p->onObstacles({&far, 1}, Vec2(5, 20), 2.5);
  EXPECT_EQ(rep.cpr, 0);
  EXPECT_FALSE(rep.replanned);
  EXPECT_EQ(rep.nodes_pruned, 0);
}

TEST(Morph, ValidPathInsideTheLrzIsKept) {
  core::Rng rng(1);
  auto p = hall(rng);
  // Close to the robot (so in the CPR) but 3 m beside the straight path.
  const Obstacle beside{Vec2(6, 22.2), Vec2(0, 0), 0.3};
  const MorphReport rep = p->onObstacles({&beside, 1}, Vec2(5, 20), 2.5);
  EXPECT_EQ(rep.cpr, 1);
  EXPECT_FALSE(rep.replanned);
}

TEST(Morph, PrunedNodesAreRestoredWhenTheObstacleLeaves) {
  core::Rng rng(3);
  auto p = hall(rng);
  const Vec2 robot(5, 20);
  p->onObstacles({}, robot, 2.5);
  const double free_cost = p->currentPath().cost;
  const std::size_t before = mainCount(*p);
  // Stand on the path's third node (inside the LRZ).
  ASSERT_GE(p->currentPath().points.size(), 4u);
  Vec2 at = p->currentPath().points[2];
  if (core::dist(at, robot) > 1.8) at = robot + (at - robot).normalized() * 1.8;
  const Obstacle person{at, Vec2(0, 0), 1.0};  // big enough that every route near it is cut
  const MorphReport hit = p->onObstacles({&person, 1}, robot, 2.5);
  ASSERT_TRUE(hit.replanned);
  ASSERT_GT(hit.nodes_pruned, 0);
  EXPECT_LT(mainCount(*p), before);
  const MorphReport gone = p->onObstacles({}, robot, 2.5);
  EXPECT_GT(gone.restored, 0);
  EXPECT_EQ(mainCount(*p), before) << "nothing is permanently lost to a pedestrian";
  // Restored nodes push their costs back into the tree: the path is as good
  // as before the pedestrian came.
  EXPECT_LE(p->currentPath().cost, free_cost + 1e-6);
  expectTreeOk(*p, true, "restored");
}

TEST(Morph, SurroundedRobotStopsThenRecovers) {
  core::Rng rng(4);
  auto p = hall(rng);
  const Vec2 robot(20, 20);
  std::vector<Obstacle> ring;
  for (int i = 0; i < 12; ++i) {
    const double a = i * M_PI / 6;
    ring.push_back(Obstacle{robot + 1.2 * Vec2(std::cos(a), std::sin(a)), Vec2(0, 0), 0.3});
  }
  const MorphReport boxed = p->onObstacles(ring, robot, 2.5);
  EXPECT_TRUE(boxed.stopped);
  EXPECT_FALSE(p->currentPath().ok());
  expectTreeOk(*p, true, "boxed");
  const MorphReport free = p->onObstacles({}, robot, 2.5);
  EXPECT_FALSE(free.stopped);
  expectPathOk(*p, robot, "recovered");
}

// The robot stands in a corridor beside the wall of the goal's room, the
// door far off. Beyond the wall the tree is dense and every node there is
// cheaper (distance + cost-to-go) than any node on the robot's side, but none
// can be attached to. Extraction used to examine only the 64 cheapest
// candidates per radius, so it found no attach node and the robot stopped
// for good (pecman-sim building seed 129, lazy-eager shared).
TEST(Morph, RobotBesideAWallAttachesPastCheaperNodesBehindIt) {
  core::WallMap map = emptyMap(20, 20);
  ASSERT_TRUE(map.addWall(core::Segment{Vec2(0, 10), Vec2(14, 10)}).ok());
  ASSERT_TRUE(map.addWall(core::Segment{Vec2(16, 10), Vec2(20, 10)}).ok());
  core::Rng rng(5);
  Params params;
  params.iterations = 20000;
  Planner p(params, map, Vec2(3, 18), rng);
  const Vec2 robot(3, 9.2);
  // The situation the test is about: more than 64 unattachable nodes are
  // cheaper than the best attachable one within every search radius.
  for (double r = params.attachRadius(); r <= 4.0 * params.attachRadius(); r *= 2.0) {
    double best_free = kInf;
    std::vector<double> blocked;
    p.tree().forNear(robot, r, [&](NodeId n, double d2) {
      if (!p.tree().inMain(n)) return;
      const double key = std::sqrt(d2) + p.tree().cost(n);
      if (map.segmentClear(robot, p.tree().pos(n), params.clearance)) {
        best_free = std::min(best_free, key);
      } else {
        blocked.push_back(key);
      }
    });
    ASSERT_LT(best_free, kInf) << "radius " << r;
    const auto cheaper =
        std::count_if(blocked.begin(), blocked.end(), [&](double k) { return k < best_free; });
    EXPECT_GT(cheaper, 64) << "radius " << r;
  }
  const MorphReport rep = p.onObstacles({}, robot, 2.5);
  EXPECT_FALSE(rep.stopped);
  ASSERT_TRUE(p.currentPath().ok());
  expectPathOk(p, robot, "beside the wall");
  expectTreeOk(p, true, "beside the wall");
}

// Pedestrians wander through the building while the robot follows its path:
// after every step the tree is consistent and the path inside the LRZ keeps
// clear of every obstacle body (except one the robot is already escaping).
TEST(Morph, RandomPedestriansStress) {
  const core::WallMap map = buildingMap();
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    core::Rng rng(seed);
    core::Rng world(seed * 77);
    Params params;
    params.iterations = 5000;
    Planner p(params, map, Vec2(30, 30), rng);
    Vec2 robot(2, 2);
    std::vector<Obstacle> people;
    for (int i = 0; i < 10; ++i) {
      Vec2 pos;
      do {
        pos = Vec2(world.uniform(1, 31), world.uniform(1, 31));
      } while (!map.pointClear(pos, 0.4));
      const double a = world.uniform(0, 2 * M_PI), v = world.uniform(0.5, 2.0);
      people.push_back(Obstacle{pos, v * Vec2(std::cos(a), std::sin(a)), 0.3});
    }
    const double speed = 2.5, dt = 0.05;
    for (int step = 0; step < 200; ++step) {
      for (Obstacle& o : people) {
        const Vec2 next = o.pos + o.vel * dt;
        if (map.segmentClear(o.pos, next, 0.35)) o.pos = next; else o.vel = -o.vel;
      }
      const MorphReport rep = p.onObstacles(people, robot, speed);
      const std::string where = "seed " + std::to_string(seed) + " step " + std::to_string(step);
      expectTreeOk(p, true, where);
      if (rep.stopped) continue;
      const auto& pts = p.currentPath().points;
      expectPathOk(p, robot, where);
      const double lrz = params.t_rh * speed;
      for (const Obstacle& o : people) {
        const double body = o.radius + kClearance;
        const core::Segment capsule{o.pos, o.pos + params.t_oh * o.vel};
        if (core::pointSegmentDistance(robot, capsule) < body) continue;  // escaping
        // Lazy validity covers the part of the path inside the LRZ.
        for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
          const core::Segment s{pts[i], pts[i + 1]};
          for (double t = 0.0; t <= 1.0; t += 0.01) {
            const Vec2 q = s.at(t);
            if (core::dist(q, robot) > lrz) continue;
            ASSERT_GE(core::dist(q, o.pos), body - 1e-9) << where << " segment " << i;
          }
        }
      }
      // Follow the path.
      double left = speed * dt;
      Vec2 pos = robot;
      for (std::size_t i = 1; i < pts.size() && left > 0; ++i) {
        const double d = core::dist(pos, pts[i]);
        if (d <= left) {
          left -= d;
          pos = pts[i];
        } else {
          pos += (pts[i] - pos) * (left / d);
          left = 0;
        }
      }
      robot = pos;
      if (core::dist(robot, Vec2(30, 30)) < 0.3) break;
    }
  }
}

}  // namespace
}  // namespace pecman::planner
