#include "shared/msg/convert_nav.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace pecman::msg {
namespace {

const Header kMapHeader{RosTime{100, 5}, "map"};

core::OccupancyGrid smallGrid() {
  core::OccupancyGrid g;
  g.width = 4;
  g.height = 3;
  g.resolution = 0.05;
  g.origin = core::Pose2{-1.5, 2.25, 0.3};
  for (int i = 0; i < 12; ++i) g.data.push_back(static_cast<std::int8_t>(i % 3 == 0 ? -1 : i * 8));
  return g;
}

Sample<idl::OccupancyGrid> gridMsg(const core::OccupancyGrid& g) {
  auto s = toOccupancyGridMsg(g, kMapHeader);
  EXPECT_TRUE(s.ok()) << s.error().message;
  return std::move(s).value();
}

TEST(OccupancyGrid, RoundTrip) {
  const core::OccupancyGrid g = smallGrid();
  auto s = gridMsg(g);
  EXPECT_EQ(s->info.map_load_time.sec, 100);
  EXPECT_FLOAT_EQ(s->info.resolution, 0.05f);
  auto back = fromDds(*s);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->header, kMapHeader);
  EXPECT_EQ(back->value.width, 4u);
  EXPECT_EQ(back->value.height, 3u);
  EXPECT_NEAR(back->value.resolution, 0.05, 1e-8);  // float32 on the wire
  EXPECT_NEAR(back->value.origin.x, -1.5, 1e-12);
  EXPECT_NEAR(back->value.origin.y, 2.25, 1e-12);
  EXPECT_NEAR(back->value.origin.yaw, 0.3, 1e-12);
  EXPECT_EQ(back->value.data, g.data);
}

TEST(OccupancyGrid, RejectsDataSizeMismatch) {
  auto s = gridMsg(smallGrid());
  s->info.height = 4;  // 16 cells expected, 12 present
  auto r = fromDds(*s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "OccupancyGrid: data has 12 cells but width*height = 16");
}

TEST(OccupancyGrid, WidthTimesHeightIsComputedIn64Bits) {
  auto s = gridMsg(smallGrid());
  s->info.width = 65536;
  s->info.height = 65536;  // 2^32 wraps to 0 in 32 bits
  DecodeLimits lim;
  lim.max_grid_cells = std::uint64_t{1} << 40;
  auto r = fromDds(*s, lim);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "OccupancyGrid: data has 12 cells but width*height = 4294967296");
}

TEST(OccupancyGrid, RejectsGridAboveCellLimit) {
  auto s = gridMsg(smallGrid());
  DecodeLimits lim;
  lim.max_grid_cells = 11;
  auto r = fromDds(*s, lim);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "OccupancyGrid: info.width*info.height = 4*3 = 12 cells exceeds the limit 11");
  lim.max_grid_cells = 12;
  EXPECT_TRUE(fromDds(*s, lim).ok());
}

TEST(OccupancyGrid, RejectsAbsurdResolution) {
  auto s = gridMsg(smallGrid());
  for (float bad : {0.0f, -0.05f, 1e-5f, 1000.0f, std::nanf(""), INFINITY}) {
    s->info.resolution = bad;
    auto r = fromDds(*s);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.error().message.find("info.resolution"), std::string::npos) << r.error().message;
  }
}

TEST(OccupancyGrid, RejectsCellOutsideRange) {
  auto s = gridMsg(smallGrid());
  s->data._buffer[5] = -7;
  auto r = fromDds(*s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "OccupancyGrid: data[5] = -7 (must be -1 unknown or 0..100)");
  s->data._buffer[5] = 101;
  EXPECT_FALSE(fromDds(*s).ok());
}

TEST(OccupancyGrid, RejectsBadOrigin) {
  auto s = gridMsg(smallGrid());
  s->info.origin.orientation = idl::Quaternion{0, 0, 0, 0};
  auto r = fromDds(*s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "OccupancyGrid: info.origin.orientation is not normalisable (norm 0)");
  s->info.origin.orientation.w = 1.0;
  s->info.origin.position.x = std::nan("");
  r = fromDds(*s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "OccupancyGrid: info.origin.position.x is nan (must be finite)");
}

TEST(OccupancyGrid, OutgoingValidation) {
  core::OccupancyGrid g = smallGrid();
  g.data.pop_back();
  auto r = toOccupancyGridMsg(g, kMapHeader);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "OccupancyGrid: data has 11 cells but width*height = 12");
  g = smallGrid();
  g.resolution = 0.0;
  EXPECT_FALSE(toOccupancyGridMsg(g, kMapHeader).ok());
  g = smallGrid();
  g.origin.yaw = INFINITY;
  EXPECT_FALSE(toOccupancyGridMsg(g, kMapHeader).ok());
}

TEST(OccupancyGrid, EmptyGridIsValid) {
  core::OccupancyGrid g;
  g.width = 0;
  g.height = 0;
  auto s = toOccupancyGridMsg(g, kMapHeader);
  ASSERT_TRUE(s.ok());
  auto back = fromDds(**s);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_TRUE(back->value.data.empty());
}

