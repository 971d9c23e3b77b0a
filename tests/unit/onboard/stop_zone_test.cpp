#include "onboard/core/stop_zone.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace pecman::onboard {
namespace {

// A 360-beam scan with every beam at `far` except those pointing within
// `half_angle` of straight ahead, which see a wall at `near`.
core::LaserScan scanWithObjectAhead(double near, double half_angle, double far = 5.0) {
  core::LaserScan s;
  s.angle_min = -M_PI;
  s.angle_increment = 2 * M_PI / 360;
  s.range_min = 0.05;
  s.range_max = 10.0;
  for (int i = 0; i < 360; ++i) {
    const double a = s.angle_min + i * s.angle_increment;
    s.ranges.push_back(static_cast<float>(std::abs(a) <= half_angle ? near / std::cos(a) : far));
  }
  return s;
}

TEST(StopZone, ScanPointsAheadTrigger) {
  StopZoneParams p;
  const core::Pose2 mount{0.1, 0.0, 0.0};  // LiDAR 10 cm ahead of the base
  // Object 0.25 m in front of the sensor = 0.35 m from base: inside [0.2, 0.45].
  EXPECT_GE(scanPointsInStopZone(scanWithObjectAhead(0.25, 0.3), mount, 0.0, p), p.min_points);
  // 0.6 m from base: outside at standstill, inside at 0.5 m/s (reach 0.7 m).
  const auto s = scanWithObjectAhead(0.5, 0.3);
  EXPECT_EQ(scanPointsInStopZone(s, mount, 0.0, p), 0u);
  EXPECT_GE(scanPointsInStopZone(s, mount, 0.5, p), p.min_points);
  // Reversing does not extend the front zone.
  EXPECT_EQ(scanPointsInStopZone(s, mount, -0.5, p), 0u);
}

TEST(StopZone, InvalidReturnsAndSidePointsIgnored) {
  StopZoneParams p;
  core::LaserScan s = scanWithObjectAhead(0.25, 0.3);
  for (auto& r : s.ranges) {
    if (r < 1.0f) r = NAN;
  }
  EXPECT_EQ(scanPointsInStopZone(s, core::Pose2{}, 0.0, p), 0u);
  // A point 0.3 m ahead but 0.4 m to the side (zone half width 0.25).
  core::LaserScan side;
  side.angle_min = std::atan2(0.4, 0.3);
  side.angle_increment = 0.0;
  side.range_max = 10.0;
  side.ranges.assign(5, 0.5f);
  EXPECT_EQ(scanPointsInStopZone(side, core::Pose2{}, 0.0, p), 0u);
}

TEST(StopZone, ObstacleDiscOverlap) {
  StopZoneParams p;
  const core::Pose2 robot{2.0, 1.0, M_PI / 2};  // facing +y
  std::vector<core::TrackedObstacle> obs(1);
  obs[0].radius = 0.1;
  obs[0].pos = core::Vec2(2.0, 1.5);  // 0.5 ahead: disc reaches 0.4 < 0.45
  EXPECT_TRUE(obstacleInStopZone(obs, robot, 0.0, p));
  obs[0].pos = core::Vec2(2.0, 1.7);  // 0.7 ahead
  EXPECT_FALSE(obstacleInStopZone(obs, robot, 0.0, p));
  EXPECT_TRUE(obstacleInStopZone(obs, robot, 0.6, p));
  obs[0].pos = core::Vec2(1.5, 1.3);  // beside the robot, outside the width
  EXPECT_FALSE(obstacleInStopZone(obs, robot, 0.0, p));
  obs[0].pos = core::Vec2(2.0, 0.6);  // behind
  EXPECT_FALSE(obstacleInStopZone(obs, robot, 0.6, p));
}

TEST(StopZone, OccupancyReportsObstacleCentresBehindTheBase) {
  StopZoneParams p;
  const core::Pose2 robot{1.0, 2.0, 0.0};
  std::vector<core::TrackedObstacle> obs(1);
  obs[0].pos = robot.apply(core::Vec2(0.5, 0.0));
  obs[0].radius = 0.1;
  ZoneOccupancy z = obstacleZoneOccupancy(obs, robot, 0.0, p);
  EXPECT_TRUE(z.occupied);
  EXPECT_FALSE(z.behind);
  obs[0].pos = robot.apply(core::Vec2(-0.1, 0.3));  // a big disc beside/behind reaching in
  obs[0].radius = 0.45;
  z = obstacleZoneOccupancy(obs, robot, 0.0, p);
  EXPECT_TRUE(z.occupied);
  EXPECT_TRUE(z.behind);
}

// A pedestrian about to cross ahead stops a driving robot before it is in
// the rectangle; one walking away, or any while the robot stands, does not.
TEST(StopZone, AnObstacleCrossingAheadCountsWhereItWillBe) {
  StopZoneParams p;  // front 0.2, length 0.25, width 0.5, headway 0.5: at 1 m/s x in [0.2, 0.95]
  const core::Pose2 robot{3.0, -1.0, M_PI / 2};  // facing +y
  std::vector<core::TrackedObstacle> obs(1);
  obs[0].radius = 0.3;
  obs[0].pos = robot.apply(core::Vec2(0.7, 1.2));  // ahead-left, 0.65 m clear of the zone's side
  obs[0].vel = core::Vec2(1.3, 0.0);               // map +x = base -y: walking across the robot's way
  EXPECT_TRUE(obstacleInStopZone(obs, robot, 1.0, p));   // at 0.6 s it is at y = 0.42
  EXPECT_FALSE(obstacleInStopZone(obs, robot, 0.0, p));  // standing: only where it is
  p.predict_time = 0.0;
  EXPECT_FALSE(obstacleInStopZone(obs, robot, 1.0, p));  // without the prediction (the old rule)
  p.predict_time = 0.6;
  obs[0].vel = core::Vec2(-1.3, 0.0);  // walking away from the robot's way
  EXPECT_FALSE(obstacleInStopZone(obs, robot, 1.0, p));
  obs[0].pos = robot.apply(core::Vec2(1.6, 0.0));  // ahead beyond the zone, walking the robot's way
  obs[0].vel = core::Vec2(0.0, 1.0);
  EXPECT_FALSE(obstacleInStopZone(obs, robot, 1.0, p));
  obs[0].vel = core::Vec2(0.0, -1.0);  // coming towards it
  EXPECT_TRUE(obstacleInStopZone(obs, robot, 1.0, p));
  obs[0].vel = core::Vec2(std::nan(""), 0.0);  // no usable velocity: where it is
  EXPECT_FALSE(obstacleInStopZone(obs, robot, 1.0, p));
}

TEST(StopZone, ZoneStopAllowsOnlyMotionThatDoesNotApproach) {
  EXPECT_FALSE(zoneStopAllows(core::Twist2{0.1, 0.0}, false));   // forward
  EXPECT_FALSE(zoneStopAllows(core::Twist2{0.1, 1.0}, false));   // forward arc
  EXPECT_TRUE(zoneStopAllows(core::Twist2{0.0, 1.0}, false));    // turn in place
  EXPECT_TRUE(zoneStopAllows(core::Twist2{0.0, 1.0}, true));
  EXPECT_TRUE(zoneStopAllows(core::Twist2{-0.1, 0.5}, false));   // reverse away
  EXPECT_FALSE(zoneStopAllows(core::Twist2{-0.1, 0.0}, true));   // reverse into one behind
  EXPECT_TRUE(zoneStopAllows(core::Twist2{}, true));
  EXPECT_FALSE(zoneStopAllows(core::Twist2{std::nan(""), 0.0}, false));
}

TEST(StopZoneParams, Validation) {
  StopZoneParams p;
  EXPECT_TRUE(p.validate().ok());
  p.width = -1.0;
  EXPECT_FALSE(p.validate().ok());
  EXPECT_NE(p.validate().error().message.find("stop_zone.width"), std::string::npos);
  p = StopZoneParams{};
  p.predict_time = -0.1;
  EXPECT_NE(p.validate().error().message.find("stop_zone.predict_time"), std::string::npos);
}

}  // namespace
}  // namespace pecman::onboard
