// DDS sample -> slot conversions (validation, no allocation within the
// reserved capacity) and the preallocated outgoing samples.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <thread>
#include <vector>

#include "onboard/app/convert.hpp"
#include "onboard/app/mailbox.hpp"
#include "shared/msg/convert_fleet.hpp"
#include "shared/msg/convert_nav.hpp"
#include "shared/msg/convert_sensor.hpp"
#include "tests/unit/perception/alloc_counter.hpp"

namespace pecman::onboard::app {
namespace {

msg::Header hdr(const char* frame) { return msg::Header{msg::RosTime{1, 2}, frame}; }

TEST(AppConvert, PlanIntoReservedSlotWithoutAllocating) {
  std::vector<core::Vec2> pts{{0, 0}, {1, 0}, {2, 0.5}};
  auto m = msg::toPathMsg(pts, hdr("robot1/map"));
  ASSERT_TRUE(m.ok());
  std::vector<core::Vec2> out;
  out.reserve(8);
  testing_alloc::reset();
  testing_alloc::start();
  auto r = planFromDds(m->get(), "robot1/map", out);
  testing_alloc::stop();
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(testing_alloc::count(), 0);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_DOUBLE_EQ(out[2].y(), 0.5);
}

TEST(AppConvert, PlanErrors) {
  std::vector<core::Vec2> pts(5, core::Vec2(1, 1));
  auto m = msg::toPathMsg(pts, hdr("map"));
  ASSERT_TRUE(m.ok());
  std::vector<core::Vec2> out;
  out.reserve(4);
  auto wrong_frame = planFromDds(m->get(), "robot1/map", out);
  ASSERT_FALSE(wrong_frame.ok());
  EXPECT_EQ(wrong_frame.error().message, "Path: header.frame_id = 'map', expected 'robot1/map'");
  auto too_long = planFromDds(m->get(), "map", out);
  ASSERT_FALSE(too_long.ok());
  EXPECT_NE(too_long.error().message.find("poses has 5 elements, limit 4 (follower.path_capacity)"), std::string::npos);
  out.reserve(8);
  m->get().poses._buffer[3].pose.position.x = NAN;
  auto nan = planFromDds(m->get(), "map", out);
  ASSERT_FALSE(nan.ok());
  EXPECT_NE(nan.error().message.find("poses[3].pose.position"), std::string::npos);
}

TEST(AppConvert, ScanCopiesRangesAndValidates) {
  core::LaserScan s;
  s.angle_min = -1.0;
  s.angle_increment = 0.5;
  s.range_min = 0.1;
  s.range_max = 10.0;
  s.ranges = {1.0f, INFINITY, 2.5f, NAN, 3.0f};
  auto m = msg::toLaserScanMsg(s, hdr("robot1/base_link"));
  ASSERT_TRUE(m.ok());
  core::LaserScan out;
  out.ranges.reserve(16);
  testing_alloc::reset();
  testing_alloc::start();
  auto r = scanFromDds(m->get(), "robot1/base_link", out);
  testing_alloc::stop();
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(testing_alloc::count(), 0);
  ASSERT_EQ(out.ranges.size(), 5u);
  EXPECT_FLOAT_EQ(out.ranges[2], 2.5f);
  EXPECT_TRUE(std::isnan(out.ranges[3]));
  EXPECT_DOUBLE_EQ(out.angle_increment, 0.5);
  core::LaserScan small;
  small.ranges.reserve(4);
  EXPECT_NE(scanFromDds(m->get(), "robot1/base_link", small).error().message.find("perception.max_scan_ranges"), std::string::npos);
  m->get().range_max = 0.05f;
  EXPECT_NE(scanFromDds(m->get(), "robot1/base_link", out).error().message.find("range_min/range_max"), std::string::npos);
}

TEST(AppConvert, PoseAndCoord) {
  auto pm = msg::toPoseStampedMsg(core::Pose2{1.0, 2.0, 0.5}, hdr("robot1/map"));
  ASSERT_TRUE(pm.ok());
  auto p = poseFromDds(pm->get(), "robot1/map");
  ASSERT_TRUE(p.ok());
  EXPECT_NEAR(p->yaw, 0.5, 1e-12);
  EXPECT_FALSE(poseFromDds(pm->get(), "robot2/map").ok());

  msg::RobotCommand rc{"robot1", core::CoordCommand{core::CoordMode::kFlee, core::Vec2(3, 4), 0.3, 2}};
  auto cm = msg::toCoordCommandMsg(rc, hdr("robot1/map"));
  ASSERT_TRUE(cm.ok());
  auto c = coordFromDds(cm->get(), "robot1", "robot1/map");
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->mode, core::CoordMode::kFlee);
  EXPECT_DOUBLE_EQ(c->target.y(), 4.0);
  EXPECT_EQ(c->king, 2);
  auto other = coordFromDds(cm->get(), "robot2", "robot1/map");
  ASSERT_FALSE(other.ok());
  EXPECT_EQ(other.error().message, "CoordCommand: robot = 'robot1', this is 'robot2'");
  cm->get().mode = 9;
  EXPECT_NE(coordFromDds(cm->get(), "robot1", "robot1/map").error().message.find("mode = 9"), std::string::npos);
}

TEST(AppConvert, OutgoingSamplesAreRewrittenInPlace) {
  ObstacleMsg om(2, "robot1/map");
  std::vector<core::TrackedObstacle> obs(3);
  for (std::uint32_t i = 0; i < 3; ++i) obs[i].id = i + 10;
  testing_alloc::reset();
  testing_alloc::start();
  const auto& m = om.fill(obs, msg::RosTime{5, 6});
  testing_alloc::stop();
  EXPECT_EQ(testing_alloc::count(), 0);
  EXPECT_EQ(m.obstacles._length, 2u);  // capacity
  EXPECT_EQ(m.obstacles._buffer[1].id, 11u);
  EXPECT_STREQ(m.header.frame_id, "robot1/map");
  auto back = msg::fromDds(m);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->value.size(), 2u);

