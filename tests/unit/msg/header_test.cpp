#include "shared/msg/header.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "shared/msg/sample.hpp"

namespace pecman::msg {
namespace {

TEST(RosTime, FromNanosSplitsAndRoundTrips) {
  auto t = rosTimeFromNanos(1'700'000'123'456'789'012LL);
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->sec, 1'700'000'123);
  EXPECT_EQ(t->nanosec, 456'789'012u);
  EXPECT_EQ(nanosFromRosTime(*t), 1'700'000'123'456'789'012LL);
}

TEST(RosTime, RejectsNegativeAndPost2038) {
  auto neg = rosTimeFromNanos(-1);
  ASSERT_FALSE(neg.ok());
  EXPECT_NE(neg.error().message.find("negative"), std::string::npos);
  const std::int64_t past_2038 = (std::int64_t{std::numeric_limits<std::int32_t>::max()} + 1) * 1'000'000'000;
  auto late = rosTimeFromNanos(past_2038);
  ASSERT_FALSE(late.ok());
  EXPECT_NE(late.error().message.find("2038"), std::string::npos);
  EXPECT_TRUE(rosTimeFromNanos(past_2038 - 1).ok());
}

TEST(Header, RoundTrip) {
  const Header h{RosTime{12, 345}, "robot1/base_link"};
  Sample<idl::Header> s;
  ASSERT_TRUE(headerToDds(h, "Test", *s).ok());
  EXPECT_STREQ(s->frame_id, "robot1/base_link");
  auto back = headerFromDds(*s, "Test", DecodeLimits{});
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, h);
}

TEST(Header, NullFrameReadsAsEmpty) {
  idl::Header h{};
  auto back = headerFromDds(h, "Test", DecodeLimits{});
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->frame_id, "");
}

TEST(Header, RejectsBadNanosecBothWays) {
  idl::Header in{};
  in.stamp.nanosec = 1'000'000'000u;
  auto r = headerFromDds(in, "Odometry", DecodeLimits{});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "Odometry: header.stamp.nanosec = 1000000000 (must be < 1e9)");
  Sample<idl::Header> out;
  EXPECT_FALSE(headerToDds(Header{RosTime{0, 1'000'000'000u}, "map"}, "Odometry", *out).ok());
}

TEST(Header, RejectsLeadingSlashFrameOnOutput) {
  Sample<idl::Header> out;
  auto r = headerToDds(Header{RosTime{}, "/map"}, "Path", *out);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("starts with '/'"), std::string::npos);
}

TEST(Header, RejectsOverlongFrameId) {
  DecodeLimits lim;
  lim.max_string_length = 8;
  Sample<idl::Header> s;
  ASSERT_TRUE(headerToDds(Header{RosTime{}, "123456789"}, "X", *s).ok());
  auto r = headerFromDds(*s, "X", lim);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "X: header.frame_id is 9 bytes long, limit 8");
}

TEST(Quaternion, YawRoundTripsOverTheCircle) {
  for (double yaw = -3.1; yaw < 3.14; yaw += 0.37) {
    auto back = yawFromQuaternion(quaternionFromYaw(yaw), "T", "q");
    ASSERT_TRUE(back.ok());
    EXPECT_NEAR(*back, yaw, 1e-12);
  }
}

TEST(Quaternion, NormalisesScaledQuaternion) {
  idl::Quaternion q = quaternionFromYaw(0.8);
  q.x *= 7.0; q.y *= 7.0; q.z *= 7.0; q.w *= 7.0;
  auto yaw = yawFromQuaternion(q, "T", "q");
  ASSERT_TRUE(yaw.ok());
  EXPECT_NEAR(*yaw, 0.8, 1e-12);
}

TEST(Quaternion, DropsRollAndPitch) {
  // 90 deg yaw then a small roll: yaw stays 90 deg.
  const double r = 0.1;
  const idl::Quaternion qz = quaternionFromYaw(M_PI / 2);
  const idl::Quaternion qx{std::sin(r / 2), 0, 0, std::cos(r / 2)};
  // q = qz * qx
  const idl::Quaternion q{qz.w * qx.x + qz.x * qx.w + qz.y * qx.z - qz.z * qx.y,
                          qz.w * qx.y - qz.x * qx.z + qz.y * qx.w + qz.z * qx.x,
                          qz.w * qx.z + qz.x * qx.y - qz.y * qx.x + qz.z * qx.w,
                          qz.w * qx.w - qz.x * qx.x - qz.y * qx.y - qz.z * qx.z};
  auto yaw = yawFromQuaternion(q, "T", "q");
  ASSERT_TRUE(yaw.ok());
  EXPECT_NEAR(*yaw, M_PI / 2, 1e-9);
}

TEST(Quaternion, RejectsZeroAndNonFinite) {
  auto zero = yawFromQuaternion(idl::Quaternion{0, 0, 0, 0}, "PoseStamped", "pose.orientation");
  ASSERT_FALSE(zero.ok());
  EXPECT_EQ(zero.error().message, "PoseStamped: pose.orientation is not normalisable (norm 0)");
  auto nan = yawFromQuaternion(idl::Quaternion{0, 0, std::nan(""), 1}, "PoseStamped", "pose.orientation");
  ASSERT_FALSE(nan.ok());
  EXPECT_NE(nan.error().message.find("non-finite"), std::string::npos);
  auto huge = yawFromQuaternion(idl::Quaternion{1e200, 1e200, 0, 0}, "P", "q");
  EXPECT_FALSE(huge.ok());  // norm overflows to inf
}

TEST(Pose, RejectsOutOfBoundAndNaN) {
  DecodeLimits lim;
  lim.max_abs_coordinate = 100.0;
  idl::Pose p{idl::Point{101.0, 0, 0}, idl::Quaternion{0, 0, 0, 1}};
  auto r = pose2FromDds(p, "PoseStamped", "pose", lim);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "PoseStamped: pose.position.x = 101 exceeds the limit +-100");
  p.position.x = 0.0;
  p.position.y = std::numeric_limits<double>::infinity();
  r = pose2FromDds(p, "PoseStamped", "pose", lim);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "PoseStamped: pose.position.y is inf (must be finite)");
  EXPECT_FALSE(poseFromPose2(core::Pose2{std::nan(""), 0, 0}, "P", "pose").ok());
}

}  // namespace
}  // namespace pecman::msg
