// WorldSim physics: wall refusal, contacts, pedestrians, goals; and the
// scan -> grid path with pedestrians in view.
#include <gtest/gtest.h>

#include <cmath>

#include "tools/world/lidar.hpp"
#include "tools/world/world_sim.hpp"

namespace pecman::world {
namespace {

using core::Vec2;

core::WallMap room(bool inner_wall) {
  core::WallMap m(core::Box{Vec2(0, 0), Vec2(20, 10)});
  const Vec2 c[4] = {Vec2(0, 0), Vec2(20, 0), Vec2(20, 10), Vec2(0, 10)};
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(m.addWall(core::Segment{c[i], c[(i + 1) % 4]}).ok());
  if (inner_wall) {
    EXPECT_TRUE(m.addWall(core::Segment{Vec2(5, 2), Vec2(5, 8)}).ok());
  }
  return m;
}

struct Fixture {
  std::vector<RobotParams> robots;
  std::vector<core::Pose2> starts;
  std::vector<std::optional<Vec2>> goals;
  PedestrianParams peds;
  bool inner_wall = true;
  void add(const std::string& name, core::Pose2 start, std::optional<Vec2> goal = std::nullopt) {
    RobotParams r;
    r.name = name;
    robots.push_back(r);
    starts.push_back(start);
    goals.push_back(goal);
  }
  WorldSim make() const { return WorldSim(room(inner_wall), robots, starts, goals, peds, 0.5); }
};

TEST(WorldSim, ARobotNeverMovesThroughAWall) {
  Fixture f;
  f.peds.count = 0;
  f.add("robot1", core::Pose2{3.0, 5.0, 0.0});
  WorldSim w = f.make();
  for (int k = 0; k < 300; ++k) {  // 1 m/s towards the wall at x = 5 for 3 s
    w.moveRobot(0, 0.01, 0.0);
    w.finishStep(0.01);
    ASSERT_GE(w.walls().nearestWallDistance(w.robots()[0].pose.position()), 0.5) << k;
  }
  const RobotBody& r = w.robots()[0];
  EXPECT_NEAR(r.pose.x, 4.5, 0.011);
  EXPECT_EQ(r.stats.wall_collisions, 1);  // one contact onset...
  EXPECT_GT(r.stats.wall_blocked_steps, 140);  // ...held for ~1.5 s
  EXPECT_NEAR(r.stats.distance, 1.5, 0.011);
  EXPECT_TRUE(r.blocked);
  EXPECT_DOUBLE_EQ(r.twist.v, 0.0);
  std::vector<Contact> c;
  w.drainContacts(c);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, Contact::Kind::kWall);
  EXPECT_NEAR(c[0].at.x(), 4.5, 0.011);
  // Turning in place is still possible, and so is backing away.
  w.moveRobot(0, 0.0, 0.5);
  w.finishStep(0.01);
  EXPECT_DOUBLE_EQ(w.robots()[0].pose.yaw, 0.5);
  EXPECT_FALSE(w.robots()[0].blocked);
  const double x0 = w.robots()[0].pose.x;
  w.moveRobot(0, -0.2, 0.0);
  w.finishStep(0.01);
  EXPECT_LT(w.robots()[0].pose.x, x0 - 0.1);
  EXPECT_DOUBLE_EQ(w.robots()[0].twist.v, -20.0);
}

TEST(WorldSim, ATunnellingStepIsRefusedToo) {
  Fixture f;
  f.peds.count = 0;
  f.add("robot1", core::Pose2{3.0, 5.0, 0.0});
  WorldSim w = f.make();
  w.moveRobot(0, 5.0, 0.0);  // would end at x = 8, beyond the wall
  w.finishStep(0.01);
  EXPECT_EQ(w.robots()[0].pose.x, 3.0);
  EXPECT_EQ(w.robots()[0].stats.wall_collisions, 1);
}

// Two robots 4 m apart on y = 5, facing each other; no pedestrians.
WorldSim headOn() {
  Fixture f;
  f.peds.count = 0;
  f.add("robot1", core::Pose2{8.0, 5.0, 0.0});
  f.add("robot2", core::Pose2{12.0, 5.0, M_PI});
  return f.make();
}

TEST(WorldSim, RobotContactsAreCountedNotBlocked) {
  WorldSim w = headOn();
  for (int k = 0; k < 400; ++k) {  // drive through each other
    w.moveRobot(0, 0.01, 0.0);
    w.moveRobot(1, 0.01, 0.0);
    w.finishStep(0.01);
  }
  for (const RobotBody& r : w.robots()) {
    EXPECT_EQ(r.stats.robot_contacts, 1);
    EXPECT_GT(r.stats.robot_contact_steps, 90);  // overlapping for 2 m of closing at 2 m/s
    EXPECT_LT(r.stats.robot_contact_steps, 110);
  }
  EXPECT_GT(w.robots()[0].pose.x, 11.9);
  std::vector<Contact> c;
  w.drainContacts(c);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, Contact::Kind::kRobot);
  EXPECT_EQ(c[0].other, 1);
}

