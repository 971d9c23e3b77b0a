#include "tests/integration/msg/message_cases.hpp"

#include <cmath>
#include <cstring>

#include "shared/msg/convert_fleet.hpp"
#include "shared/msg/convert_nav.hpp"
#include "shared/msg/convert_sensor.hpp"
#include "shared/msg/markers.hpp"

namespace pecman::msgtest {

namespace {

using msg::Header;
using msg::RosTime;
using msg::detail::ddsSequence;
using msg::detail::ddsString;
using msg::detail::view;

const Header kHeader{RosTime{1'700'000'000, 123'456'789}, "map"};

template <class R>
auto take(R&& r) {
  EXPECT_TRUE(r.ok()) << r.error().message;
  return std::move(r).value();
}

void expectHeader(const idl::Header& got, const idl::Header& want) {
  EXPECT_EQ(got.stamp.sec, want.stamp.sec);
  EXPECT_EQ(got.stamp.nanosec, want.stamp.nanosec);
  EXPECT_EQ(view(got.frame_id), view(want.frame_id));
}
void expectPoint(const idl::Point& a, const idl::Point& b) {
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.z, b.z);
}
void expectVector(const idl::Vector3& a, const idl::Vector3& b) {
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.z, b.z);
}
void expectQuat(const idl::Quaternion& a, const idl::Quaternion& b) {
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.z, b.z);
  EXPECT_EQ(a.w, b.w);
}
void expectPose(const idl::Pose& a, const idl::Pose& b) {
  expectPoint(a.position, b.position);
  expectQuat(a.orientation, b.orientation);
}
void expectTwist(const idl::Twist& a, const idl::Twist& b) {
  expectVector(a.linear, b.linear);
  expectVector(a.angular, b.angular);
}
void expectCov(const double (&a)[36], const double (&b)[36]) {
  for (int i = 0; i < 36; ++i) EXPECT_EQ(a[i], b[i]) << "covariance[" << i << "]";
}
void fillCov(double (&c)[36], double base) {
  for (int i = 0; i < 36; ++i) c[i] = base + 0.5 * i;
}
void fillTransform(idl::TransformStamped& t, const char* parent, const char* child, double x) {
  t.header.stamp = idl::Time{kHeader.stamp.sec, kHeader.stamp.nanosec};
  t.header.frame_id = ddsString(parent);
  t.child_frame_id = ddsString(child);
  t.transform.translation = idl::Vector3{x, -x, 0.25};
  t.transform.rotation = msg::quaternionFromYaw(x);
}
void expectTransform(const idl::TransformStamped& a, const idl::TransformStamped& b) {
  expectHeader(a.header, b.header);
  EXPECT_EQ(view(a.child_frame_id), view(b.child_frame_id));
  expectVector(a.transform.translation, b.transform.translation);
  expectQuat(a.transform.rotation, b.transform.rotation);
}

}  // namespace

msg::Sample<idl::OccupancyGrid> makeSample(Tag<idl::OccupancyGrid>) {
  core::OccupancyGrid g;
  g.width = 200;
  g.height = 150;
  g.resolution = 0.05;
  g.origin = core::Pose2{-5.0, -3.75, 0.0};
  g.data.resize(std::size_t{g.width} * g.height);
  for (std::size_t i = 0; i < g.data.size(); ++i) g.data[i] = static_cast<std::int8_t>(i % 7 == 0 ? -1 : i % 101);
  return take(msg::toOccupancyGridMsg(g, kHeader));
}
void expectSame(const idl::OccupancyGrid& got, const idl::OccupancyGrid& want) {
  auto a = msg::fromDds(got);
  auto b = msg::fromDds(want);
  ASSERT_TRUE(a.ok()) << a.error().message;
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(a->header, b->header);
  EXPECT_EQ(a->value.width, b->value.width);
  EXPECT_EQ(a->value.height, b->value.height);
  EXPECT_EQ(a->value.resolution, b->value.resolution);
  EXPECT_EQ(a->value.origin.x, b->value.origin.x);
  EXPECT_EQ(a->value.data, b->value.data);
}

msg::Sample<idl::LaserScan> makeSample(Tag<idl::LaserScan>) {
  core::LaserScan s;
  s.angle_min = -M_PI;
  s.angle_increment = 2 * M_PI / 720;
  s.range_min = 0.15;
  s.range_max = 12.0;
  for (int i = 0; i < 720; ++i) s.ranges.push_back(1.0f + 0.01f * static_cast<float>(i % 300));
  return take(msg::toLaserScanMsg(s, Header{kHeader.stamp, "robot1/laser"}, msg::ScanTiming{1e-4, 0.1}));
}
void expectSame(const idl::LaserScan& got, const idl::LaserScan& want) {
  expectHeader(got.header, want.header);
  EXPECT_EQ(got.angle_min, want.angle_min);
  EXPECT_EQ(got.angle_max, want.angle_max);
  EXPECT_EQ(got.angle_increment, want.angle_increment);
  EXPECT_EQ(got.time_increment, want.time_increment);
  EXPECT_EQ(got.scan_time, want.scan_time);
  EXPECT_EQ(got.range_min, want.range_min);
  EXPECT_EQ(got.range_max, want.range_max);
  ASSERT_EQ(got.ranges._length, want.ranges._length);
  EXPECT_EQ(0, std::memcmp(got.ranges._buffer, want.ranges._buffer, sizeof(float) * want.ranges._length));
  EXPECT_EQ(got.intensities._length, want.intensities._length);
}

