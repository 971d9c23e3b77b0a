#include "onboard/core/path_follower.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace pecman::onboard {
namespace {

using core::CoordCommand;
using core::CoordMode;
using core::Pose2;
using core::Vec2;

// Integrates a unicycle with the follower's raw command (no limiter).
Pose2 integrate(Pose2 p, const core::Twist2& c, double dt) {
  p.x += c.v * std::cos(p.yaw) * dt;
  p.y += c.v * std::sin(p.yaw) * dt;
  p.yaw = Pose2::normalizeAngle(p.yaw + c.w * dt);
  return p;
}

std::vector<Vec2> lShape() {
  std::vector<Vec2> path;
  for (int i = 0; i <= 40; ++i) path.emplace_back(0.1 * i, 0.0);
  for (int i = 1; i <= 30; ++i) path.emplace_back(4.0, 0.1 * i);
  return path;
}

TEST(PathFollower, FollowsAnLShapedPathToTheGoal) {
  FollowerParams fp;
  PathFollower f(fp);
  const auto path = lShape();
  ASSERT_TRUE(f.setPath(path).ok());
  Pose2 pose{0.0, 0.1, 0.0};
  double max_dev = 0.0, v = 0.0;
  FollowOutput out;
  int steps = 0;
  for (; steps < 2000; ++steps) {
    out = f.step(pose, v, CoordCommand{});
    if (out.status == FollowStatus::kGoalReached) break;
    EXPECT_LE(std::abs(out.cmd.w), fp.max_w + 1e-9);
    EXPECT_LE(out.cmd.v, fp.desired_speed + 1e-9);
    pose = integrate(pose, out.cmd, 0.02);
    v = out.cmd.v;
    // deviation from the L: distance to the nearer leg
    const double d1 = std::abs(pose.y) + std::max(0.0, pose.x - 4.0);
    const double d2 = std::abs(pose.x - 4.0) + std::max(0.0, -pose.y);
    max_dev = std::max(max_dev, std::min(d1, d2));
  }
  EXPECT_EQ(out.status, FollowStatus::kGoalReached);
  EXPECT_LT(steps, 1000);
  EXPECT_LE(core::dist(pose.position(), Vec2(4.0, 3.0)), fp.goal_tolerance + 1e-9);
  EXPECT_LT(max_dev, 0.35);  // corner cutting bounded by the lookahead
  // Latched: stays reached even if the pose wanders slightly.
  EXPECT_EQ(f.step(Pose2{4.0, 2.5, 0.0}, 0.0, CoordCommand{}).status, FollowStatus::kGoalReached);
}

TEST(PathFollower, SlowsForCurvatureAndApproach) {
  FollowerParams fp;
  PathFollower f(fp);
  ASSERT_TRUE(f.setPath(lShape()).ok());
  // Straight, far from goal: full speed.
  const auto straight = f.step(Pose2{1.0, 0.0, 0.0}, fp.desired_speed, CoordCommand{});
  EXPECT_NEAR(straight.cmd.v, fp.desired_speed, 1e-9);
  EXPECT_NEAR(straight.cmd.w, 0.0, 1e-9);
  // At the corner with the carrot around it: regulated below desired.
  const auto corner = f.step(Pose2{3.5, 0.0, 0.0}, fp.desired_speed, CoordCommand{});
  EXPECT_LT(corner.cmd.v, 0.8 * fp.desired_speed);
  EXPECT_EQ(corner.status, FollowStatus::kFollowing);
  EXPECT_GT(corner.cmd.w, 0.0);  // turning left
  // Near the goal: approach scaling.
  const auto near = f.step(Pose2{4.0, 2.7, M_PI / 2}, 0.2, CoordCommand{});
  EXPECT_NEAR(near.distance_to_goal, 0.3, 1e-9);
  EXPECT_LT(near.cmd.v, 0.5 * fp.desired_speed);
  EXPECT_GE(near.cmd.v, fp.min_approach_speed - 1e-12);
}

TEST(PathFollower, LookaheadScalesWithSpeed) {
  FollowerParams fp;
  PathFollower f(fp);
  ASSERT_TRUE(f.setPath(lShape()).ok());
  const auto slow = f.step(Pose2{1.0, 0.0, 0.0}, 0.0, CoordCommand{});
  EXPECT_NEAR(slow.carrot.x(), 1.0 + fp.min_lookahead, 1e-9);
  const auto fast = f.step(Pose2{1.0, 0.0, 0.0}, 0.4, CoordCommand{});
  EXPECT_NEAR(fast.carrot.x(), 1.0 + 0.4 * fp.lookahead_time, 1e-9);
}

TEST(PathFollower, RotatesInPlaceWhenPathIsBehind) {
  PathFollower f{FollowerParams{}};
  ASSERT_TRUE(f.setPath(lShape()).ok());
  const auto out = f.step(Pose2{0.5, 0.0, M_PI}, 0.0, CoordCommand{});
  EXPECT_EQ(out.status, FollowStatus::kRotating);
  EXPECT_EQ(out.cmd.v, 0.0);
  EXPECT_NE(out.cmd.w, 0.0);
}

TEST(PathFollower, CoordModes) {
  FollowerParams fp;
  PathFollower f(fp);
  ASSERT_TRUE(f.setPath(lShape()).ok());
  CoordCommand hold;
  hold.mode = CoordMode::kHold;
  const auto h = f.step(Pose2{1.0, 0.0, 0.0}, 0.3, hold);
  EXPECT_EQ(h.status, FollowStatus::kHolding);
  EXPECT_EQ(h.cmd.v, 0.0);
  EXPECT_EQ(h.cmd.w, 0.0);

  CoordCommand flee;
  flee.mode = CoordMode::kFlee;
  flee.target = Vec2(1.0, 2.0);  // to the left, not on the path
  const auto fl = f.step(Pose2{1.0, 0.0, M_PI / 2}, 0.0, flee);
  EXPECT_EQ(fl.status, FollowStatus::kFollowing);
  EXPECT_GT(fl.cmd.v, 0.0);
  EXPECT_NEAR(fl.cmd.w, 0.0, 1e-9);  // straight at it
  EXPECT_NEAR(fl.distance_to_goal, 2.0, 1e-12);

  CoordCommand push;
  push.mode = CoordMode::kPushed;
  push.target = Vec2(0.5, 0.0);  // 0.5 m behind
  push.max_speed = 0.2;
  const auto pu = f.step(Pose2{1.0, 0.0, 0.0}, 0.0, push);
  EXPECT_LT(pu.cmd.v, 0.0);  // reverses
  EXPECT_GE(pu.cmd.v, -0.2 - 1e-12);

  CoordCommand king;
  king.mode = CoordMode::kKing;
  const auto k = f.step(Pose2{1.0, 0.0, 0.0}, 0.5, king);
  EXPECT_NEAR(k.cmd.v, fp.desired_speed, 1e-9);
}

TEST(PathFollower, FleeReachesItsTarget) {
  PathFollower f{FollowerParams{}};
  CoordCommand flee;
  flee.mode = CoordMode::kFlee;
  flee.target = Vec2(-1.0, 1.5);
  Pose2 pose{0.0, 0.0, 0.0};
  FollowOutput out;
  for (int i = 0; i < 1500 && out.status != FollowStatus::kGoalReached; ++i) {
    out = f.step(pose, out.cmd.v, flee);
    pose = integrate(pose, out.cmd, 0.02);
  }
  EXPECT_EQ(out.status, FollowStatus::kGoalReached);
  EXPECT_LE(core::dist(pose.position(), flee.target), 0.1 + 1e-9);
}

TEST(PathFollower, RejectsBadPathsAndStops) {
  FollowerParams fp;
  fp.path_capacity = 8;
  PathFollower f(fp);
  std::vector<Vec2> big(9);
  for (int i = 0; i < 9; ++i) big[i] = Vec2(i, 0.0);
  const auto r = f.setPath(big);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("path_capacity"), std::string::npos);
  EXPECT_EQ(f.step(Pose2{}, 0.0, CoordCommand{}).status, FollowStatus::kNoPath);
  std::vector<Vec2> nan_path{Vec2(0, 0), Vec2(NAN, 1)};
  EXPECT_FALSE(f.setPath(nan_path).ok());
  EXPECT_EQ(f.pathSize(), 0u);
  // Duplicates are dropped, so 9 points with repeats fit into 8.
  std::vector<Vec2> dup{Vec2(0, 0), Vec2(0, 0), Vec2(1, 0), Vec2(1, 0), Vec2(2, 0)};
  ASSERT_TRUE(f.setPath(dup).ok());
  EXPECT_EQ(f.pathSize(), 3u);
  EXPECT_EQ(f.step(Pose2{NAN, 0, 0}, 0.0, CoordCommand{}).cmd.v, 0.0);
}

TEST(FollowerParams, Validation) {
  FollowerParams p;
  EXPECT_TRUE(p.validate().ok());
  p.max_lookahead = 0.1;  // below min_lookahead
  const auto r = p.validate();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("follower.max_lookahead"), std::string::npos);
}

}  // namespace
}  // namespace pecman::onboard
