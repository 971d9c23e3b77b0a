#include "shared/msg/convert_fleet.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "onboard/core/estop_supervisor.hpp"

namespace pecman::msg {
namespace {

const Header kHeader{RosTime{42, 7}, "map"};

TEST(ObstacleArray, RoundTrip) {
  const std::vector<core::TrackedObstacle> obs = {
      {3, core::Vec2(1.0, 2.0), core::Vec2(0.5, -0.25), 0.3},
      {9, core::Vec2(-4.0, 0.5), core::Vec2(0.0, 0.0), 0.45}};
  auto s = toObstacleArrayMsg(obs, kHeader);
  ASSERT_TRUE(s.ok()) << s.error().message;
  auto back = fromDds(**s);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->header, kHeader);
  ASSERT_EQ(back->value.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back->value[i].id, obs[i].id);
    EXPECT_EQ(back->value[i].pos, obs[i].pos);
    EXPECT_EQ(back->value[i].vel, obs[i].vel);
    EXPECT_EQ(back->value[i].radius, obs[i].radius);
  }
}

TEST(ObstacleArray, Errors) {
  const std::vector<core::TrackedObstacle> obs = {{1, core::Vec2(1, 1), core::Vec2(0, 0), 0.3},
                                                  {2, core::Vec2(2, 2), core::Vec2(0, 0), 0.3}};
  auto s = toObstacleArrayMsg(obs, kHeader);
  ASSERT_TRUE(s.ok());
  idl::Obstacle& o = (*s)->obstacles._buffer[1];
  o.radius = -1.0;
  auto r = fromDds(**s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "ObstacleArray: obstacles[1].radius = -1 (must be >= 0)");
  o.radius = 0.3;
  o.velocity.y = std::nan("");
  r = fromDds(**s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "ObstacleArray: obstacles[1].velocity.y is nan (must be finite)");
  o.velocity.y = 0.0;
  o.position.x = 2e6;
  r = fromDds(**s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "ObstacleArray: obstacles[1].position.x = 2000000 exceeds the limit +-1000000");
  o.position.x = 0.0;
  DecodeLimits lim;
  lim.max_obstacles = 1;
  r = fromDds(**s, lim);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "ObstacleArray: obstacles has 2 elements, limit 1");
  const std::vector<core::TrackedObstacle> bad = {{1, core::Vec2(INFINITY, 1), core::Vec2(0, 0), 0.3}};
  EXPECT_FALSE(toObstacleArrayMsg(bad, kHeader).ok());
}

RobotCommand command() {
  core::CoordCommand c;
  c.mode = core::CoordMode::kFlee;
  c.target = core::Vec2(5.5, -1.25);
  c.max_speed = 0.6;
  c.king = 2;
  return RobotCommand{"robot3", c};
}

TEST(CoordCommand, RoundTripAllModes) {
  for (auto mode : {core::CoordMode::kFollow, core::CoordMode::kKing, core::CoordMode::kFlee,
                    core::CoordMode::kPushed, core::CoordMode::kHold}) {
    RobotCommand cmd = command();
    cmd.command.mode = mode;
    auto s = toCoordCommandMsg(cmd, kHeader);
    ASSERT_TRUE(s.ok()) << s.error().message;
    EXPECT_EQ((*s)->mode, static_cast<std::uint8_t>(mode));
    auto back = fromDds(**s);
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->value.robot, "robot3");
    EXPECT_EQ(back->value.command.mode, mode);
    EXPECT_EQ(back->value.command.target, cmd.command.target);
    EXPECT_EQ(back->value.command.max_speed, 0.6);
    EXPECT_EQ(back->value.command.king, 2);
  }
}

TEST(CoordCommand, Errors) {
  auto s = toCoordCommandMsg(command(), kHeader);
  ASSERT_TRUE(s.ok());
  (*s)->mode = 5;
  auto r = fromDds(**s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "CoordCommand: mode = 5 (must be FOLLOW=0..HOLD=4)");
  (*s)->mode = 0;
  (*s)->king = -2;
  r = fromDds(**s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "CoordCommand: king = -2 (must be >= -1)");
  (*s)->king = -1;
  (*s)->max_speed = -0.1;
  EXPECT_FALSE(fromDds(**s).ok());
  (*s)->max_speed = 0.0;
  (*s)->target.y = INFINITY;
  EXPECT_FALSE(fromDds(**s).ok());
  RobotCommand unnamed = command();
  unnamed.robot.clear();
  auto out = toCoordCommandMsg(unnamed, kHeader);
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.error().message, "CoordCommand: robot is empty");
}

