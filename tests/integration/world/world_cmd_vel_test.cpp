// pecman-world as a separate process, two robots in cmd_vel mode: a test
// participant drives them over /<robot>/cmd_vel and checks poses, scans and
// maps (content, frames, types and QoS), collision refusal, the recording and
// the clean shutdown. Loopback DDS on this process's private test domain.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "shared/msg/convert_nav.hpp"
#include "shared/msg/convert_sensor.hpp"
#include "shared/msg/dds/testing/test_domain.hpp"
#include "tests/integration/world/world_test_support.hpp"

namespace pecman::worldtest {
namespace {

using core::Pose2;
using core::Vec2;

// A 20 x 10 m box with one inner wall x = 6, y 4..8.
constexpr const char* kWalls = "bounds 20 10\n0 0 20 0\n20 0 20 10\n20 10 0 10\n0 10 0 0\n6 4 6 8\n";
const Pose2 kStart1{3.0, 3.0, 0.0}, kT1{3.0, 3.0, 0.0};
const Pose2 kStart2{10.0, 5.0, M_PI / 2}, kT2{2.0, 1.0, 0.5};

std::string config(const std::string& dir, const Pose2& start1) {
  writeFile(dir + "/box.walls", kWalls);
  char buf[1024];
  std::snprintf(buf, sizeof buf, R"(world: {walls: box.walls}
pedestrians: {count: 0}
lidar: {rate: 20, noise_sigma: 0.01}
map: {resolution: 0.05, rate: 2}
robots:
  - {name: robot1, start: {x: %g, y: %g, yaw: %g}, transform: {x: %g, y: %g, yaw: %g}, goal: {x: 8.0, y: 6.0}}
  - {name: robot2, start: {x: %g, y: %g, yaw: %.17g}, transform: {x: %g, y: %g, yaw: %g}}
)",
                start1.x, start1.y, start1.yaw, kT1.x, kT1.y, kT1.yaw, kStart2.x, kStart2.y, kStart2.yaw, kT2.x, kT2.y,
                kT2.yaw);
  writeFile(dir + "/world.yaml", buf);
  return dir + "/world.yaml";
}

struct PoseSample {
  Pose2 pose;
  std::string frame;
};
PoseSample copyPose(const msg::idl::PoseStamped& m) {
  auto p = msg::fromDds(m);
  return p ? PoseSample{p->value, p->header.frame_id} : PoseSample{Pose2{NAN, NAN, NAN}, "?"};
}

struct Participant {
  dds::Participant pp;
  static Participant make() {
    auto opts = dds::testing::testParticipantOptions();
    EXPECT_TRUE(opts.ok());
    auto pp = dds::Participant::create(*opts);
    EXPECT_TRUE(pp.ok()) << pp.error().message;
    return Participant{std::move(*pp)};
  }
};

template <class T>
dds::Reader<T> reader(const dds::Participant& pp, const std::string& topic, const dds::QosProfile& q) {
  auto r = dds::Reader<T>::create(pp, topic, q);
  EXPECT_TRUE(r.ok()) << r.error().message;
  return std::move(*r);
}

// True if a cell within r of p (grid frame) is occupied.
bool occupiedNear(const core::OccupancyGrid& g, Vec2 p, double r) {
  for (std::uint32_t y = 0; y < g.height; ++y) {
    for (std::uint32_t x = 0; x < g.width; ++x) {
      const Vec2 c(g.origin.x + (x + 0.5) * g.resolution, g.origin.y + (y + 0.5) * g.resolution);
      if (g.at(x, y) == 100 && core::dist(c, p) <= r) return true;
    }
  }
  return false;
}

TEST(WorldCmdVel, RobotsMoveAndPublishScansAndMapsInTheirFrames) {
  const std::string domain = childDomain();
  Participant P = Participant::make();
  const dds::Participant& pp = P.pp;
  auto pose1 = reader<msg::idl::PoseStamped>(pp, "/robot1/tracked_pose", dds::qos::defaults());
  auto pose2 = reader<msg::idl::PoseStamped>(pp, "/robot2/tracked_pose", dds::qos::defaults());
  auto scan1 = reader<msg::idl::LaserScan>(pp, "/robot1/scan", dds::qos::sensorData());
  auto map1 = reader<msg::idl::OccupancyGrid>(pp, "/robot1/map", dds::qos::map());
  auto cmd1 = dds::Writer<msg::idl::Twist>::create(pp, "/robot1/cmd_vel", dds::qos::defaults());
  auto cmd2 = dds::Writer<msg::idl::Twist>::create(pp, "/robot2/cmd_vel", dds::qos::defaults());
  ASSERT_TRUE(cmd1.ok() && cmd2.ok());
  ASSERT_FALSE(foreignWriter(pose1)) << "another process publishes /robot1/tracked_pose on test domain " << domain;
  const std::string dir = makeTempDir("cmdvel");
  Child world({PECMAN_WORLD_BIN, "--config", config(dir, kStart1), "--domain", domain}, dir + "/world.log");
  ASSERT_TRUE(world.started());
  ASSERT_TRUE(cmd1->waitForReaders(1, 20s).ok()) << world.log();
  ASSERT_TRUE(cmd2->waitForReaders(1, 20s).ok()) << world.log();
  ASSERT_TRUE(pose1.waitForWriters(1, 20s).ok());

  // Initial poses: world pose composed with T_i^-1, in "<robot>/map".
  const auto p1 = newest(pose1, 10s, copyPose);
  const auto p2 = newest(pose2, 10s, copyPose);
  ASSERT_TRUE(p1 && p2) << world.log();
  EXPECT_EQ(p1->frame, "robot1/map");
  EXPECT_EQ(p2->frame, "robot2/map");
  EXPECT_NEAR(p1->pose.x, 0.0, 1e-9);
  EXPECT_NEAR(p1->pose.y, 0.0, 1e-9);
  const Pose2 e2 = kT2.inverse().compose(kStart2);
  EXPECT_NEAR(p2->pose.x, e2.x, 1e-6);
  EXPECT_NEAR(p2->pose.y, e2.y, 1e-6);
  EXPECT_NEAR(p2->pose.yaw, e2.yaw, 1e-6);

  // The first scan, before anything moves: content vs. the box's geometry.
  const auto scan = newest(scan1, 10s, [](const msg::idl::LaserScan& m) {
    auto s = msg::fromDds(m);
    EXPECT_TRUE(s.ok());
    return *s;
  });
  ASSERT_TRUE(scan);
  EXPECT_EQ(scan->header.frame_id, "robot1/base_link");
  ASSERT_EQ(scan->value.ranges.size(), 360u);
  EXPECT_NEAR(scan->value.angle_min, -M_PI, 1e-6);
  EXPECT_NEAR(scan->value.angle_increment, 2 * M_PI / 360, 1e-6);
  EXPECT_DOUBLE_EQ(scan->value.range_max, 10.0);
  EXPECT_NEAR(scan->value.ranges[0], 3.0, 0.05);    // behind: wall x = 0
  EXPECT_NEAR(scan->value.ranges[90], 3.0, 0.05);   // right: wall y = 0
  EXPECT_TRUE(std::isinf(scan->value.ranges[180]));  // ahead: 17 m to x = 20, beyond range
  EXPECT_NEAR(scan->value.ranges[270], 7.0, 0.05);  // left: wall y = 10

  // Drive: robot1 0.5 m/s ahead, robot2 turns at 0.5 rad/s, for 3 s; then
  // stop. The first commands may be lost while the world's reader is still
  // discovering our writer (volatile QoS), so the speeds are measured from
  // the stamped poses during the motion, and the end state after it.
  std::vector<std::pair<double, PoseSample>> track1, track2;  // (stamp [s], pose)
  const auto stamped = [](const msg::idl::PoseStamped& m) {
    return std::pair{m.header.stamp.sec + 1e-9 * m.header.stamp.nanosec, copyPose(m)};
  };
  {
    Ticker tick(100ms);
    const auto a = msg::toTwistMsg({0.5, 0.0});
    const auto b = msg::toTwistMsg({0.0, 0.5});
    for (int k = 0; k < 30; ++k) {
      ASSERT_TRUE(cmd1->write(*a).ok());
      ASSERT_TRUE(cmd2->write(*b).ok());
      tick.wait();
      [[maybe_unused]] auto n1 = pose1.take([&](const auto& m, const dds::SampleInfo&) { track1.push_back(stamped(m)); });
      [[maybe_unused]] auto n2 = pose2.take([&](const auto& m, const dds::SampleInfo&) { track2.push_back(stamped(m)); });
    }
    ASSERT_TRUE(cmd1->write(*msg::toTwistMsg({0.0, 0.0})).ok());
    ASSERT_TRUE(cmd2->write(*msg::toTwistMsg({0.0, 0.0})).ok());
    for (int k = 0; k < 3; ++k) tick.wait();
  }
  // Speeds over the second half of the drive (the robots move by then).
  ASSERT_GT(track1.size(), 40u);
  ASSERT_GT(track2.size(), 40u);
  const auto& a0 = track1[track1.size() / 2];
  const auto& a1 = track1.back();
  EXPECT_NEAR((a1.second.pose.x - a0.second.pose.x) / (a1.first - a0.first), 0.5, 0.05) << world.log();
  const auto& b0 = track2[track2.size() / 2];
  const auto& b1 = track2.back();
  EXPECT_NEAR(core::Pose2::normalizeAngle(b1.second.pose.yaw - b0.second.pose.yaw) / (b1.first - b0.first), 0.5, 0.05);
  const auto q1 = newest(pose1, 5s, copyPose);
  const auto q2 = newest(pose2, 5s, copyPose);
  ASSERT_TRUE(q1 && q2);
  EXPECT_GT(q1->pose.x, 0.9);   // ~1.5 m if every command arrived
  EXPECT_LT(q1->pose.x, 1.6);
  EXPECT_NEAR(q1->pose.y, 0.0, 0.01);
  EXPECT_NEAR(q1->pose.yaw, 0.0, 0.01);
  EXPECT_NEAR(q2->pose.x, e2.x, 0.01);  // turned in place
  EXPECT_NEAR(q2->pose.y, e2.y, 0.01);
  const auto stopped = newest(pose1, 5s, copyPose);  // and it stays where it stopped
  ASSERT_TRUE(stopped);
  EXPECT_NEAR(stopped->pose.x, q1->pose.x, 1e-9);

  // Map: TL, "<robot>/map", walls where robot1 saw them (world (0, 3) is (-3, 0) in robot1/map).
  auto grid = newest(map1, 5s, [](const msg::idl::OccupancyGrid& m) {
    auto g = msg::fromDds(m);
    EXPECT_TRUE(g.ok());
    return *g;
  });
  ASSERT_TRUE(grid);
  EXPECT_EQ(grid->header.frame_id, "robot1/map");
  EXPECT_NEAR(grid->value.resolution, 0.05, 1e-6);
  EXPECT_TRUE(occupiedNear(grid->value, Vec2(-3.0, 0.0), 0.08));
  EXPECT_TRUE(occupiedNear(grid->value, Vec2(0.0, -3.0), 0.08));
  EXPECT_FALSE(occupiedNear(grid->value, Vec2(-1.5, 0.0), 0.5));  // free space between
  // A late joiner still gets robot2's map (TRANSIENT_LOCAL), with walls in
  // its rotated frame: the top wall at world (10, 10) that robot2 faces.
  auto map2 = reader<msg::idl::OccupancyGrid>(pp, "/robot2/map", dds::qos::map());
  auto grid2 = newest(map2, 10s, [](const msg::idl::OccupancyGrid& m) { return *msg::fromDds(m); });
  ASSERT_TRUE(grid2);
  EXPECT_EQ(grid2->header.frame_id, "robot2/map");
  EXPECT_TRUE(occupiedNear(grid2->value, kT2.inverse().apply(Vec2(10.0, 10.0)), 0.08));
  EXPECT_FALSE(occupiedNear(grid2->value, Vec2(10.0, 10.0), 0.3));  // not in world coordinates

  // QoS: a reliable reader does not match the best-effort scan, a
  // transient-local reader does not match the volatile pose.
  auto reliable_scan = reader<msg::idl::LaserScan>(pp, "/robot1/scan", dds::qos::defaults());
  EXPECT_FALSE(reliable_scan.waitForWriters(1, 1500ms).ok());
  auto st = reliable_scan.endpoint().status();
  ASSERT_TRUE(st.ok());
  EXPECT_GE(st->incompatible_qos, 1u);
  EXPECT_STREQ(dds::qosPolicyName(st->last_incompatible_policy), "RELIABILITY");
  auto latched_pose = reader<msg::idl::PoseStamped>(pp, "/robot1/tracked_pose", dds::qos::map());
  EXPECT_FALSE(latched_pose.waitForWriters(1, 1500ms).ok());
  st = latched_pose.endpoint().status();
  ASSERT_TRUE(st.ok());
  EXPECT_STREQ(dds::qosPolicyName(st->last_incompatible_policy), "DURABILITY");

  world.signal(SIGINT);
  EXPECT_EQ(world.waitExit(5s), 0) << world.log();
}

TEST(WorldCmdVel, WallRefusesMotionRecordedAndCleanShutdownOnSigterm) {
  const std::string domain = childDomain();
  Participant P = Participant::make();
  auto pose1 = reader<msg::idl::PoseStamped>(P.pp, "/robot1/tracked_pose", dds::qos::defaults());
  auto cmd1 = dds::Writer<msg::idl::Twist>::create(P.pp, "/robot1/cmd_vel", dds::qos::defaults());
  ASSERT_TRUE(cmd1.ok());
  ASSERT_FALSE(foreignWriter(pose1)) << "another process publishes /robot1/tracked_pose on test domain " << domain;
  const std::string dir = makeTempDir("wall");
  const Pose2 start{3.0, 6.0, 0.0};  // 3 m before the inner wall x = 6
  Child world({PECMAN_WORLD_BIN, "--config", config(dir, start), "--domain", domain, "--record", dir + "/rec"},
              dir + "/world.log");
  ASSERT_TRUE(cmd1->waitForReaders(1, 20s).ok()) << world.log();
  ASSERT_TRUE(newest(pose1, 10s, copyPose));
  // 1 m/s towards the wall until the robot has stood at it for 1.5 s.
  {
    Ticker tick(100ms);
    const auto go = msg::toTwistMsg({1.0, 0.0});
    int at_wall = 0;
    for (int k = 0; k < 100 && at_wall < 15; ++k) {
      ASSERT_TRUE(cmd1->write(*go).ok());
      tick.wait();
      const auto now = newest(pose1, 1s, copyPose);
      if (now && now->pose.x > 2.45) ++at_wall;
    }
    EXPECT_EQ(at_wall, 15) << world.log();
    ASSERT_TRUE(cmd1->write(*msg::toTwistMsg({0.0, 0.0})).ok());
  }
  const auto p = newest(pose1, 5s, copyPose);
  ASSERT_TRUE(p);
  // robot1/map = world shifted by (-3, -3): the wall is at x = 3, the robot stops 0.5 m before it.
  EXPECT_LE(p->pose.x, 2.5 + 1e-9);
  EXPECT_GT(p->pose.x, 2.45);

  const auto t0 = std::chrono::steady_clock::now();
  world.signal(SIGTERM);
  const auto rc = world.waitExit(3s);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(rc.has_value()) << "no exit within 3 s\n" << world.log();
  EXPECT_EQ(*rc, 0) << world.log();
  EXPECT_LT(secs, 1.0) << "shutdown took " << secs << " s";
  const std::string log = world.log();
  EXPECT_NE(log.find("collision: robot1 with wall"), std::string::npos) << log;

  const auto summary = nlohmann::json::parse(readFile(dir + "/rec/world-summary.json"));
  ASSERT_EQ(summary["robots"].size(), 2u);
  const auto& r1 = summary["robots"][0];
  EXPECT_EQ(r1["name"], "robot1");
  EXPECT_EQ(r1["wall_collisions"], 1);
  EXPECT_GT(r1["wall_blocked_steps"].get<int>(), 100);
  EXPECT_NEAR(r1["distance_m"].get<double>(), 2.5, 0.05);
  EXPECT_EQ(r1["reached_goal"], false);  // the goal (8, 6) lies behind the wall
  EXPECT_GT(r1["cmd_vel_received"].get<int>(), 20);
  EXPECT_EQ(summary["exit"], "signal");
  const std::string collisions = readFile(dir + "/rec/collisions.csv");
  EXPECT_NE(collisions.find(",robot1,wall,,5.5"), std::string::npos) << collisions;
  const std::string poses = readFile(dir + "/rec/poses.csv");
  EXPECT_NE(poses.find("robot2"), std::string::npos);
  EXPECT_GT(std::count(poses.begin(), poses.end(), '\n'), 60);  // 2 robots x 10 Hz x > 3 s
  EXPECT_FALSE(readFile(dir + "/rec/walls.txt").empty());
}

TEST(WorldCmdVel, BadConfigExitsWithStatus2NamingTheKey) {
  const std::string dir = makeTempDir("bad");
  writeFile(dir + "/world.yaml", "world: {scenario: building}\nrobots: [{name: robot1, drive: teleport}]\n");
  Child world({PECMAN_WORLD_BIN, "--config", dir + "/world.yaml"}, dir + "/world.log");
  EXPECT_EQ(world.waitExit(10s), 2);
  EXPECT_NE(world.log().find("robots[0].drive: expected one of cmd_vel, can, got 'teleport'"), std::string::npos)
      << world.log();
}

}  // namespace
}  // namespace pecman::worldtest
