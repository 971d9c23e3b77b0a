#include "shared/msg/convert_sensor.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace pecman::msg {
namespace {

core::LaserScan scan(std::size_t n) {
  core::LaserScan s;
  s.angle_min = -1.5;
  s.angle_increment = 0.01;
  s.range_min = 0.1;
  s.range_max = 12.0;
  for (std::size_t i = 0; i < n; ++i) s.ranges.push_back(0.5f + 0.01f * static_cast<float>(i));
  s.ranges[n / 2] = std::numeric_limits<float>::infinity();  // no return
  return s;
}

Sample<idl::LaserScan> scanMsg(std::size_t n) {
  auto s = toLaserScanMsg(scan(n), Header{RosTime{3, 4}, "robot1/laser"}, ScanTiming{1e-4, 0.1});
  EXPECT_TRUE(s.ok()) << s.error().message;
  return std::move(s).value();
}

TEST(LaserScan, RoundTrip) {
  auto s = scanMsg(360);
  EXPECT_FLOAT_EQ(s->angle_max, static_cast<float>(-1.5 + 359 * 0.01));
  EXPECT_FLOAT_EQ(s->scan_time, 0.1f);
  EXPECT_EQ(s->intensities._length, 0u);
  auto back = fromDds(*s);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->header.frame_id, "robot1/laser");
  EXPECT_NEAR(back->value.angle_min, -1.5, 1e-6);
  EXPECT_NEAR(back->value.angle_increment, 0.01, 1e-8);
  EXPECT_NEAR(back->value.range_min, 0.1, 1e-7);
  EXPECT_NEAR(back->value.range_max, 12.0, 1e-6);
  EXPECT_EQ(back->value.ranges, scan(360).ranges);
}

TEST(LaserScan, RejectsNonFiniteAngles) {
  auto s = scanMsg(10);
  s->angle_increment = std::nanf("");
  auto r = fromDds(*s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "LaserScan: angle_increment is nan (must be finite)");
}

TEST(LaserScan, RejectsZeroIncrement) {
  auto s = scanMsg(10);
  s->angle_increment = 0.0f;
  auto r = fromDds(*s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "LaserScan: angle_increment is 0 with 10 ranges");
}

TEST(LaserScan, RejectsBadRangeLimits) {
  auto s = scanMsg(10);
  s->range_min = -1.0f;
  EXPECT_FALSE(fromDds(*s).ok());
  s->range_min = 2.0f;
  s->range_max = 2.0f;
  auto r = fromDds(*s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "LaserScan: range_max = 2 (must be finite and > range_min 2)");
  s->range_max = INFINITY;
  EXPECT_FALSE(fromDds(*s).ok());
}

TEST(LaserScan, RejectsTooManyRanges) {
  auto s = scanMsg(100);
  DecodeLimits lim;
  lim.max_scan_ranges = 99;
  auto r = fromDds(*s, lim);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "LaserScan: ranges has 100 elements, limit 99");
}

TEST(LaserScan, IntensitiesMustBeEmptyOrMatch) {
  auto s = scanMsg(10);
  float* in = detail::ddsSequence(s->intensities, 3);
  in[0] = 1.0f;
  auto r = fromDds(*s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "LaserScan: intensities has 3 values but ranges has 10 (must be 0 or equal)");
  dds_free(s->intensities._buffer);
  s->intensities = {};
  detail::ddsSequence(s->intensities, 10);
  EXPECT_TRUE(fromDds(*s).ok());
}

TEST(LaserScan, OutgoingRejectsNonFinite) {
  core::LaserScan sc = scan(5);
  sc.range_max = std::nan("");
  auto r = toLaserScanMsg(sc, Header{});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "LaserScan: range_max = nan (must be a finite float32)");
  sc = scan(5);
  sc.angle_min = 1e300;  // not representable as float32
  EXPECT_FALSE(toLaserScanMsg(sc, Header{}).ok());
}

}  // namespace
}  // namespace pecman::msg