msg::Sample<idl::PoseStamped> makeSample(Tag<idl::PoseStamped>) {
  return take(msg::toPoseStampedMsg(core::Pose2{12.5, -3.25, 2.0}, kHeader));
}
void expectSame(const idl::PoseStamped& got, const idl::PoseStamped& want) {
  expectHeader(got.header, want.header);
  expectPose(got.pose, want.pose);
}

msg::Sample<idl::PoseWithCovarianceStamped> makeSample(Tag<idl::PoseWithCovarianceStamped>) {
  msg::Sample<idl::PoseWithCovarianceStamped> s;
  EXPECT_TRUE(msg::headerToDds(kHeader, "PoseWithCovarianceStamped", s->header).ok());
  s->pose.pose = take(msg::poseFromPose2(core::Pose2{1, 2, 0.5}, "P", "pose"));
  fillCov(s->pose.covariance, 0.01);
  return s;
}
void expectSame(const idl::PoseWithCovarianceStamped& got, const idl::PoseWithCovarianceStamped& want) {
  expectHeader(got.header, want.header);
  expectPose(got.pose.pose, want.pose.pose);
  expectCov(got.pose.covariance, want.pose.covariance);
}

msg::Sample<idl::Path> makeSample(Tag<idl::Path>) {
  std::vector<core::Vec2> pts;
  for (int i = 0; i < 50; ++i) pts.emplace_back(0.2 * i, std::sin(0.1 * i));
  return take(msg::toPathMsg(pts, kHeader));
}
void expectSame(const idl::Path& got, const idl::Path& want) {
  expectHeader(got.header, want.header);
  ASSERT_EQ(got.poses._length, want.poses._length);
  for (std::uint32_t i = 0; i < want.poses._length; ++i) {
    expectHeader(got.poses._buffer[i].header, want.poses._buffer[i].header);
    expectPose(got.poses._buffer[i].pose, want.poses._buffer[i].pose);
  }
}

msg::Sample<idl::Twist> makeSample(Tag<idl::Twist>) { return take(msg::toTwistMsg(core::Twist2{0.45, -0.3})); }
void expectSame(const idl::Twist& got, const idl::Twist& want) { expectTwist(got, want); }

msg::Sample<idl::TwistStamped> makeSample(Tag<idl::TwistStamped>) {
  msg::Sample<idl::TwistStamped> s;
  EXPECT_TRUE(msg::headerToDds(Header{kHeader.stamp, "robot1/base_link"}, "TwistStamped", s->header).ok());
  s->twist = idl::Twist{idl::Vector3{0.5, 0.0, 0.0}, idl::Vector3{0.0, 0.0, -0.75}};
  return s;
}
void expectSame(const idl::TwistStamped& got, const idl::TwistStamped& want) {
  expectHeader(got.header, want.header);
  expectTwist(got.twist, want.twist);
}

msg::Sample<idl::Odometry> makeSample(Tag<idl::Odometry>) {
  msg::Sample<idl::Odometry> s;
  EXPECT_TRUE(msg::headerToDds(Header{kHeader.stamp, "robot1/odom"}, "Odometry", s->header).ok());
  s->child_frame_id = ddsString("robot1/base_link");
  s->pose.pose = take(msg::poseFromPose2(core::Pose2{3, 4, -1}, "O", "pose"));
  fillCov(s->pose.covariance, 1.0);
  s->twist.twist = idl::Twist{idl::Vector3{0.3, 0, 0}, idl::Vector3{0, 0, 0.1}};
  fillCov(s->twist.covariance, 2.0);
  return s;
}
void expectSame(const idl::Odometry& got, const idl::Odometry& want) {
  expectHeader(got.header, want.header);
  EXPECT_EQ(view(got.child_frame_id), view(want.child_frame_id));
  expectPose(got.pose.pose, want.pose.pose);
  expectCov(got.pose.covariance, want.pose.covariance);
  expectTwist(got.twist.twist, want.twist.twist);
  expectCov(got.twist.covariance, want.twist.covariance);
}

