// LaserScan content vs. ray casting: angles, walls, occlusion, range limits, noise.
#include <gtest/gtest.h>

#include <cmath>

#include "tools/world/lidar.hpp"

namespace pecman::world {
namespace {

using core::Vec2;

core::WallMap room(double w, double h) {
  core::WallMap m(core::Box{Vec2(0, 0), Vec2(w, h)});
  const Vec2 c[4] = {Vec2(0, 0), Vec2(w, 0), Vec2(w, h), Vec2(0, h)};
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(m.addWall(core::Segment{c[i], c[(i + 1) % 4]}).ok());
  return m;
}

LidarParams exact(int rays) {
  LidarParams p;
  p.rays = rays;
  p.noise_sigma = 0.0;
  return p;
}

TEST(Lidar, RayAnglesAreInTheRobotFrameStartingAtMinusPi) {
  const core::WallMap m = room(10, 10);
  ScanBuffer s;
  castScan(m, core::Pose2{2.0, 5.0, M_PI / 2}, {}, exact(4), nullptr, s);
  EXPECT_DOUBLE_EQ(s.angle_min, -M_PI);
  EXPECT_DOUBLE_EQ(s.angle_increment, M_PI / 2);
  ASSERT_EQ(s.ranges.size(), 4u);
  // base_link angles -pi (behind: world -pi/2), -pi/2 (right: world 0), 0 (ahead: world pi/2), pi/2 (left: world pi).
  EXPECT_NEAR(s.ranges[0], 5.0, 1e-5);
  EXPECT_NEAR(s.ranges[1], 8.0, 1e-5);
  EXPECT_NEAR(s.ranges[2], 5.0, 1e-5);
  EXPECT_NEAR(s.ranges[3], 2.0, 1e-5);
  for (RayEnd e : s.ends) EXPECT_EQ(e, RayEnd::kWall);
}

TEST(Lidar, MatchesWallMapRayCastOnEveryRay) {
  core::WallMap m = room(12, 9);
  ASSERT_TRUE(m.addWall(core::Segment{Vec2(3, 1), Vec2(8, 6)}).ok());
  ASSERT_TRUE(m.addWall(core::Segment{Vec2(9, 8), Vec2(10, 2)}).ok());
  const core::Pose2 pose{5.0, 2.0, 0.7};
  ScanBuffer s;
  castScan(m, pose, {}, exact(360), nullptr, s);
  for (int k = 0; k < 360; ++k) {
    const double a = pose.yaw - M_PI + k * 2.0 * M_PI / 360;
    const auto h = m.rayCast(pose.position(), Vec2(std::cos(a), std::sin(a)), 10.0);
    if (h) {
      EXPECT_NEAR(s.ranges[k], h->range, 1e-5) << k;
      EXPECT_EQ(s.ends[k], RayEnd::kWall);
    } else {
      EXPECT_TRUE(std::isinf(s.ranges[k]) && s.ranges[k] > 0) << k;
      EXPECT_EQ(s.ends[k], RayEnd::kNoReturn);
    }
  }
}

TEST(Lidar, APedestrianOccludesTheWallBehindIt) {
  const core::WallMap m = room(10, 10);
  const core::Circle ped{Vec2(7.0, 5.0), 0.3};
  ScanBuffer s;
  castScan(m, core::Pose2{5.0, 5.0, 0.0}, {&ped, 1}, exact(360), nullptr, s);
  // Ray 180 points along +x (base_link angle 0).
  EXPECT_NEAR(s.ranges[180], 1.7, 1e-5);
  EXPECT_EQ(s.ends[180], RayEnd::kBody);
  // The pedestrian subtends about +-8.6 degrees; beyond that the wall is seen.
  EXPECT_EQ(s.ends[180 + 12], RayEnd::kWall);
  EXPECT_NEAR(s.ranges[180 + 12], 5.0 / std::cos(12.0 * M_PI / 180.0), 1e-4);
  EXPECT_EQ(s.ends[0], RayEnd::kWall);
  int body = 0;
  for (RayEnd e : s.ends) body += e == RayEnd::kBody;
  EXPECT_GE(body, 15);
  EXPECT_LE(body, 19);
}

TEST(Lidar, NoReturnBeyondRangeAndTooCloseBodies) {
  const core::WallMap m = room(30, 30);
  const core::Circle touching{Vec2(15.0, 15.32), 0.3};  // 2 cm from the sensor
  LidarParams p = exact(8);
  ScanBuffer s;
  castScan(m, core::Pose2{15.0, 15.0, 0.0}, {&touching, 1}, p, nullptr, s);
  for (int k = 0; k < 8; ++k) {
    EXPECT_TRUE(std::isinf(s.ranges[k])) << k;
  }
  EXPECT_LT(s.ranges[6], 0.0f);  // base_link +90 deg: the disc 2 cm away, below range_min -> -inf
  EXPECT_GT(s.ranges[2], 0.0f);  // -90 deg: nothing within 10 m -> +inf
  EXPECT_EQ(s.ends[2], RayEnd::kNoReturn);
  EXPECT_FLOAT_EQ(s.grid_range[2], 10.0f);
}

TEST(Lidar, NoiseIsSeededGaussianAndClamped) {
  const core::WallMap m = room(10, 10);
  LidarParams p = exact(3600);
  p.noise_sigma = 0.05;
  core::Rng a(7), b(7);
  ScanBuffer s1, s2, truth;
  const core::Pose2 pose{5.0, 5.0, 0.0};
  castScan(m, pose, {}, p, &a, s1);
  castScan(m, pose, {}, p, &b, s2);
  castScan(m, pose, {}, exact(3600), nullptr, truth);
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t k = 0; k < s1.ranges.size(); ++k) {
    ASSERT_EQ(s1.ranges[k], s2.ranges[k]);
    const double e = s1.ranges[k] - truth.ranges[k];
    sum += e;
    sum2 += e * e;
  }
  const double n = static_cast<double>(s1.ranges.size());
  EXPECT_NEAR(sum / n, 0.0, 0.005);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.05, 0.005);
  // The grid uses the measured (noisy) end.
  EXPECT_EQ(s1.grid_range[10], s1.ranges[10]);
}

}  // namespace
}  // namespace pecman::world
