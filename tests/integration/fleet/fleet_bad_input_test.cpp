// Bad input to a running FleetServer (in-process, its own DDS domain):
// malformed and huge OccupancyGrids, NaN poses, unknown frames, malformed
// goals, goals inside walls, samples for robots not in the config. Each is
// rejected with a logged error, the server keeps running, and nothing else
// is lost: good samples before and after still work.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "central/fleet/server.hpp"
#include "central/mapping/testing/synthetic_grid.hpp"
#include "shared/msg/convert_fleet.hpp"
#include "shared/msg/convert_nav.hpp"
#include "shared/msg/dds/testing/test_domain.hpp"

namespace pecman::fleet {
namespace {

using namespace std::chrono_literals;

/// Waits (bounded) until pred() holds; the server works on other threads.
template <class Pred>
bool eventually(Pred pred, std::chrono::seconds timeout = 10s) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!pred()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(10ms);
  }
  return true;
}

/// The value of a Result that must be ok (a failure throws out of std::get,
/// which gtest reports).
template <class T>
T must(core::Result<T> r) {
  EXPECT_TRUE(r.ok()) << r.error().message;
  return std::move(r).value();
}

class FleetBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    auto cfg = parseConfig(R"(
planning: {bounds: [0, 0, 20, 20], planner: {iterations: 1500}}
ingest: {max_grid_cells: 20000}
rates: {markers_hz: 0, plan_republish_s: 0.1}
timeouts: {pose_lost_s: 0.3, lost_obstacle_s: 1.0}
robots:
  - {name: robot1, goal: [15, 15]}
  - {name: robot2, transform: {x: 1, y: 1, yaw: 0}}
)",
                           "test.yaml");
    ASSERT_TRUE(cfg.ok()) << cfg.error().message;
    auto opts = dds::testing::testParticipantOptions();
    ASSERT_TRUE(opts.ok());
    ServerOptions so;
    so.participant = *opts;
    auto s = FleetServer::create(std::move(*cfg), so);
    ASSERT_TRUE(s.ok()) << s.error().message;
    server_ = std::move(*s);
    ASSERT_TRUE(server_->start().ok());
    auto pp = dds::Participant::create(*opts);
    ASSERT_TRUE(pp.ok());
    pp_.emplace(std::move(*pp));
    pose_.emplace(must(dds::Writer<msg::idl::PoseStamped>::create(*pp_, "/robot1/tracked_pose", dds::qos::defaults())));
    map_.emplace(must(dds::Writer<msg::idl::OccupancyGrid>::create(*pp_, "/robot1/map", dds::qos::map())));
    goal_.emplace(must(dds::Writer<msg::idl::PoseStamped>::create(*pp_, "/robot1/goal_pose", dds::qos::defaults())));
    obstacles_.emplace(must(dds::Writer<msg::idl::ObstacleArray>::create(*pp_, "/robot1/obstacles", dds::qos::obstacles())));
    plan_.emplace(must(dds::Reader<msg::idl::Path>::create(*pp_, "/robot1/plan", dds::qos::plan())));
    for (const dds::Endpoint* e : {&pose_->endpoint(), &map_->endpoint(), &goal_->endpoint(), &obstacles_->endpoint()}) {
      ASSERT_TRUE(e->waitForMatched(1, 10s).ok()) << e->topicName();
    }
  }
  void TearDown() override {
    if (server_) {
      server_->requestStop();
      server_->join();
    }
  }

  msg::Header header(const char* frame = "robot1/map") const { return msg::Header{msg::RosTime{1'700'000'000, 0}, frame}; }
  void sendPose(double x, double y, const char* frame = "robot1/map") {
    auto s = msg::toPoseStampedMsg(core::Pose2{x, y, 0.0}, header(frame));
    ASSERT_TRUE(s.ok());
    ASSERT_TRUE(pose_->write(*s).ok());
  }
  void sendGoal(double x, double y, const char* frame = "map") {
    auto s = msg::toPoseStampedMsg(core::Pose2{x, y, 0.0}, header(frame));
    ASSERT_TRUE(s.ok());
    ASSERT_TRUE(goal_->write(*s).ok());
  }
  std::uint64_t rejected() const { return server_->counters().rejected.load(); }
  /// A fresh plan (non-empty) for robot1 arrives.
  bool planArrives() {
    for (int i = 0; i < 50; ++i) {
      sendPose(3.0, 3.0);
      auto d = plan_->waitForData(200ms);
      if (!d.ok() || !*d) continue;
      auto s = plan_->takeOne();
      if (s.ok() && *s && (*s)->get().poses._length >= 2) return true;
    }
    return false;
  }

  std::unique_ptr<FleetServer> server_;
  std::optional<dds::Participant> pp_;
  std::optional<dds::Writer<msg::idl::PoseStamped>> pose_, goal_;
  std::optional<dds::Writer<msg::idl::OccupancyGrid>> map_;
  std::optional<dds::Writer<msg::idl::ObstacleArray>> obstacles_;
  std::optional<dds::Reader<msg::idl::Path>> plan_;
};

TEST_F(FleetBadInput, NanAndUnnormalisablePosesAreRejectedAndGoodOnesStillWork) {
  ASSERT_TRUE(planArrives());
  const std::uint64_t poses = server_->counters().poses.load();
  auto s = msg::toPoseStampedMsg(core::Pose2{1.0, 1.0, 0.0}, header());
  ASSERT_TRUE(s.ok());
  s->get().pose.position.x = std::nan("");
  ASSERT_TRUE(pose_->write(*s).ok());
  auto z = msg::toPoseStampedMsg(core::Pose2{1.0, 1.0, 0.0}, header());
  z->get().pose.orientation = msg::idl::Quaternion{0.0, 0.0, 0.0, 0.0};  // "w never set"
  ASSERT_TRUE(pose_->write(*z).ok());
  sendPose(1.0, 1.0, "odom");  // a frame the server does not know
  EXPECT_TRUE(eventually([&] { return rejected() >= 3; })) << rejected();
  EXPECT_EQ(server_->counters().poses.load(), poses);
  const core::Pose2 last = server_->state().poseSnapshot(0).pose;
  EXPECT_TRUE(std::isfinite(last.x));
  EXPECT_TRUE(planArrives());
}

TEST_F(FleetBadInput, MalformedAndHugeGridsAreRejectedAndAGoodOneIsIngested) {
  core::OccupancyGrid g = mapping::testing::makeGrid(100, 100, 0.1, 0);
  mapping::testing::drawLine(g, 10, 50, 90, 50, 1);
  auto bad = msg::toOccupancyGridMsg(g, header());
  ASSERT_TRUE(bad.ok());
  bad->get().info.width = 101;  // data no longer matches width * height
  ASSERT_TRUE(map_->write(*bad).ok());
  EXPECT_TRUE(eventually([&] { return rejected() >= 1; }));
  const core::OccupancyGrid huge = mapping::testing::makeGrid(200, 200, 0.1, 0);  // 40000 > max_grid_cells
  auto hs = msg::toOccupancyGridMsg(huge, header());
  ASSERT_TRUE(hs.ok());
  ASSERT_TRUE(map_->write(*hs).ok());
  EXPECT_TRUE(eventually([&] { return rejected() >= 2; }));
  auto wrong_frame = msg::toOccupancyGridMsg(g, header("robot2/map"));
  ASSERT_TRUE(map_->write(*wrong_frame).ok());
  EXPECT_TRUE(eventually([&] { return rejected() >= 3; }));
  EXPECT_EQ(server_->deltaLog().size(), 0u);
  auto good = msg::toOccupancyGridMsg(g, header());
  ASSERT_TRUE(map_->write(*good).ok());
  EXPECT_TRUE(eventually([&] { return server_->deltaLog().size() == 1; }));
  EXPECT_TRUE(planArrives());
}

TEST_F(FleetBadInput, MalformedGoalsAndGoalsInsideWallsKeepThePreviousGoal) {
  // A wall along y = 5.05 (x 1..9) becomes known first.
  core::OccupancyGrid g = mapping::testing::makeGrid(100, 100, 0.1, 0);
  mapping::testing::drawLine(g, 10, 50, 90, 50, 1);
  ASSERT_TRUE(map_->write(*msg::toOccupancyGridMsg(g, header())).ok());
  ASSERT_TRUE(eventually([&] { return server_->deltaLog().size() == 1; }));
  ASSERT_TRUE(planArrives());
  const auto planned = [&] { return server_->state().snapshot(0).planned_goal; };
  ASSERT_TRUE(eventually([&] { return planned().has_value(); }));
  EXPECT_EQ(*planned(), core::Vec2(15, 15));

  auto nan_goal = msg::toPoseStampedMsg(core::Pose2{1.0, 1.0, 0.0}, header("map"));
  nan_goal->get().pose.position.y = std::nan("");
  ASSERT_TRUE(goal_->write(*nan_goal).ok());
  sendGoal(4.0, 4.0, "robot2/map");  // another robot's frame
  EXPECT_TRUE(eventually([&] { return server_->counters().goal_errors.load() >= 2; }));
  sendGoal(5.0, 5.05);  // inside the wall
  EXPECT_TRUE(eventually([&] { return server_->counters().goal_errors.load() >= 3; }));
  sendGoal(50.0, 5.0);  // outside the planning bounds
  EXPECT_TRUE(eventually([&] { return server_->counters().goal_errors.load() >= 4; }));
  EXPECT_TRUE(planArrives());
  EXPECT_EQ(*planned(), core::Vec2(15, 15));  // nothing replaced the accepted goal

  sendGoal(4.0, 12.0);  // a good one is taken
  EXPECT_TRUE(eventually([&] { return planned() && *planned() == core::Vec2(4, 12); }));
}

TEST_F(FleetBadInput, BadObstaclesAreRejected) {
  std::vector<core::TrackedObstacle> obs = {{1, core::Vec2(5, 5), core::Vec2(0, 0), 0.3}};
  auto s = msg::toObstacleArrayMsg(obs, header());
  ASSERT_TRUE(s.ok());
  s->get().obstacles._buffer[0].radius = -1.0;
  ASSERT_TRUE(obstacles_->write(*s).ok());
  EXPECT_TRUE(eventually([&] { return rejected() >= 1; }));
  EXPECT_EQ(server_->counters().obstacles.load(), 0u);
  auto good = msg::toObstacleArrayMsg(obs, header());
  ASSERT_TRUE(obstacles_->write(*good).ok());
  EXPECT_TRUE(eventually([&] { return server_->counters().obstacles.load() == 1; }));
  EXPECT_EQ(server_->state().snapshot(0).obstacles.size(), 1u);
}

TEST_F(FleetBadInput, RobotsNotInTheConfigAreNotSubscribed) {
  auto w = dds::Writer<msg::idl::PoseStamped>::create(*pp_, "/robot9/tracked_pose", dds::qos::defaults());
  ASSERT_TRUE(w.ok());
  // The server's /robot1 readers matched this participant within moments
  // (SetUp); nobody ever reads /robot9/tracked_pose.
  EXPECT_FALSE(w->waitForReaders(1, 1s).ok());
  ASSERT_TRUE(w->write(*msg::toPoseStampedMsg(core::Pose2{1, 1, 0}, header("robot9/map"))).ok());
  EXPECT_EQ(server_->counters().poses.load(), 0u);
}

// Lost-robot handling end to end: when its poses stop, a robot's plan is no
// longer published (after pose_lost_s); when they return, planning resumes.
TEST_F(FleetBadInput, ALostRobotsPlanStopsAndResumesWithItsPoses) {
  ASSERT_TRUE(planArrives());
  const auto published = [&] { return server_->counters().plans_published.load(); };
  // No poses from here on: lost after 0.3 s. Wait (bounded) until no plan
  // was published for 0.4 s (a live robot gets one every 0.1 s)...
  std::uint64_t before = published();
  const bool quiet = eventually([&] {
    const std::uint64_t n = published();
    std::this_thread::sleep_for(400ms);
    const bool still = published() == n;
    before = published();
    return still;
  });
  ASSERT_TRUE(quiet) << "plans kept coming for a robot without poses";
  // The server's heartbeat says DEGRADED while a robot is lost.
  auto hb = must(dds::Reader<msg::idl::Heartbeat>::create(*pp_, "/central/heartbeat", dds::qos::heartbeat()));
  const auto heartbeatState = [&] {
    std::optional<msg::HeartbeatState> st;
    for (int i = 0; i < 40 && !st; ++i) {
      auto d = hb.waitForData(100ms);
      if (!d.ok() || !*d) continue;
      auto s = hb.takeOne();
      if (!s.ok() || !*s) continue;
      auto m = msg::fromDds((*s)->get());
      if (m) st = m->value.state;
    }
    return st;
  };
  EXPECT_TRUE(eventually([&] { return heartbeatState() == msg::HeartbeatState::kDegraded; }, 3s));
  // ...and it stays quiet.
  std::this_thread::sleep_for(500ms);
  EXPECT_EQ(published(), before) << "plans were published for a lost robot";
  while (plan_->takeOne().value()) {
  }
  auto late = plan_->waitForData(100ms);
  ASSERT_TRUE(late.ok());
  EXPECT_FALSE(*late);
  EXPECT_TRUE(planArrives());  // poses again: resumed
  EXPECT_GT(published(), before);
  sendPose(3.0, 3.0);
  EXPECT_TRUE(eventually([&] {
    sendPose(3.0, 3.0);
    return heartbeatState() == msg::HeartbeatState::kOk;
  }));
}

}  // namespace
}  // namespace pecman::fleet