TEST(WorldSim, MinimumGapsAreTheClosestApproach) {
  WorldSim w = headOn();
  w.finishStep(0.01);
  const double r2 = w.robots()[0].radius + w.robots()[1].radius;
  EXPECT_NEAR(w.robots()[0].stats.min_robot_gap, 4.0 - r2, 1e-9);
  for (int k = 0; k < 100; ++k) {  // robot1 closes 1 m, then both back off
    w.moveRobot(0, 0.01, 0.0);
    w.finishStep(0.01);
  }
  for (int k = 0; k < 50; ++k) {
    w.moveRobot(1, -0.01, 0.0);
    w.finishStep(0.01);
  }
  const double closest = 3.0 - r2;
  for (const RobotBody& r : w.robots()) {
    EXPECT_NEAR(r.stats.min_robot_gap, closest, 1e-6) << r.name;
    EXPECT_EQ(r.stats.robot_contacts, 0) << r.name;
    EXPECT_TRUE(std::isinf(r.stats.min_pedestrian_gap)) << "no pedestrians: nothing measured";
  }
}

TEST(WorldSim, PedestriansWalkClearOfWallsDeterministically) {
  Fixture f;
  f.peds.count = 30;
  f.peds.seed = 11;
  f.add("robot1", core::Pose2{2.0, 2.0, 0.0});
  WorldSim a = f.make(), b = f.make();
  ASSERT_EQ(a.pedestrians().size(), 30u);
  double moved = 0.0;
  const std::vector<sim::Pedestrian> start = a.pedestrians();
  for (int k = 0; k < 2000; ++k) {
    a.finishStep(0.01);
    b.finishStep(0.01);
    for (const auto& p : a.pedestrians()) ASSERT_GE(a.walls().nearestWallDistance(p.pos), 0.3 - 1e-9);
  }
  for (std::size_t k = 0; k < 30; ++k) {
    EXPECT_EQ(a.pedestrians()[k].pos, b.pedestrians()[k].pos);
    moved += core::dist(start[k].pos, a.pedestrians()[k].pos);
  }
  EXPECT_GT(moved / 30, 1.0);
  for (const auto& p : start) EXPECT_GT(core::dist(p.pos, Vec2(2.0, 2.0)), 3.0);
}

// On a map, pedestrians spawn and walk only where BuiltWorld::walkable says
// (its known-free cells); here the half x > 6 (a convex region, so each leg
// stays in it too).
TEST(WorldSim, PedestriansStayWhereTheMapIsWalkable) {
  Fixture f;
  f.peds.count = 20;
  f.peds.seed = 5;
  f.add("robot1", core::Pose2{2.0, 2.0, 0.0});
  WorldSim w(room(true), f.robots, f.starts, f.goals, f.peds, 0.5, [](Vec2 p) { return p.x() > 6.0; });
  ASSERT_EQ(w.pedestrians().size(), 20u);
  for (int k = 0; k < 2000; ++k) {
    for (const auto& p : w.pedestrians()) ASSERT_GT(p.pos.x(), 6.0) << "step " << k;
    w.finishStep(0.01);
  }
}

TEST(WorldSim, PedestrianContactIsCountedOnce) {
  Fixture f;
  f.peds.count = 1;
  f.peds.speed_min = f.peds.speed_max = 0.0;  // a pedestrian standing still
  f.inner_wall = false;
  f.add("robot1", core::Pose2{2.0, 5.0, 0.0}, Vec2(3.0, 5.0));
  WorldSim w = f.make();
  const Vec2 ped = w.pedestrians()[0].pos;
  for (int k = 0; k < 3000 && w.robots()[0].stats.pedestrian_contacts == 0; ++k) {
    const core::Pose2& p = w.robots()[0].pose;
    const double heading = std::atan2(ped.y() - p.y, ped.x() - p.x);
    w.moveRobot(0, 0.0, core::Pose2::normalizeAngle(heading - p.yaw));
    w.moveRobot(0, 0.01, 0.0);
    w.finishStep(0.01);
  }
  const RobotStats& s = w.robots()[0].stats;
  EXPECT_EQ(s.pedestrian_contacts, 1);
  EXPECT_EQ(s.pedestrian_contacts_driving, 1) << "the robot drove into it";
  EXPECT_LT(core::dist(w.robots()[0].pose.position(), ped), 0.8);
  EXPECT_EQ(s.pedestrian_contact_steps, 1);
  std::vector<Contact> c;
  w.drainContacts(c);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, Contact::Kind::kPedestrian);
  EXPECT_EQ(c[0].other, 0);
}

