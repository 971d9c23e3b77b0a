// The per-robot planning cycle, goals, liveness and the obstacle set
// (lost-robot handling, King).
#include <gtest/gtest.h>

#include "central/fleet/fleet_state.hpp"
#include "central/fleet/robot_planner.hpp"

namespace pecman::fleet {
namespace {

FleetConfig smallConfig(MapMode mode) {
  FleetConfig c;
  c.source = "test";
  c.mode = mode;
  c.bounds = core::Box{core::Vec2(0, 0), core::Vec2(20, 20)};
  c.planner.iterations = 1500;
  c.robots.resize(2);
  c.robots[0].name = "robot1";
  c.robots[1].name = "robot2";
  c.timeouts.pose_lost_s = 1.0;
  c.timeouts.lost_obstacle_s = 10.0;
  return c;
}

const core::Segment kWall{core::Vec2(10, 2), core::Vec2(10, 18)};  // a wall with gaps at both ends

bool pathClearOf(const std::vector<core::Vec2>& path, const core::Segment& wall, double r) {
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    if (core::segmentsCloserThan(core::Segment{path[i], path[i + 1]}, wall, r - 1e-6)) return false;
  }
  return true;
}

TEST(Liveness, FromPoseAge) {
  EXPECT_EQ(livenessAt(std::nullopt, 5.0, 1.0), Liveness::kNoPose);
  EXPECT_EQ(livenessAt(4.5, 5.0, 1.0), Liveness::kAlive);
  EXPECT_EQ(livenessAt(3.9, 5.0, 1.0), Liveness::kLost);
  EXPECT_EQ(livenessAt(3.9, 4.0, 1.0), Liveness::kAlive);  // poses again: resumed
}

TEST(RobotPlanner, PlansToTheGoalAndAroundANewWall) {
  const FleetConfig c = smallConfig(MapMode::kShared);
  DeltaLog log;
  RobotPlanner rp(c, 0, log, 7);
  ASSERT_TRUE(rp.setGoal(core::Vec2(17, 10)).ok());
  CycleInput in;
  in.robot = core::Vec2(3, 10);
  CycleReport rep = rp.cycle(in);
  ASSERT_TRUE(rep.planned);
  ASSERT_TRUE(rep.has_path);
  EXPECT_TRUE(rep.path_changed);
  EXPECT_EQ(rp.path().front(), *in.robot);
  EXPECT_LT(core::dist(rp.path().back(), core::Vec2(17, 10)), 1e-9);
  EXPECT_FALSE(pathClearOf(rp.path(), kWall, c.planner.clearance)) << "test premise: the straight path crosses";
  (void)log.append(1, {kWall});  // robot2 found the wall (shared mode)
  rep = rp.cycle(in);
  EXPECT_EQ(rep.deltas, 1u);
  EXPECT_EQ(rep.walls, 1u);
  ASSERT_TRUE(rep.has_path);
  EXPECT_TRUE(pathClearOf(rp.path(), kWall, c.planner.clearance));
  EXPECT_EQ(rp.knownWalls().size(), 1u);
  rep = rp.cycle(in);
  EXPECT_EQ(rep.deltas, 0u);
}

TEST(RobotPlanner, IndependentModeIgnoresOtherRobotsWalls) {
  const FleetConfig c = smallConfig(MapMode::kIndependent);
  DeltaLog log;
  RobotPlanner rp(c, 0, log, 7);
  (void)log.append(1, {kWall});
  (void)log.append(0, {core::Segment{core::Vec2(1, 1), core::Vec2(2, 1)}});
  CycleInput in;
  const CycleReport rep = rp.cycle(in);  // no goal, no pose: walls only
  EXPECT_EQ(rep.deltas, 1u);
  EXPECT_FALSE(rep.planned);
  EXPECT_EQ(rp.knownWalls().size(), 1u);
  EXPECT_EQ(rp.deltasRead(), 2u);
}

TEST(RobotPlanner, AnEvictedPlannerCatchesUpFromTheSnapshotWithoutDuplicates) {
  const FleetConfig c = smallConfig(MapMode::kShared);
  DeltaLog log(2 * DeltaLog::kBlockSize);
  RobotPlanner rp(c, 0, log, 7);
  (void)log.append(1, {kWall});
  CycleInput in;
  EXPECT_EQ(rp.cycle(in).walls, 1u);
  // The planner stalls while 3 blocks of deltas arrive (kWall again, as a
  // second robot would report it in independent mode, and one new wall).
  const core::Segment other{core::Vec2(2, 5), core::Vec2(6, 5)};
  for (std::uint64_t k = 1; k <= 3 * DeltaLog::kBlockSize; ++k) (void)log.append(1, {k == 100 ? other : kWall});
  ASSERT_EQ(log.stats().evictions, 1u);
  const CycleReport rep = rp.cycle(in);
  EXPECT_TRUE(rep.resynced);
  EXPECT_EQ(rep.walls, 1u);  // only `other` is new to it
  EXPECT_EQ(rp.knownWalls().size(), 2u);
  EXPECT_FALSE(rp.cycle(in).resynced);
}

TEST(RobotPlanner, GoalInsideAWallIsRejectedAndTheOldGoalStays) {
  const FleetConfig c = smallConfig(MapMode::kShared);
  DeltaLog log;
  (void)log.append(0, {kWall});
  RobotPlanner rp(c, 0, log, 7);
  auto bad = rp.setGoal(core::Vec2(10.1, 10));  // walls arrived before: checked against them
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("robot1"), std::string::npos);
  EXPECT_NE(bad.error().message.find("inside a wall"), std::string::npos) << bad.error().message;
  EXPECT_FALSE(rp.goal().has_value());
  ASSERT_TRUE(rp.setGoal(core::Vec2(15, 15)).ok());
  EXPECT_FALSE(rp.setGoal(core::Vec2(30, 5)).ok());  // outside the bounds
  EXPECT_FALSE(rp.setGoal(core::Vec2(std::nan(""), 5)).ok());
  ASSERT_TRUE(rp.goal().has_value());
  EXPECT_EQ(*rp.goal(), core::Vec2(15, 15));
  CycleInput in;
  in.robot = core::Vec2(3, 3);
  EXPECT_TRUE(rp.cycle(in).has_path);
}