TEST(PoseStamped, RoundTrip) {
  const core::Pose2 p{3.5, -2.0, -2.5};
  auto s = toPoseStampedMsg(p, Header{RosTime{1, 2}, "map"});
  ASSERT_TRUE(s.ok());
  EXPECT_DOUBLE_EQ((*s)->pose.orientation.x, 0.0);
  auto back = fromDds(**s);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->header.frame_id, "map");
  EXPECT_DOUBLE_EQ(back->value.x, 3.5);
  EXPECT_DOUBLE_EQ(back->value.y, -2.0);
  EXPECT_NEAR(back->value.yaw, -2.5, 1e-12);
}

TEST(PoseStamped, RejectsUnsetOrientation) {
  auto s = toPoseStampedMsg(core::Pose2{}, Header{RosTime{}, "map"});
  ASSERT_TRUE(s.ok());
  (*s)->pose.orientation = idl::Quaternion{0, 0, 0, 0};
  auto r = fromDds(**s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "PoseStamped: pose.orientation is not normalisable (norm 0)");
}

TEST(PoseStamped, RejectsNaNPosition) {
  auto s = toPoseStampedMsg(core::Pose2{}, Header{RosTime{}, "map"});
  ASSERT_TRUE(s.ok());
  (*s)->pose.position.y = std::nan("");
  auto r = fromDds(**s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "PoseStamped: pose.position.y is nan (must be finite)");
  EXPECT_FALSE(toPoseStampedMsg(core::Pose2{std::nan(""), 0, 0}, Header{}).ok());
}

TEST(Path, RoundTripWithFrameAndHeadings) {
  const std::vector<core::Vec2> pts = {{0, 0}, {1, 0}, {1, 2}, {1, 2}, {-3, 2}};
  auto s = toPathMsg(pts, Header{RosTime{7, 8}, "map"});
  ASSERT_TRUE(s.ok()) << s.error().message;
  ASSERT_EQ((*s)->poses._length, 5u);
  EXPECT_STREQ((*s)->poses._buffer[2].header.frame_id, "map");
  EXPECT_EQ((*s)->poses._buffer[2].header.stamp.sec, 7);
  auto yaw = [&](std::uint32_t i) { return *yawFromQuaternion((*s)->poses._buffer[i].pose.orientation, "P", "q"); };
  EXPECT_NEAR(yaw(0), 0.0, 1e-12);
  EXPECT_NEAR(yaw(1), M_PI / 2, 1e-12);
  EXPECT_NEAR(yaw(2), M_PI / 2, 1e-12);  // repeated point keeps the heading
  EXPECT_NEAR(std::fabs(yaw(3)), M_PI, 1e-12);
  EXPECT_NEAR(std::fabs(yaw(4)), M_PI, 1e-12);  // last keeps the previous
  auto back = fromDds(**s);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->header.frame_id, "map");
  ASSERT_EQ(back->value.size(), pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) EXPECT_EQ(back->value[i], pts[i]);
}

TEST(Path, EmptyPath) {
  auto s = toPathMsg({}, Header{RosTime{}, "map"});
  ASSERT_TRUE(s.ok());
  auto back = fromDds(**s);
  ASSERT_TRUE(back.ok());
  EXPECT_TRUE(back->value.empty());
}

TEST(Path, RejectsNaNPoseNamingTheIndex) {
  const std::vector<core::Vec2> pts = {{0, 0}, {1, 0}, {2, 0}, {3, 0}};
  auto s = toPathMsg(pts, Header{RosTime{}, "map"});
  ASSERT_TRUE(s.ok());
  (*s)->poses._buffer[3].pose.position.x = std::nan("");
  auto r = fromDds(**s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "Path: poses[3].pose.position.x is nan (must be finite)");
  const std::vector<core::Vec2> bad = {{0, 0}, {INFINITY, 0}};
  auto out = toPathMsg(bad, Header{});
  ASSERT_FALSE(out.ok());
  EXPECT_NE(out.error().message.find("point 1"), std::string::npos);
}

TEST(Path, RejectsTooManyPoses) {
  const std::vector<core::Vec2> pts(10, core::Vec2(1, 1));
  auto s = toPathMsg(pts, Header{});
  ASSERT_TRUE(s.ok());
  DecodeLimits lim;
  lim.max_path_poses = 9;
  auto r = fromDds(**s, lim);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "Path: poses has 10 elements, limit 9");
}

TEST(Twist, RoundTrip) {
  auto s = toTwistMsg(core::Twist2{0.7, -0.4});
  ASSERT_TRUE(s.ok());
  EXPECT_DOUBLE_EQ((*s)->linear.x, 0.7);
  EXPECT_DOUBLE_EQ((*s)->angular.z, -0.4);
  auto back = fromDds(**s);
  ASSERT_TRUE(back.ok());
  EXPECT_DOUBLE_EQ(back->v, 0.7);
  EXPECT_DOUBLE_EQ(back->w, -0.4);
}

TEST(Twist, RejectsNonFiniteAnyComponentAndOverSpeed) {
  idl::Twist t{};
  t.linear.y = std::nan("");
  auto r = fromDds(t);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "Twist: linear.y is nan (must be finite)");
  t = idl::Twist{};
  t.angular.z = 1000.0;
  r = fromDds(t);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "Twist: angular.z = 1000 exceeds the limit +-100");
  EXPECT_FALSE(toTwistMsg(core::Twist2{INFINITY, 0}).ok());
}

TEST(Bool, RoundTrip) {
  EXPECT_TRUE(fromDds(*toBoolMsg(true)));
  EXPECT_FALSE(fromDds(*toBoolMsg(false)));
}

}  // namespace
}  // namespace pecman::msg
