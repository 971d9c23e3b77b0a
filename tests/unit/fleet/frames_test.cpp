// Frame transforms between "<robot>/map" and the planning frame.
#include <gtest/gtest.h>

#include <cmath>

#include "central/fleet/frames.hpp"

namespace pecman::fleet {
namespace {

TEST(FrameTransform, MapsPointsIntoTheSharedFrame) {
  // Robot frame rotated by +90 deg and moved to (5, -5).
  const FrameTransform t(core::Pose2{5.0, -5.0, M_PI / 2});
  const core::Vec2 p = t.toShared(core::Vec2(1.0, 0.0));  // 1 m along the robot frame's x
  EXPECT_NEAR(p.x(), 5.0, 1e-12);
  EXPECT_NEAR(p.y(), -4.0, 1e-12);
  const core::Pose2 q = t.toShared(core::Pose2{0.0, 2.0, 0.25});
  EXPECT_NEAR(q.x, 3.0, 1e-12);
  EXPECT_NEAR(q.y, -5.0, 1e-12);
  EXPECT_NEAR(q.yaw, M_PI / 2 + 0.25, 1e-12);
}

TEST(FrameTransform, ToRobotInvertsToShared) {
  const FrameTransform t(core::Pose2{-3.0, 7.5, 2.8});
  for (double x : {-10.0, 0.0, 3.3}) {
    for (double y : {-1.0, 4.0}) {
      const core::Vec2 p(x, y);
      const core::Vec2 back = t.toRobot(t.toShared(p));
      EXPECT_NEAR(back.x(), x, 1e-9);
      EXPECT_NEAR(back.y(), y, 1e-9);
      const core::Pose2 pose = t.toRobot(t.toShared(core::Pose2{x, y, 1.0}));
      EXPECT_NEAR(pose.x, x, 1e-9);
      EXPECT_NEAR(pose.yaw, 1.0, 1e-9);
    }
  }
}

TEST(FrameTransform, VelocitiesRotateButDoNotMove) {
  const FrameTransform t(core::Pose2{100.0, 100.0, M_PI});
  const core::TrackedObstacle o{7, core::Vec2(1.0, 0.0), core::Vec2(0.5, 0.0), 0.3};
  const core::TrackedObstacle s = t.toShared(o);
  EXPECT_EQ(s.id, 7u);
  EXPECT_NEAR(s.pos.x(), 99.0, 1e-9);
  EXPECT_NEAR(s.vel.x(), -0.5, 1e-9);
  EXPECT_NEAR(s.vel.y(), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.radius, 0.3);
}

TEST(FrameTransform, PathsGoBackIntoTheRobotFrame) {
  const FrameTransform t(core::Pose2{1.0, 2.0, -M_PI / 2});
  const std::vector<core::Vec2> shared = {t.toShared(core::Vec2(0, 0)), t.toShared(core::Vec2(3, 4))};
  std::vector<core::Vec2> robot;
  t.toRobot(shared, robot);
  ASSERT_EQ(robot.size(), 2u);
  EXPECT_NEAR(robot[1].x(), 3.0, 1e-9);
  EXPECT_NEAR(robot[1].y(), 4.0, 1e-9);
}

}  // namespace
}  // namespace pecman::fleet