TEST(RobotPlanner, ANewGoalRebuildsTheTree) {
  const FleetConfig c = smallConfig(MapMode::kShared);
  DeltaLog log;
  RobotPlanner rp(c, 0, log, 7);
  ASSERT_TRUE(rp.setGoal(core::Vec2(17, 10)).ok());
  const planner::Planner* first = rp.planner();
  ASSERT_TRUE(rp.setGoal(core::Vec2(3, 17)).ok());
  EXPECT_NE(rp.planner(), first);
  EXPECT_EQ(rp.planner()->goal(), core::Vec2(3, 17));
  CycleInput in;
  in.robot = core::Vec2(3, 3);
  rp.cycle(in);
  ASSERT_FALSE(rp.path().empty());
  EXPECT_LT(core::dist(rp.path().back(), core::Vec2(3, 17)), 1e-9);
}

TEST(RobotPlanner, TreeEdgesAreSubsampled) {
  const FleetConfig c = smallConfig(MapMode::kShared);
  DeltaLog log;
  RobotPlanner rp(c, 0, log, 7);
  std::vector<core::Segment> edges;
  rp.treeEdges(100, edges);
  EXPECT_TRUE(edges.empty());  // no goal, no tree
  ASSERT_TRUE(rp.setGoal(core::Vec2(17, 10)).ok());
  rp.treeEdges(100, edges);
  EXPECT_GT(edges.size(), 50u);
  EXPECT_LE(edges.size(), 100u);
}

TEST(Obstacles, OtherRobotsAreObstaclesWithTheirVelocity) {
  const FleetConfig c = smallConfig(MapMode::kShared);
  std::vector<PeerView> peers(3);
  peers[1] = PeerView{true, true, 0.0, core::Vec2(5, 5), core::Vec2(1, 0)};
  peers[2] = PeerView{};  // never seen: nothing
  std::vector<planner::Obstacle> out;
  buildObstacles(0, false, peers, {}, c, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].pos, core::Vec2(5, 5));
  EXPECT_EQ(out[0].vel, core::Vec2(1, 0));
  EXPECT_DOUBLE_EQ(out[0].radius, c.robot_radius);
  buildObstacles(1, false, peers, {}, c, out);  // a robot is not its own obstacle
  EXPECT_TRUE(out.empty());
}

TEST(Obstacles, ALostRobotStandsStillForAWhileThenIsDropped) {
  const FleetConfig c = smallConfig(MapMode::kShared);
  std::vector<PeerView> peers(2);
  peers[1] = PeerView{true, false, 3.0, core::Vec2(5, 5), core::Vec2(1, 0)};
  std::vector<planner::Obstacle> out;
  buildObstacles(0, false, peers, {}, c, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].vel, core::Vec2(0, 0));  // not extrapolated
  peers[1].lost_for = c.timeouts.lost_obstacle_s + 0.1;
  buildObstacles(0, false, peers, {}, c, out);
  EXPECT_TRUE(out.empty());
}

TEST(Obstacles, TheKingIgnoresRobotsButNotPedestrians) {
  const FleetConfig c = smallConfig(MapMode::kShared);
  std::vector<PeerView> peers(2);
  peers[1] = PeerView{true, true, 0.0, core::Vec2(5, 5), core::Vec2(0, 0)};
  const std::vector<core::TrackedObstacle> tracked = {
      {1, core::Vec2(12, 12), core::Vec2(0.5, 0), 0.3},  // a pedestrian
      {2, core::Vec2(5.2, 5.1), core::Vec2(0, 0), 0.4},  // robot2 seen by the LiDAR
  };
  std::vector<planner::Obstacle> out;
  buildObstacles(0, true, peers, tracked, c, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].pos, core::Vec2(12, 12));
  buildObstacles(0, false, peers, tracked, c, out);
  ASSERT_EQ(out.size(), 2u);  // robot2 from its pose + the pedestrian; the track on robot2 is dropped
}

TEST(FleetState, VelocityIsEstimatedFromPoses) {
  FleetState s(1);
  s.setPose(0, core::Pose2{0, 0, 0}, 1.0);
  s.setPose(0, core::Pose2{0.1, 0, 0}, 1.1);
  s.setPose(0, core::Pose2{0.2, 0, 0}, 1.2);
  const RobotSnapshot snap = s.poseSnapshot(0);
  EXPECT_GT(snap.vel.x(), 0.5);
  EXPECT_LT(snap.vel.x(), 1.01);
  ASSERT_TRUE(snap.pose_time.has_value());
  EXPECT_DOUBLE_EQ(*snap.pose_time, 1.2);
  s.requestGoal(0, core::Vec2(1, 2));
  s.requestGoal(0, core::Vec2(3, 4));
  EXPECT_EQ(s.snapshot(0).goal_version, 2u);
  EXPECT_EQ(*s.snapshot(0).goal, core::Vec2(3, 4));
}

}  // namespace
}  // namespace pecman::fleet