msg::Sample<idl::TFMessage> makeSample(Tag<idl::TFMessage>) {
  msg::Sample<idl::TFMessage> s;
  idl::TransformStamped* t = ddsSequence(s->transforms, 3);
  fillTransform(t[0], "map", "robot1/odom", 1.0);
  fillTransform(t[1], "robot1/odom", "robot1/base_link", 0.5);
  fillTransform(t[2], "robot1/base_link", "robot1/laser", 0.1);
  return s;
}
void expectSame(const idl::TFMessage& got, const idl::TFMessage& want) {
  ASSERT_EQ(got.transforms._length, want.transforms._length);
  for (std::uint32_t i = 0; i < want.transforms._length; ++i) {
    expectTransform(got.transforms._buffer[i], want.transforms._buffer[i]);
  }
}

msg::Sample<idl::TransformStamped> makeSample(Tag<idl::TransformStamped>) {
  msg::Sample<idl::TransformStamped> s;
  fillTransform(*s, "map", "robot2/base_link", -2.0);
  return s;
}
void expectSame(const idl::TransformStamped& got, const idl::TransformStamped& want) { expectTransform(got, want); }

msg::Sample<idl::Bool> makeSample(Tag<idl::Bool>) { return msg::toBoolMsg(true); }
void expectSame(const idl::Bool& got, const idl::Bool& want) { EXPECT_EQ(got.data, want.data); }

namespace {
msg::Sample<idl::MarkerArray> markerArray() {
  const std::vector<core::Segment> walls = {{core::Vec2(0, 0), core::Vec2(10, 0)}, {core::Vec2(10, 0), core::Vec2(10, 8)}};
  const std::vector<core::Vec2> path = {{1, 1}, {2, 1.5}, {3, 3}};
  msg::MarkerArrayBuilder b(kHeader);
  b.deleteAll()
      .lines({"walls", 0, {0.3f, 0.3f, 0.3f, 1.0f}, 0.05, 0.0}, walls)
      .lineStrip({"robot1/path", 0, msg::robotColor(1), 0.08, 0.05}, path)
      .spheres({"king", 0, {1.0f, 0.84f, 0.0f, 1.0f}, 0.4, 0.1}, path)
      .text({"labels", 1, {}, 0.3, 1.0}, core::Vec2(1, 1), "robot1 (KING)");
  return take(b.build());
}
void expectMarker(const idl::Marker& a, const idl::Marker& b) {
  expectHeader(a.header, b.header);
  EXPECT_EQ(view(a.ns), view(b.ns));
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.action, b.action);
  expectPose(a.pose, b.pose);
  expectVector(a.scale, b.scale);
  EXPECT_EQ(a.color.r, b.color.r);
  EXPECT_EQ(a.color.a, b.color.a);
  EXPECT_EQ(view(a.text), view(b.text));
  EXPECT_EQ(a.mesh_use_embedded_materials, b.mesh_use_embedded_materials);
  ASSERT_EQ(a.points._length, b.points._length);
  for (std::uint32_t i = 0; i < b.points._length; ++i) expectPoint(a.points._buffer[i], b.points._buffer[i]);
}
}  // namespace

msg::Sample<idl::MarkerArray> makeSample(Tag<idl::MarkerArray>) { return markerArray(); }
void expectSame(const idl::MarkerArray& got, const idl::MarkerArray& want) {
  ASSERT_EQ(got.markers._length, want.markers._length);
  for (std::uint32_t i = 0; i < want.markers._length; ++i) expectMarker(got.markers._buffer[i], want.markers._buffer[i]);
}

msg::Sample<idl::Marker> makeSample(Tag<idl::Marker>) {
  msg::Sample<idl::MarkerArray> arr = markerArray();
  msg::Sample<idl::Marker> m;
  *m = arr->markers._buffer[1];  // move the walls marker out of the array
  arr->markers._buffer[1] = idl::Marker{};
  return m;
}
void expectSame(const idl::Marker& got, const idl::Marker& want) { expectMarker(got, want); }

msg::Sample<idl::ObstacleArray> makeSample(Tag<idl::ObstacleArray>) {
  std::vector<core::TrackedObstacle> obs;
  for (std::uint32_t i = 0; i < 8; ++i) {
    obs.push_back({i + 100, core::Vec2(0.5 * i, -0.25 * i), core::Vec2(0.1 * i, 0.2), 0.3 + 0.01 * i});
  }
  return take(msg::toObstacleArrayMsg(obs, kHeader));
}
void expectSame(const idl::ObstacleArray& got, const idl::ObstacleArray& want) {
  expectHeader(got.header, want.header);
  ASSERT_EQ(got.obstacles._length, want.obstacles._length);
  for (std::uint32_t i = 0; i < want.obstacles._length; ++i) {
    const idl::Obstacle& a = got.obstacles._buffer[i];
    const idl::Obstacle& b = want.obstacles._buffer[i];
    EXPECT_EQ(a.id, b.id);
    expectPoint(a.position, b.position);
    expectVector(a.velocity, b.velocity);
    EXPECT_EQ(a.radius, b.radius);
  }
}