// A pedestrian that walks into a standing robot is a contact, not one the
// robot drove into (pedestrians do not avoid robots in pecman-world).
TEST(WorldSim, APedestrianWalkingIntoAStandingRobotIsNotADrivingContact) {
  Fixture f;
  f.peds.count = 1;
  f.peds.speed_min = f.peds.speed_max = 1.0;
  f.inner_wall = false;
  f.add("robot1", core::Pose2{2.0, 5.0, 0.0}, Vec2(3.0, 5.0));
  WorldSim w = f.make();
  int contacts = 0;
  for (int k = 0; k < 200000 && contacts < 3; ++k) {
    w.moveRobot(0, 0.0, 0.0);  // stands
    w.finishStep(0.01);
    contacts = w.robots()[0].stats.pedestrian_contacts;
  }
  ASSERT_GT(contacts, 0) << "the pedestrian never came by";
  EXPECT_EQ(w.robots()[0].stats.pedestrian_contacts_driving, 0);
}

TEST(WorldSim, GoalReachedIsRecordedWithItsTime) {
  Fixture f;
  f.peds.count = 0;
  f.add("robot1", core::Pose2{8.0, 5.0, 0.0}, Vec2(10.0, 5.0));
  WorldSim w = f.make();
  for (int k = 0; k < 200; ++k) {
    w.moveRobot(0, 0.01, 0.0);
    w.finishStep(0.01);
  }
  const RobotStats& s = w.robots()[0].stats;
  EXPECT_TRUE(s.reached);
  EXPECT_NEAR(s.reached_t, 1.5, 0.011);  // within 0.5 m after 1.5 m
  EXPECT_NEAR(s.min_goal_distance, 0.0, 1e-9);
}

// A scan with pedestrians in view: they occlude but never become walls in
// the robot's grid.
TEST(WorldSim, PedestriansInTheScanDoNotBecomeOccupiedCells) {
  Fixture f;
  f.peds.count = 30;
  f.add("robot1", core::Pose2{10.0, 5.0, 0.0});
  f.add("robot2", core::Pose2{14.0, 5.0, 0.0});
  WorldSim w = f.make();
  const core::Pose2 t_i{1.0, -2.0, 0.4};
  OccupancyBuilder g(OccupancyBuilder::frameBounds(w.walls().bounds(), t_i, 1.0), 0.05);
  LidarParams lp;
  lp.noise_sigma = 0.0;
  ScanBuffer scan;
  std::vector<core::Circle> bodies;
  int body_rays = 0;
  for (int k = 0; k < 300; ++k) {
    w.finishStep(0.01);
    if (k % 10) continue;
    w.bodiesAround(0, lp.range_max, bodies);
    for (const auto& b : bodies) ASSERT_GT(core::dist(b.c, w.robots()[0].pose.position()), 0.0);  // not itself
    castScan(w.walls(), w.robots()[0].pose, bodies, lp, nullptr, scan);
    for (RayEnd e : scan.ends) body_rays += e == RayEnd::kBody;
    insertScan(g, scan, t_i.inverse().compose(w.robots()[0].pose));
  }
  EXPECT_GT(body_rays, 30);  // robot2 alone blocks ~14 rays per scan
  const auto& grid = g.grid();
  std::size_t occupied = 0;
  for (std::uint32_t y = 0; y < grid.height; ++y) {
    for (std::uint32_t x = 0; x < grid.width; ++x) {
      if (grid.at(x, y) != 100) continue;
      ++occupied;
      const Vec2 c(grid.origin.x + (x + 0.5) * grid.resolution, grid.origin.y + (y + 0.5) * grid.resolution);
      ASSERT_LE(w.walls().nearestWallDistance(t_i.apply(c)), 0.036) << "occupied cell away from walls";
    }
  }
  EXPECT_GT(occupied, 100u);
}

}  // namespace
}  // namespace pecman::world