  EstopStateMsg em("");
  EStopState st;
  st.active = true;
  st.reasons = kReasonCentralLost | kReasonPlanStale;
  std::snprintf(st.text.data(), st.text.size(), "e-stop at t=1.000: central heartbeat lost");
  const auto& e = em.fill(st, msg::RosTime{1, 0});
  auto eb = msg::fromDds(e);
  ASSERT_TRUE(eb.ok()) << eb.error().message;
  EXPECT_TRUE(eb->value.active);
  EXPECT_EQ(eb->value.reasons, 3u);
  EXPECT_EQ(eb->value.reason, "e-stop at t=1.000: central heartbeat lost");

  HeartbeatMsg hm("robot1");
  auto hb = msg::fromDds(hm.fill(41, 2, msg::RosTime{1, 0}));
  ASSERT_TRUE(hb.ok());
  EXPECT_EQ(hb->value.sender, "robot1");
  EXPECT_EQ(hb->value.seq, 41u);
  EXPECT_EQ(hb->value.state, msg::HeartbeatState::kEstop);
}

TEST(AppMailbox, LatestWinsAndFreshness) {
  Mailbox<int> mb(0);
  EXPECT_FALSE(mb.refresh());
  EXPECT_EQ(mb.front(), 0);
  mb.back() = 1;
  mb.publish();
  mb.back() = 2;
  mb.publish();
  EXPECT_TRUE(mb.refresh());
  EXPECT_EQ(mb.front(), 2);
  EXPECT_FALSE(mb.refresh());
  EXPECT_EQ(mb.front(), 2);
  EXPECT_EQ(mb.published(), 2u);
}

// Writer thread publishes (seq, seq*3) pairs; the reader must never see a
// torn pair or a sequence going backwards.
TEST(AppMailbox, TwoThreadsNeverTearOrGoBack) {
  struct Pair {
    std::uint64_t a = 0, b = 0;
  };
  Mailbox<Pair> mb;
  constexpr std::uint64_t kN = 200000;
  std::thread w([&] {
    for (std::uint64_t i = 1; i <= kN; ++i) {
      mb.back() = Pair{i, 3 * i};
      mb.publish();
    }
  });
  std::uint64_t last = 0, seen = 0;
  while (last < kN) {
    if (!mb.refresh()) continue;
    const Pair& p = mb.front();
    ASSERT_EQ(p.b, 3 * p.a);
    ASSERT_GT(p.a, last);
    last = p.a;
    ++seen;
  }
  w.join();
  EXPECT_GT(seen, 0u);
}

}  // namespace
}  // namespace pecman::onboard::app
