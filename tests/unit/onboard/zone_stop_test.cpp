// Stop zones that protect without deadlocking (issue 21 item 3): an
// obstacle or scan points in the stop zone stop the robot without latching;
// the stop releases when the zone clears; while it lasts, only motion that
// does not bring the robot closer to what is in the zone is allowed
// (rotation in place, reversing away), so FLEE/HOLD/pushes still act.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "onboard/core/control_core.hpp"
#include "shared/can/native_protocol.hpp"

namespace pecman::onboard {
namespace {

namespace native = can::native;

// One simulated robot: a ControlCore whose pose follows its own commands
// (unicycle integration), with every source fresh.
struct Robot {
  explicit Robot(const core::Pose2& start) : core(ControlParams{}), pose(start) {}
  ControlCore core;
  core::Pose2 pose;
  std::vector<core::Vec2> path;

  void feed(double t, const core::Pose2& other, double other_radius) {
    if (!path.empty()) (void)core.onPlan(t, path);
    core.onPose(t, pose);
    core.onCentralHeartbeat(t);
    core.onCanFrame(t, native::encode(native::Heartbeat{1, native::NodeState::kRunning,
                                                        native::FaultCode::kNone, 0, 0}));
    core::TrackedObstacle o;
    o.pos = other.position();
    o.radius = other_radius;
    core.onObstacles(t, std::span<const core::TrackedObstacle>(&o, 1));
  }
  const TickOutput& step(double t, double dt) {
    const TickOutput& out = core.step(t);
    const double yaw = pose.yaw + 0.5 * out.cmd.w * dt;
    pose = core::Pose2{pose.x + out.cmd.v * dt * std::cos(yaw),
                       pose.y + out.cmd.v * dt * std::sin(yaw),
                       core::Pose2::normalizeAngle(pose.yaw + out.cmd.w * dt)};
    return out;
  }
};

bool hasEStopFrame(const TickOutput& out) {
  for (const can::CanFrame& f : out.frames) {
    if (const auto e = native::decodeEStop(f); e && e->active) return true;
  }
  return false;
}

// The doorway meeting: two robots on one line, facing each other, each in
// the other's stop zone. Neither latches; both stop; the coordination layer
// then sends A a FLEE target behind it (A turns in place and leaves) while
// B, the King, keeps its plan: B drives on as soon as its zone is clear.
TEST(ZoneStop, DoorwayMeetingNeitherLatchesAndBothGetThrough) {
  Robot a(core::Pose2{0.0, 0.0, 0.0});
  Robot b(core::Pose2{3.0, 0.0, M_PI});
  a.path = {{0.0, 0.0}, {6.0, 0.0}};
  b.path = {{3.0, 0.0}, {-3.0, 0.0}};
  const double dt = 0.02, radius = 0.25;
  double t = 0.0;
  bool a_stopped = false, b_stopped = false;
  // Phase 1: both follow their plans towards each other until both stop.
  for (int i = 0; i < 400 && !(a_stopped && b_stopped); ++i, t += dt) {
    a.feed(t, b.pose, radius);
    b.feed(t, a.pose, radius);
    const TickOutput& oa = a.step(t, dt);
    const TickOutput& ob = b.step(t, dt);
    ASSERT_FALSE(oa.estop.latched) << oa.estop.text.data();
    ASSERT_FALSE(ob.estop.latched) << ob.estop.text.data();
    EXPECT_FALSE(hasEStopFrame(oa) || hasEStopFrame(ob)) << "a zone stop sends no EStop frame";
    if (oa.estop.stopping & kReasonObstacleInZone) a_stopped = oa.cmd.v == 0.0;
    if (ob.estop.stopping & kReasonObstacleInZone) b_stopped = ob.cmd.v == 0.0;
  }
  ASSERT_TRUE(a_stopped && b_stopped) << "the robots did not both stop in front of each other";
  const double gap0 = core::dist(a.pose.position(), b.pose.position());
  EXPECT_GT(gap0, 2 * radius) << "they collided";
  // Phase 2: still stopped while the zone stays occupied (FOLLOW wants
  // forward); no creeping as the stopped robot's zone would shrink.
  for (int i = 0; i < 25; ++i, t += dt) {
    a.feed(t, b.pose, radius);
    b.feed(t, a.pose, radius);
    EXPECT_EQ(a.step(t, dt).cmd.v, 0.0);
    EXPECT_EQ(b.step(t, dt).cmd.v, 0.0);
  }
  EXPECT_NEAR(core::dist(a.pose.position(), b.pose.position()), gap0, 1e-9);
  // Phase 3: coordination resolves it: A flees to a point behind it, B is King.
  core::CoordCommand flee;
  flee.mode = core::CoordMode::kFlee;
  flee.target = core::Vec2(-2.0, 1.5);
  a.core.onCoord(t, flee);
  core::CoordCommand king;
  king.mode = core::CoordMode::kKing;
  b.core.onCoord(t, king);
  bool b_moved = false;
  const auto gap = [&] { return core::dist(a.pose.position(), b.pose.position()); };
  for (int i = 0; i < 600; ++i, t += dt) {
    a.feed(t, b.pose, radius);
    b.feed(t, a.pose, radius);
    // Each robot moves in turn; one in a zone stop must not close the gap.
    double before = gap();
    const TickOutput& oa = a.step(t, dt);
    if (oa.estop.stopping & kReasonObstacleInZone) {
      EXPECT_GE(gap(), before - 1e-9) << "A, t=" << t;
    }
    before = gap();
    const TickOutput& ob = b.step(t, dt);
    if (ob.estop.stopping & kReasonObstacleInZone) {
      EXPECT_GE(gap(), before - 1e-9) << "B, t=" << t;
    }
    ASSERT_FALSE(oa.estop.latched) << oa.estop.text.data();
    ASSERT_FALSE(ob.estop.latched) << ob.estop.text.data();
    EXPECT_GT(gap(), 2 * radius) << "collision at t=" << t;
    if (ob.cmd.v > 0.1) b_moved = true;
  }
  std::printf(
      "doorway: stopped %.3f m apart (centres); after %.1f s A is %.3f m from its flee "
      "target, B at x = %.2f\n",
      gap0, 600 * dt, core::dist(a.pose.position(), flee.target), b.pose.x);
  EXPECT_LT(core::dist(a.pose.position(), flee.target), 0.3) << "A did not reach its flee target";
  EXPECT_TRUE(b_moved) << "B never drove on after A left";
  EXPECT_LT(b.pose.x, 0.0) << "B did not get through the doorway";
}

// Only motion that does not approach what is in the zone passes: forward
// is blocked, rotation in place and reversing pass; the stop ends by itself.
TEST(ZoneStop, BlocksForwardAllowsTurnAndReverseReleasesWhenClear) {
  ControlParams p;
  ControlCore core(p);
  core::LaserScan scan;  // a wall 0.35 m ahead of the LiDAR (at the base)
  scan.angle_min = -0.1;
  scan.angle_increment = 0.05;
  scan.range_max = 10.0;
  scan.ranges.assign(5, 0.35f);
  core::LaserScan clear = scan;
  clear.ranges.assign(5, 5.0f);
  const std::vector<core::Vec2> path{{0.0, 0.0}, {10.0, 0.0}};
  double t = 0.0;
  const auto feed = [&] {
    (void)core.onPlan(t, path);
    core.onPose(t, core::Pose2{});
    core.onCentralHeartbeat(t);
    core.onCanFrame(t, native::encode(native::Heartbeat{1, native::NodeState::kRunning,
                                                        native::FaultCode::kNone, 0, 0}));
  };
  for (int i = 0; i < 30; ++i, t += 0.02) {
    feed();
    core.onScan(t, clear);
    core.step(t);
  }
  ASSERT_GT(core.last().cmd.v, 0.2);
  // The zone fills: stopped at once, not latched, no EStop frame.
  feed();
  core.onScan(t, scan);
  ASSERT_TRUE(core.wantsEventStep(t));
  const TickOutput& out = core.step(t);
  EXPECT_FALSE(out.estop.active);
  EXPECT_EQ(out.estop.stopping, static_cast<std::uint32_t>(kReasonScanInZone));
  EXPECT_EQ(out.cmd.v, 0.0);
  EXPECT_EQ(out.cmd.w, 0.0);
  EXPECT_FALSE(hasEStopFrame(out));
  EXPECT_EQ(core.requestReset(t), 0u);  // nothing is latched: nothing to reset
  // FOLLOW (forward) stays blocked.
  for (int i = 0; i < 10; ++i) {
    t += 0.02;
    feed();
    EXPECT_EQ(core.step(t).cmd.v, 0.0);
  }
  // A push to a target behind: reversing passes.
  core::CoordCommand push;
  push.mode = core::CoordMode::kPushed;
  push.target = core::Vec2(-0.8, 0.0);
  core.onCoord(t, push);
  double min_v = 0.0;
  for (int i = 0; i < 20; ++i) {
    t += 0.02;
    feed();
    min_v = std::min(min_v, core.step(t).cmd.v);
  }
  EXPECT_LT(min_v, -0.05) << "reversing away from the zone was blocked";
  // HOLD: zero.
  core::CoordCommand hold;
  hold.mode = core::CoordMode::kHold;
  core.onCoord(t, hold);
  for (int i = 0; i < 20; ++i) {
    t += 0.02;
    feed();
    core.step(t);
  }
  EXPECT_EQ(core.last().cmd.v, 0.0);
  // FLEE to a point to the left: turning in place passes.
  core::CoordCommand flee;
  flee.mode = core::CoordMode::kFlee;
  flee.target = core::Vec2(0.0, 2.0);
  core.onCoord(t, flee);
  double max_w = 0.0;
  for (int i = 0; i < 20; ++i) {
    t += 0.02;
    feed();
    const TickOutput& o = core.step(t);
    EXPECT_LE(o.cmd.v, 0.0);
    max_w = std::max(max_w, o.cmd.w);
  }
  EXPECT_GT(max_w, 0.2) << "turning in place was blocked";
  // The zone clears: FOLLOW drives again by itself, no reset.
  core.onCoord(t, core::CoordCommand{});
  core.onScan(t, clear);
  for (int i = 0; i < 40; ++i) {
    t += 0.02;
    feed();
    core.step(t);
  }
  EXPECT_FALSE(core.last().estop.active);
  EXPECT_EQ(core.last().estop.stopping, 0u);
  EXPECT_GT(core.last().cmd.v, 0.2);
}

// A wall end ahead-right, inside the stop zone, while the path bends 40°
// left past it (0.75 m from the path: a corner the planner's clearance
// allows). The follower wants an arc forward, which the zone refuses; the
// turn in place it keeps lets the zone clear, and the robot gets on. Before,
// the robot stood there for ever (a demo robot waited 190 s at a door).
TEST(ZoneStop, FacingAWallCornerItTurnsTowardsItsPathAndGetsOn) {
  ControlParams p;
  p.stop_zone.front = 0.5;  // the shipped zone of a 0.5 m robot: 0.5 + 0.25 m x 1 m
  p.stop_zone.width = 1.0;
  ControlCore core(p);
  const double bend = 40.0 * M_PI / 180.0;
  const std::vector<core::Vec2> path{{0.0, 0.0}, {8.0 * std::cos(bend), 8.0 * std::sin(bend)}};
  const double wall_x = 0.7, wall_y0 = -1.2, wall_y1 = -0.4;  // the wall's end at (0.7, -0.4)
  core::Pose2 pose{};
  const auto scanAt = [&](const core::Pose2& q) {
    core::LaserScan s;
    s.angle_min = -M_PI / 2;
    s.angle_increment = 0.02;
    s.range_max = 10.0;
    for (double a = s.angle_min; a <= M_PI / 2; a += s.angle_increment) {
      const double th = q.yaw + a;
      float r = 10.0f;
      if (std::cos(th) > 1e-9) {
        const double d = (wall_x - q.x) / std::cos(th);
        const double y = q.y + d * std::sin(th);
        if (d > 0.0 && y >= wall_y0 && y <= wall_y1) r = static_cast<float>(d);
      }
      s.ranges.push_back(r);
    }
    return s;
  };
  double t = 0.0, closest = 1e9;
  bool zone_stopped = false;
  for (int i = 0; i < 500; ++i, t += 0.02) {
    (void)core.onPlan(t, path);
    core.onPose(t, pose);
    core.onCentralHeartbeat(t);
    core.onCanFrame(t, native::encode(native::Heartbeat{1, native::NodeState::kRunning,
                                                        native::FaultCode::kNone, 0, 0}));
    core.onScan(t, scanAt(pose));
    const TickOutput& out = core.step(t);
    ASSERT_FALSE(out.estop.active) << out.estop.text.data();
    zone_stopped = zone_stopped || (out.estop.stopping & kReasonScanInZone) != 0;
    const double yaw = pose.yaw + 0.5 * out.cmd.w * 0.02;
    pose = core::Pose2{pose.x + out.cmd.v * 0.02 * std::cos(yaw), pose.y + out.cmd.v * 0.02 * std::sin(yaw),
                       core::Pose2::normalizeAngle(pose.yaw + out.cmd.w * 0.02)};
    const double dy = std::clamp(pose.y, wall_y0, wall_y1) - pose.y;
    closest = std::min(closest, std::hypot(wall_x - pose.x, dy));
  }
  EXPECT_TRUE(zone_stopped) << "the wall end was in the stop zone at the start";
  EXPECT_GT(std::hypot(pose.x, pose.y), 3.0) << "still at " << pose.x << ", " << pose.y;
  EXPECT_GT(closest, 0.5) << "touched the wall (radius 0.5 m)";
}

}  // namespace
}  // namespace pecman::onboard