msg::Sample<idl::CoordCommand> makeSample(Tag<idl::CoordCommand>) {
  core::CoordCommand c;
  c.mode = core::CoordMode::kPushed;
  c.target = core::Vec2(4.5, 1.25);
  c.max_speed = 0.35;
  c.king = 1;
  return take(msg::toCoordCommandMsg(msg::RobotCommand{"robot2", c}, kHeader));
}
void expectSame(const idl::CoordCommand& got, const idl::CoordCommand& want) {
  expectHeader(got.header, want.header);
  EXPECT_EQ(view(got.robot), view(want.robot));
  EXPECT_EQ(got.mode, want.mode);
  expectPoint(got.target, want.target);
  EXPECT_EQ(got.max_speed, want.max_speed);
  EXPECT_EQ(got.king, want.king);
}

msg::Sample<idl::Heartbeat> makeSample(Tag<idl::Heartbeat>) {
  return take(msg::toHeartbeatMsg(msg::Heartbeat{"central", 0x0123456789ABCDEFull, msg::HeartbeatState::kEstop},
                                  kHeader));
}
void expectSame(const idl::Heartbeat& got, const idl::Heartbeat& want) {
  expectHeader(got.header, want.header);
  EXPECT_EQ(view(got.sender), view(want.sender));
  EXPECT_EQ(got.seq, want.seq);
  EXPECT_EQ(got.state, want.state);
}

msg::Sample<idl::EstopState> makeSample(Tag<idl::EstopState>) {
  const msg::EstopState st{true, msg::estop_reason::kObstacleInZone | msg::estop_reason::kBusOff, "bus-off on can0"};
  return take(msg::toEstopStateMsg(st, Header{kHeader.stamp, "robot1/base_link"}));
}
void expectSame(const idl::EstopState& got, const idl::EstopState& want) {
  expectHeader(got.header, want.header);
  EXPECT_EQ(got.active, want.active);
  EXPECT_EQ(got.reasons, want.reasons);
  EXPECT_EQ(view(got.reason), view(want.reason));
}

msg::Sample<idl::MapDelta> makeSample(Tag<idl::MapDelta>) {
  msg::MapDelta d{"robot3", 42, {}};
  for (int i = 0; i < 20; ++i) {
    d.walls.push_back(core::Segment{core::Vec2(i, 0), core::Vec2(i, 2.5 + 0.1 * i)});
  }
  return take(msg::toMapDeltaMsg(d, kHeader));
}
void expectSame(const idl::MapDelta& got, const idl::MapDelta& want) {
  expectHeader(got.header, want.header);
  EXPECT_EQ(view(got.source_robot), view(want.source_robot));
  EXPECT_EQ(got.seq, want.seq);
  ASSERT_EQ(got.walls._length, want.walls._length);
  EXPECT_EQ(0, std::memcmp(got.walls._buffer, want.walls._buffer, sizeof(idl::Wall) * want.walls._length));
}

msg::Sample<idl::ParticipantEntitiesInfo> makeSample(Tag<idl::ParticipantEntitiesInfo>) {
  msg::Sample<idl::ParticipantEntitiesInfo> s;
  for (int i = 0; i < 16; ++i) s->gid.data[i] = static_cast<std::uint8_t>(0xA0 + i);
  rmw_dds_common_msg_dds__NodeEntitiesInfo_* nodes = ddsSequence(s->node_entities_info_seq, 1);
  std::strcpy(nodes[0].node_namespace, "/robot1");
  std::strcpy(nodes[0].node_name, "pecman_onboard");
  rmw_dds_common_msg_dds__Gid_* w = ddsSequence(nodes[0].writer_gid_seq, 2);
  w[0].data[0] = 1;
  w[1].data[15] = 2;
  return s;
}
void expectSame(const idl::ParticipantEntitiesInfo& got, const idl::ParticipantEntitiesInfo& want) {
  EXPECT_EQ(0, std::memcmp(got.gid.data, want.gid.data, 24));
  ASSERT_EQ(got.node_entities_info_seq._length, 1u);
  const auto& a = got.node_entities_info_seq._buffer[0];
  const auto& b = want.node_entities_info_seq._buffer[0];
  EXPECT_STREQ(a.node_namespace, b.node_namespace);
  EXPECT_STREQ(a.node_name, b.node_name);
  EXPECT_EQ(a.reader_gid_seq._length, 0u);
  ASSERT_EQ(a.writer_gid_seq._length, 2u);
  EXPECT_EQ(0, std::memcmp(a.writer_gid_seq._buffer, b.writer_gid_seq._buffer, 48));
}

}  // namespace pecman::msgtest
