#include "shared/perception/residual_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "shared/core/rng.hpp"

#include "tests/unit/perception/alloc_counter.hpp"

namespace pecman::perception {
namespace {

using core::Vec2;

core::WallMap room() {
  core::WallMap m(core::Box{Vec2(0, 0), Vec2(10, 10)}, 1.0);
  for (const core::Segment& s : {core::Segment{Vec2(0, 0), Vec2(10, 0)}, core::Segment{Vec2(10, 0), Vec2(10, 10)},
                                 core::Segment{Vec2(10, 10), Vec2(0, 10)}, core::Segment{Vec2(0, 10), Vec2(0, 0)}}) {
    EXPECT_TRUE(m.addWall(s).ok());
  }
  return m;
}

// Noise-free (or noisy) 360-beam scan of the map plus discs.
core::LaserScan scan(const core::WallMap& map, const core::Pose2& sensor, const std::vector<core::Circle>& discs,
                     core::Rng* noise = nullptr, int beams = 360) {
  core::LaserScan s;
  s.angle_min = -M_PI;
  s.angle_increment = 2 * M_PI / beams;
  s.range_min = 0.1;
  s.range_max = 12.0;
  for (int i = 0; i < beams; ++i) {
    const double a = sensor.yaw + s.angle_min + i * s.angle_increment;
    const Vec2 dir(std::cos(a), std::sin(a));
    double r = 100.0;
    if (auto h = map.rayCast(sensor.position(), dir, s.range_max)) r = h->range;
    for (const auto& c : discs) {
      if (auto hc = core::rayCircle(sensor.position(), dir, c)) r = std::min(r, *hc);
    }
    if (noise) r += 0.01 * noise->normal();
    s.ranges.push_back(static_cast<float>(r <= s.range_max ? r : 0.0));
  }
  return s;
}

TEST(ResidualTracker, WallsOnlyGiveNothing) {
  const auto map = room();
  ResidualTracker tr{TrackerParams{}};
  core::Rng rng(1);
  for (int k = 0; k < 30; ++k) {
    const core::Pose2 pose{5.0, 5.0, 0.3};
    EXPECT_TRUE(tr.update(0.1 * k, scan(map, pose, {}, &rng), pose, map).empty());
  }
  EXPECT_EQ(tr.stats().residual, 0u);
  EXPECT_EQ(tr.stats().points, 360u);
}

TEST(ResidualTracker, StaticPersonAppearsAfterPersistenceOnly) {
  const auto map = room();
  TrackerParams p;
  ResidualTracker tr(p);
  const core::Pose2 pose{2.0, 5.0, 0.0};
  const core::Circle person{Vec2(4.0, 5.5), 0.25};
  for (int k = 0; k <= 15; ++k) {
    const double t = 0.1 * k;
    const auto obs = tr.update(t, scan(map, pose, {person}), pose, map);
    if (t < p.persistence - 1e-9) {
      EXPECT_TRUE(obs.empty()) << "t=" << t;
    } else {
      ASSERT_EQ(obs.size(), 1u) << "t=" << t;
      EXPECT_LT(core::dist(obs[0].pos, person.c), 0.08);
      EXPECT_NEAR(obs[0].radius, person.r, 0.1);
      EXPECT_LT(obs[0].vel.norm(), 0.05);
      EXPECT_NE(obs[0].id, 0u);
    }
  }
  EXPECT_EQ(tr.stats().clusters, 1u);
}

TEST(ResidualTracker, MovingPersonVelocityIsEstimated) {
  const auto map = room();
  ResidualTracker tr{TrackerParams{}};
  core::Rng rng(3);
  const core::Pose2 pose{1.0, 1.0, 0.0};
  std::span<const core::TrackedObstacle> obs;
  std::uint32_t id = 0;
  for (int k = 0; k <= 30; ++k) {
    const double t = 0.1 * k;
    const core::Circle person{Vec2(3.0 + 1.0 * t, 6.0 - 0.5 * t), 0.25};
    // 0.5 deg beams: the person (5-6 m away) gives >= 8 points.
    obs = tr.update(t, scan(map, pose, {person}, &rng, 720), pose, map);
    if (!obs.empty()) {
      if (id == 0) id = obs[0].id;
      EXPECT_EQ(obs[0].id, id);  // one stable track
    }
  }
  ASSERT_EQ(obs.size(), 1u);
  EXPECT_LT(core::dist(obs[0].pos, Vec2(6.0, 4.5)), 0.2);
  EXPECT_NEAR(obs[0].vel.x(), 1.0, 0.2);
  EXPECT_NEAR(obs[0].vel.y(), -0.5, 0.2);
}

TEST(ResidualTracker, SmallClustersAndLargeBlobsAreRejected) {
  const auto map = room();
  TrackerParams p;
  ResidualTracker tr(p);
  const core::Pose2 pose{1.0, 5.0, 0.0};
  // A thin pole 7 m away: about 2 beams. An unmapped 3 m wall segment: a blob.
  const core::Circle pole{Vec2(8.0, 5.0), 0.05};
  for (int k = 0; k <= 20; ++k) {
    core::LaserScan s = scan(map, pose, {pole});
    EXPECT_TRUE(tr.update(0.1 * k, s, pose, map).empty());
  }
  EXPECT_GT(tr.stats().residual, 0u);
  EXPECT_EQ(tr.stats().clusters, 0u);
  core::WallMap with_wall = room();
  ASSERT_TRUE(with_wall.addWall(core::Segment{Vec2(6, 2), Vec2(6, 8)}).ok());
  ResidualTracker tr2(p);
  for (int k = 0; k <= 20; ++k) {
    // Scan of the world with the extra wall, checked against the map without it.
    EXPECT_TRUE(tr2.update(0.1 * k, scan(with_wall, pose, {}), pose, map).empty());
  }
  EXPECT_EQ(tr2.stats().clusters, 0u);
}

TEST(ResidualTracker, GapLongerThanTimeoutRestartsPersistence) {
  const auto map = room();
  TrackerParams p;
  ResidualTracker tr(p);
  const core::Pose2 pose{2.0, 5.0, 0.0};
  const core::Circle person{Vec2(4.0, 5.0), 0.25};
  for (int k = 0; k <= 12; ++k) tr.update(0.1 * k, scan(map, pose, {person}), pose, map);
  ASSERT_EQ(tr.obstacles().size(), 1u);
  for (int k = 13; k <= 20; ++k) tr.update(0.1 * k, scan(map, pose, {}), pose, map);  // gone 0.8 s
  EXPECT_TRUE(tr.obstacles().empty());
  EXPECT_EQ(tr.stats().tracks, 0u);
  tr.update(2.1, scan(map, pose, {person}), pose, map);
  EXPECT_TRUE(tr.obstacles().empty());  // back, but not persistent yet
}

TEST(ResidualTracker, ExcludedRobotsAreIgnored) {
  const auto map = room();
  ResidualTracker tr{TrackerParams{}};
  const core::Pose2 pose{2.0, 5.0, 0.0};
  const core::Circle other_robot{Vec2(4.0, 5.0), 0.3};
  const core::Circle known[] = {core::Circle{other_robot.c, 0.5}};
  for (int k = 0; k <= 15; ++k) {
    EXPECT_TRUE(tr.update(0.1 * k, scan(map, pose, {other_robot}), pose, map, known).empty());
  }
}

TEST(ResidualTracker, CapacitiesBoundMemoryAndUpdateDoesNotAllocate) {
  const auto map = room();
  TrackerParams p;
  p.max_points = 200;  // fewer than the 360 beams
  p.max_tracks = 2;
  p.max_clusters = 3;
  ResidualTracker tr(p);
  const core::Pose2 pose{5.0, 5.0, 0.0};
  std::vector<core::Circle> crowd;
  for (int i = 0; i < 6; ++i) crowd.push_back(core::Circle{Vec2(5.0 + 2.0 * std::cos(i), 5.0 + 2.0 * std::sin(i)), 0.2});
  std::vector<core::LaserScan> scans;
  for (int k = 0; k <= 15; ++k) scans.push_back(scan(map, pose, crowd));
  tr.update(0.0, scans[0], pose, map);  // warm-up
  testing_alloc::reset();
  testing_alloc::start();
  std::size_t last = 0;
  for (int k = 1; k <= 15; ++k) last = tr.update(0.1 * k, scans[k], pose, map).size();
  testing_alloc::stop();
  EXPECT_EQ(testing_alloc::count(), 0);
  EXPECT_LE(last, 2u);
  EXPECT_LE(tr.stats().tracks, 2u);
  EXPECT_EQ(tr.stats().points, 200u);
  EXPECT_GT(tr.stats().dropped_points, 0u);
  EXPECT_GT(tr.stats().dropped_clusters, 0u);
}

TEST(ResidualTracker, TimeGoingBackwardsResets) {
  const auto map = room();
  ResidualTracker tr{TrackerParams{}};
  const core::Pose2 pose{2.0, 5.0, 0.0};
  const core::Circle person{Vec2(4.0, 5.0), 0.25};
  for (int k = 0; k <= 12; ++k) tr.update(0.1 * k, scan(map, pose, {person}), pose, map);
  ASSERT_EQ(tr.obstacles().size(), 1u);
  EXPECT_TRUE(tr.update(0.0, scan(map, pose, {person}), pose, map).empty());
}

TEST(TrackerParams, Validation) {
  TrackerParams p;
  EXPECT_TRUE(p.validate().ok());
  p.min_points = 0;
  ASSERT_FALSE(p.validate().ok());
  EXPECT_NE(p.validate().error().message.find("perception.min_points"), std::string::npos);
  p = TrackerParams{};
  p.alpha = 1.5;
  EXPECT_FALSE(p.validate().ok());
}

}  // namespace
}  // namespace pecman::perception