TEST(Heartbeat, RoundTripAndErrors) {
  auto s = toHeartbeatMsg(Heartbeat{"central", 123456789012ull, HeartbeatState::kDegraded}, kHeader);
  ASSERT_TRUE(s.ok()) << s.error().message;
  auto back = fromDds(**s);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->value.sender, "central");
  EXPECT_EQ(back->value.seq, 123456789012ull);
  EXPECT_EQ(back->value.state, HeartbeatState::kDegraded);
  (*s)->state = 4;
  auto r = fromDds(**s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "Heartbeat: state = 4 (must be STATE_OK=0..STATE_SHUTTING_DOWN=3)");
  EXPECT_FALSE(toHeartbeatMsg(Heartbeat{"", 1, HeartbeatState::kOk}, kHeader).ok());
}

TEST(EstopState, RoundTripAndUnknownBits) {
  const EstopState st{true, estop_reason::kCentralLost | estop_reason::kExternal, "operator pressed stop"};
  auto s = toEstopStateMsg(st, kHeader);
  ASSERT_TRUE(s.ok()) << s.error().message;
  auto back = fromDds(**s);
  ASSERT_TRUE(back.ok());
  EXPECT_TRUE(back->value.active);
  EXPECT_EQ(back->value.reasons, st.reasons);
  EXPECT_EQ(back->value.reason, st.reason);
  (*s)->reasons = 1024u | 1u;
  auto r = fromDds(**s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "EstopState: reasons = 1025 has unknown bits 1024");
}

TEST(EstopState, ReasonBitsEqualOnboardSupervisor) {
  EXPECT_EQ(estop_reason::kPlanStale, onboard::kReasonPlanStale);
  EXPECT_EQ(estop_reason::kCentralLost, onboard::kReasonCentralLost);
  EXPECT_EQ(estop_reason::kPoseStale, onboard::kReasonPoseStale);
  EXPECT_EQ(estop_reason::kObstacleInZone, onboard::kReasonObstacleInZone);
  EXPECT_EQ(estop_reason::kScanInZone, onboard::kReasonScanInZone);
  EXPECT_EQ(estop_reason::kMotorLost, onboard::kReasonMotorLost);
  EXPECT_EQ(estop_reason::kMotorFault, onboard::kReasonMotorFault);
  EXPECT_EQ(estop_reason::kBusDown, onboard::kReasonBusDown);
  EXPECT_EQ(estop_reason::kBusOff, onboard::kReasonBusOff);
  EXPECT_EQ(estop_reason::kExternal, onboard::kReasonExternal);
  EXPECT_EQ(estop_reason::kAll, onboard::kReasonAll);
}

TEST(MapDelta, RoundTripAndErrors) {
  const MapDelta d{"robot2", 17, {core::Segment{core::Vec2(0, 0), core::Vec2(5, 0)},
                                  core::Segment{core::Vec2(5, 0), core::Vec2(5, 3.5)}}};
  auto s = toMapDeltaMsg(d, kHeader);
  ASSERT_TRUE(s.ok()) << s.error().message;
  auto back = fromDds(**s);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->value.source_robot, "robot2");
  EXPECT_EQ(back->value.seq, 17u);
  ASSERT_EQ(back->value.walls.size(), 2u);
  EXPECT_EQ(back->value.walls[1].b, core::Vec2(5, 3.5));
  (*s)->walls._buffer[1].y2 = std::nan("");
  auto r = fromDds(**s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "MapDelta: walls[1].y2 is nan (must be finite)");
  DecodeLimits lim;
  lim.max_walls = 1;
  r = fromDds(**s, lim);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "MapDelta: walls has 2 elements, limit 1");
  EXPECT_FALSE(toMapDeltaMsg(MapDelta{"", 1, {}}, kHeader).ok());
}

TEST(FleetMessages, OverlongStringRejected) {
  auto s = toHeartbeatMsg(Heartbeat{std::string(40, 'r'), 1, HeartbeatState::kOk}, kHeader);
  ASSERT_TRUE(s.ok());
  DecodeLimits lim;
  lim.max_string_length = 39;
  auto r = fromDds(**s, lim);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "Heartbeat: sender is 40 bytes long, limit 39");
}

}  // namespace
}  // namespace pecman::msg
