// The follower's clearance guard (onboard/core/clearance_guard.hpp): pure
// pursuit cuts the inside of a corner; with the live scan the body keeps
// clear of the door post, and without a fresh scan nothing changes.
#include "onboard/core/clearance_guard.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "onboard/core/path_follower.hpp"
#include "shared/core/wall_map.hpp"

namespace pecman::onboard {
namespace {

using core::Pose2;
using core::Vec2;

constexpr double kRadius = 0.5;

// A corridor turning left around a door post at (0, 0): walls along y = 0
// (x <= 0) and x = 0 (y >= 0); the path keeps kPathClearance from both
// (2 cm more than the body radius: pure pursuit alone cuts the corner by more), turning at (kPathClearance, -kPathClearance).
constexpr double kPathClearance = 0.52;
core::WallMap postWalls() {
  core::WallMap w(core::Box{Vec2(-6.0, -3.0), Vec2(4.0, 6.0)}, 0.5);
  EXPECT_TRUE(w.addWall(core::Segment{Vec2(-5.0, 0.0), Vec2(0.0, 0.0)}).ok());
  EXPECT_TRUE(w.addWall(core::Segment{Vec2(0.0, 0.0), Vec2(0.0, 5.0)}).ok());
  return w;
}

std::vector<Vec2> cornerPath() {
  std::vector<Vec2> path;
  const double c = kPathClearance;
  for (int i = 0; i <= 30; ++i) path.emplace_back(-3.0 + (3.0 + c) * i / 30.0, -c);
  for (int i = 1; i <= 40; ++i) path.emplace_back(c, -c + 0.1 * i);
  return path;
}

core::LaserScan scanFrom(const core::WallMap& walls, const Pose2& sensor) {
  core::LaserScan s;
  s.angle_min = -M_PI;
  s.angle_increment = 2.0 * M_PI / 360.0;
  s.range_min = 0.05;
  s.range_max = 10.0;
  for (int i = 0; i < 360; ++i) {
    const double a = sensor.yaw + s.angle_min + i * s.angle_increment;
    const auto hit = walls.rayCast(sensor.position(), Vec2(std::cos(a), std::sin(a)), s.range_max);
    s.ranges.push_back(hit ? static_cast<float>(hit->range) : std::numeric_limits<float>::infinity());
  }
  return s;
}

// A follower at 1 m/s (with or without the guard) driven closed-loop: 50 Hz
// control, 10 Hz scans of `walls`, unicycle integration of the raw command.
struct Rig {
  explicit Rig(bool guarded) : f(params()), guard(guardParams()) {
    if (guarded) f.setGuard(&guard);
  }
  static FollowerParams params() {
    FollowerParams fp;
    fp.desired_speed = 1.0;
    return fp;
  }
  static ClearanceParams guardParams() {
    ClearanceParams cp;
    cp.enabled = true;
    cp.body_radius = kRadius;
    return cp;
  }
  FollowOutput tick(int k, const core::WallMap& walls, Pose2& pose, double v, const core::CoordCommand& cmd) {
    const double dt = 0.02, t = k * dt;
    if (k % 5 == 0) guard.setScan(t, scanFrom(walls, pose), pose);
    guard.prepare(t, pose.position(), 2.0);
    const FollowOutput out = f.step(pose, v, cmd);
    pose.x += out.cmd.v * std::cos(pose.yaw) * dt;
    pose.y += out.cmd.v * std::sin(pose.yaw) * dt;
    pose.yaw = Pose2::normalizeAngle(pose.yaw + out.cmd.w * dt);
    return out;
  }
  PathFollower f;
  ClearanceGuard guard;
};

struct Drive {
  double min_clearance = std::numeric_limits<double>::infinity();  // body edge to nearest wall
  bool reached = false;
};

Drive drive(bool guarded) {
  const core::WallMap walls = postWalls();
  Rig rig(guarded);
  EXPECT_TRUE(rig.f.setPath(cornerPath()).ok());
  Pose2 pose{-3.0, -kPathClearance, 0.0};
  Drive run;
  double v = 0.0;
  for (int k = 0; k < 1500 && !run.reached; ++k) {
    const FollowOutput out = rig.tick(k, walls, pose, v, core::CoordCommand{});
    run.reached = out.status == FollowStatus::kGoalReached;
    v = out.cmd.v;
    run.min_clearance = std::min(run.min_clearance, walls.nearestWallDistance(pose.position()) - kRadius);
  }
  return run;
}

TEST(ClearanceGuard, PurePursuitAloneCutsTheCornerIntoThePost) {
  // The defect the guard exists for: without it the body touches the post.
  const Drive r = drive(false);
  EXPECT_TRUE(r.reached);
  EXPECT_LT(r.min_clearance, 0.0);
}

TEST(ClearanceGuard, GuardedFollowerKeepsTheBodyClearAndArrives) {
  const Drive r = drive(true);
  EXPECT_TRUE(r.reached);
  EXPECT_GE(r.min_clearance, 0.0);
}

TEST(ClearanceGuard, WithoutAFreshScanTheFollowerIsUnchanged) {
  const core::WallMap walls = postWalls();
  FollowerParams fp;
  PathFollower plain(fp), guarded(fp);
  ClearanceGuard guard(Rig::guardParams());
  guarded.setGuard(&guard);
  const auto path = cornerPath();
  ASSERT_TRUE(plain.setPath(path).ok());
  ASSERT_TRUE(guarded.setPath(path).ok());
  const Pose2 pose{0.2, -kPathClearance, 0.0};
  guard.setScan(0.0, scanFrom(walls, pose), pose);
  guard.prepare(0.51, pose.position(), 2.0);  // older than max_scan_age 0.5 s
  EXPECT_FALSE(guard.active());
  const FollowOutput a = plain.step(pose, 0.5, core::CoordCommand{});
  const FollowOutput b = guarded.step(pose, 0.5, core::CoordCommand{});
  EXPECT_EQ(a.cmd.v, b.cmd.v);
  EXPECT_EQ(a.cmd.w, b.cmd.w);
  EXPECT_EQ(a.carrot, b.carrot);
}

// Fleeing to a target behind a wall 1 m ahead for 3 s: the commanded arc
// would carry the body into the wall; guarded, it stops short.
double fleeIntoWall(bool guarded) {
  core::WallMap walls(core::Box{Vec2(-3.0, -3.0), Vec2(3.0, 3.0)}, 0.5);
  EXPECT_TRUE(walls.addWall(core::Segment{Vec2(1.0, -2.0), Vec2(1.0, 2.0)}).ok());
  Rig rig(guarded);
  core::CoordCommand flee;
  flee.mode = core::CoordMode::kFlee;
  flee.target = Vec2(2.5, 0.0);
  Pose2 pose{0.0, 0.0, 0.0};
  double min_clearance = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 150; ++k) {
    rig.tick(k, walls, pose, 0.0, flee);
    min_clearance = std::min(min_clearance, walls.nearestWallDistance(pose.position()) - kRadius);
  }
  return min_clearance;
}

TEST(ClearanceGuard, ArcIntoAWallStopsShortOfIt) {
  EXPECT_LT(fleeIntoWall(false), 0.0);
  EXPECT_GE(fleeIntoWall(true), 0.0);
}

TEST(ClearanceGuard, MotionAwayFromAWallIsNotHeld) {
  core::WallMap walls(core::Box{Vec2(-3.0, -3.0), Vec2(3.0, 3.0)}, 0.5);
  ASSERT_TRUE(walls.addWall(core::Segment{Vec2(0.52, -2.0), Vec2(0.52, 2.0)}).ok());
  FollowerParams fp;
  fp.desired_speed = 1.0;
  PathFollower f(fp);
  ClearanceGuard guard(Rig::guardParams());
  f.setGuard(&guard);
  const Pose2 pose{0.0, 0.0, M_PI};  // back to the wall, 2 cm from touching it
  guard.setScan(0.0, scanFrom(walls, pose), pose);
  guard.prepare(0.0, pose.position(), 2.0);
  core::CoordCommand flee;
  flee.mode = core::CoordMode::kFlee;
  flee.target = Vec2(-2.5, 0.0);
  EXPECT_NEAR(f.step(pose, 0.0, flee).cmd.v, 1.0, 1e-12);
}

TEST(ClearanceGuard, LargeScansAreDecimatedIntoTheFixedBuffer) {
  ClearanceParams cp;
  cp.enabled = true;
  cp.max_points = 100;
  ClearanceGuard guard(cp);
  core::LaserScan s;
  s.angle_min = 0.0;
  s.angle_increment = 0.001;
  s.range_min = 0.1;
  s.range_max = 5.0;
  s.ranges.assign(1000, 1.0f);
  guard.setScan(0.0, s, Pose2{});
  EXPECT_EQ(guard.points(), 100u);
  s.ranges.assign(1000, std::numeric_limits<float>::quiet_NaN());
  guard.setScan(0.0, s, Pose2{});
  EXPECT_EQ(guard.points(), 0u);
}

TEST(ClearanceGuard, OffByDefaultAndThenKeepsNoPoints) {
  ClearanceGuard guard(ClearanceParams{});
  core::LaserScan s;
  s.angle_increment = 0.01;
  s.range_min = 0.1;
  s.range_max = 5.0;
  s.ranges.assign(100, 1.0f);
  guard.setScan(0.0, s, Pose2{});
  guard.prepare(0.0, Vec2(0.0, 0.0), 2.0);
  EXPECT_EQ(guard.points(), 0u);
  EXPECT_FALSE(guard.active());
}

TEST(ClearanceGuard, ParamsAreValidated) {
  ClearanceParams p;
  EXPECT_TRUE(p.validate().ok());
  p.margin = -0.1;
  EXPECT_FALSE(p.validate().ok());
  p = ClearanceParams{};
  p.max_points = 1;
  EXPECT_FALSE(p.validate().ok());
}

}  // namespace
}  // namespace pecman::onboard
