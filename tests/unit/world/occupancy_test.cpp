// OccupancyBuilder: free/occupied marking, the frame with a yaw, dirty flag.
#include <gtest/gtest.h>

#include <cmath>

#include "shared/core/wall_map.hpp"
#include "tools/world/lidar.hpp"
#include "tools/world/occupancy_builder.hpp"

namespace pecman::world {
namespace {

using core::Vec2;

std::int8_t at(const OccupancyBuilder& g, Vec2 p) {
  std::uint32_t cx = 0, cy = 0;
  EXPECT_TRUE(g.cellOf(p, cx, cy)) << p.transpose();
  return g.grid().at(cx, cy);
}

// True if a cell whose centre lies within r of p is occupied.
bool occupiedNear(const OccupancyBuilder& g, Vec2 p, double r) {
  const auto& grid = g.grid();
  for (std::uint32_t y = 0; y < grid.height; ++y) {
    for (std::uint32_t x = 0; x < grid.width; ++x) {
      const Vec2 c(grid.origin.x + (x + 0.5) * grid.resolution, grid.origin.y + (y + 0.5) * grid.resolution);
      if (grid.at(x, y) == 100 && core::dist(c, p) <= r) return true;
    }
  }
  return false;
}

TEST(OccupancyBuilder, GridCoversTheBoundsAllUnknown) {
  const core::Box b = OccupancyBuilder::frameBounds(core::Box{Vec2(0, 0), Vec2(10, 5)}, core::Pose2{}, 1.0);
  EXPECT_EQ(b.min, Vec2(-1, -1));
  EXPECT_EQ(b.max, Vec2(11, 6));
  const OccupancyBuilder g(b, 0.1);
  EXPECT_EQ(g.grid().width, 120u);
  EXPECT_EQ(g.grid().height, 70u);
  EXPECT_EQ(g.grid().origin.x, -1.0);
  EXPECT_EQ(g.grid().origin.yaw, 0.0);
  EXPECT_EQ(g.grid().data.size(), 120u * 70u);
  for (std::int8_t c : g.grid().data) ASSERT_EQ(c, -1);
  EXPECT_FALSE(g.dirty());
}

TEST(OccupancyBuilder, RayMarksFreeCellsAndTheWallHit) {
  OccupancyBuilder g(core::Box{Vec2(0, 0), Vec2(10, 10)}, 0.1);
  g.insertRay(Vec2(1.05, 1.05), Vec2(3.05, 1.05), RayEnd::kWall);
  EXPECT_TRUE(g.dirty());
  for (double x = 1.05; x < 3.0; x += 0.1) EXPECT_EQ(at(g, Vec2(x, 1.05)), 0) << x;
  EXPECT_EQ(at(g, Vec2(3.05, 1.05)), 100);
  EXPECT_EQ(at(g, Vec2(3.15, 1.05)), -1);   // beyond the hit: unseen
  EXPECT_EQ(at(g, Vec2(2.05, 1.15)), -1);   // beside the ray: unseen
  EXPECT_EQ(g.occupiedCells(), 1u);
  EXPECT_EQ(g.knownCells(), 21u);
}

TEST(OccupancyBuilder, BodyEndsStayUnknownAndNoReturnIsFreeToTheEnd) {
  OccupancyBuilder g(core::Box{Vec2(0, 0), Vec2(10, 10)}, 0.1);
  g.insertRay(Vec2(1.05, 2.05), Vec2(1.05, 4.05), RayEnd::kBody);
  EXPECT_EQ(at(g, Vec2(1.05, 3.95)), 0);
  EXPECT_EQ(at(g, Vec2(1.05, 4.05)), -1);   // the pedestrian's cell is not a wall
  EXPECT_EQ(g.occupiedCells(), 0u);
  g.insertRay(Vec2(5.05, 5.05), Vec2(8.05, 8.05), RayEnd::kNoReturn);
  EXPECT_EQ(at(g, Vec2(8.05, 8.05)), 0);
  EXPECT_EQ(at(g, Vec2(6.55, 6.55)), 0);
}

TEST(OccupancyBuilder, OccupiedCellsStayOccupiedAndRepeatsAreNotChanges) {
  OccupancyBuilder g(core::Box{Vec2(0, 0), Vec2(10, 10)}, 0.1);
  g.insertRay(Vec2(1.05, 1.05), Vec2(3.05, 1.05), RayEnd::kWall);
  g.clearDirty();
  g.insertRay(Vec2(1.05, 1.05), Vec2(3.05, 1.05), RayEnd::kWall);
  EXPECT_FALSE(g.dirty());
  g.insertRay(Vec2(0.55, 1.05), Vec2(6.05, 1.05), RayEnd::kNoReturn);  // a ray through the wall cell
  EXPECT_EQ(at(g, Vec2(3.05, 1.05)), 100);
  EXPECT_TRUE(g.dirty());  // it freed cells beyond it, though
  EXPECT_EQ(at(g, Vec2(5.05, 1.05)), 0);
}

TEST(OccupancyBuilder, DiagonalRayVisitsAConnectedChainOfCells) {
  OccupancyBuilder g(core::Box{Vec2(0, 0), Vec2(10, 10)}, 0.1);
  g.insertRay(Vec2(0.23, 0.41), Vec2(7.77, 3.19), RayEnd::kWall);
  EXPECT_EQ(at(g, Vec2(7.77, 3.19)), 100);
  EXPECT_EQ(at(g, Vec2(0.23, 0.41)), 0);
  // Every point along the ray lies in a known cell (4-connected traversal).
  for (double t = 0.0; t <= 1.0; t += 0.001) {
    const Vec2 p = Vec2(0.23, 0.41) + t * (Vec2(7.77, 3.19) - Vec2(0.23, 0.41));
    ASSERT_NE(at(g, p), -1) << t;
  }
  EXPECT_EQ(g.occupiedCells(), 1u);
}

TEST(OccupancyBuilder, RaysLeavingTheGridAreClipped) {
  OccupancyBuilder g(core::Box{Vec2(0, 0), Vec2(2, 2)}, 0.1);
  g.insertRay(Vec2(1.05, 1.05), Vec2(9.0, 1.05), RayEnd::kWall);  // the hit lies outside
  EXPECT_EQ(at(g, Vec2(1.95, 1.05)), 0);
  EXPECT_EQ(g.occupiedCells(), 0u);
  g.insertRay(Vec2(-5, -5), Vec2(-4, -4), RayEnd::kWall);  // entirely outside
  EXPECT_EQ(g.occupiedCells(), 0u);
}

// A wall seen from a robot whose SLAM frame is rotated: the hit lands at the
// wall's position expressed in "<robot>/map" (T_i^-1 * world).
TEST(OccupancyBuilder, ScanInARotatedSlamFrame) {
  core::WallMap walls(core::Box{Vec2(0, 0), Vec2(10, 10)});
  ASSERT_TRUE(walls.addWall(core::Segment{Vec2(5, 0), Vec2(5, 10)}).ok());
  const core::Pose2 t_i{2.0, 1.0, M_PI / 2};  // "<robot>/map" in "map"
  const core::Box fb = OccupancyBuilder::frameBounds(walls.bounds(), t_i, 0.0);
  EXPECT_NEAR(fb.min.x(), -1.0, 1e-9);
  EXPECT_NEAR(fb.min.y(), -8.0, 1e-9);
  EXPECT_NEAR(fb.max.x(), 9.0, 1e-9);
  EXPECT_NEAR(fb.max.y(), 2.0, 1e-9);
  OccupancyBuilder g(fb, 0.05);
  LidarParams lp;
  lp.rays = 720;
  lp.noise_sigma = 0.0;
  const core::Pose2 world_pose{2.0, 1.0, 0.3};
  ScanBuffer scan;
  castScan(walls, world_pose, {}, lp, nullptr, scan);
  insertScan(g, scan, t_i.inverse().compose(world_pose));
  // World (5, 1) is (0, -3) in the robot's frame; world (5, 4) is (3, -3).
  EXPECT_TRUE(occupiedNear(g, Vec2(0.0, -3.0), 0.06));
  EXPECT_TRUE(occupiedNear(g, Vec2(3.0, -3.0), 0.06));
  EXPECT_FALSE(occupiedNear(g, Vec2(-3.0, 0.0), 1.0));  // where the wall would be without T_i
  EXPECT_EQ(at(g, Vec2(0.0, -1.5)), 0);     // between the robot and the wall
  EXPECT_EQ(at(g, Vec2(0.0, -4.0)), -1);    // behind the wall
  // Every occupied cell is on the wall (y = -3 in the frame, within a cell).
  const auto& grid = g.grid();
  for (std::uint32_t y = 0; y < grid.height; ++y) {
    for (std::uint32_t x = 0; x < grid.width; ++x) {
      if (grid.at(x, y) != 100) continue;
      const double cy = grid.origin.y + (y + 0.5) * grid.resolution;
      ASSERT_NEAR(cy, -3.0, 0.051) << x << "," << y;
    }
  }
}

}  // namespace
}  // namespace pecman::world
