// Properties of wall extraction on synthetic SLAM-like buildings (noise,
// ragged faces, diagonal partitions, furniture), for several parameter sets.
#include <gtest/gtest.h>

#include <cstdio>

#include "central/mapping/grid_walls.hpp"
#include "central/mapping/testing/synthetic_grid.hpp"
#include "tests/unit/mapping/wall_checks.hpp"

namespace pecman::mapping {
namespace {

struct Case {
  const char* name;
  double tolerance_cells;
  bool unknown_is_wall;
  core::Pose2 origin;
  core::Pose2 transform;
};

class GridWallsProperty : public ::testing::TestWithParam<Case> {};

TEST_P(GridWallsProperty, WallsFollowTheWallCellsAndLeaveFreeSpaceOpen) {
  const Case c = GetParam();
  testing::BuildingParams bp;
  bp.size = 700;
  bp.seed = 3;
  auto g = testing::makeBuilding(bp);
  g.origin = c.origin;
  if (c.unknown_is_wall) testing::fillRect(g, 300, 280, 470, 420, -1);  // an unexplored hole
  ExtractParams p;
  p.tolerance = c.tolerance_cells * g.resolution;
  p.unknown_is_wall = c.unknown_is_wall;
  p.transform = c.transform;
  auto walls = extractWalls(g, p);
  ASSERT_TRUE(walls.ok()) << walls.error().message;
  test::WallChecks check(g, p, *walls);
  ASSERT_TRUE(check.ok());
  const double tol = c.tolerance_cells;
  // With unknown_is_wall the walls run along the free side of the wall cells.
  const double side = c.unknown_is_wall ? 1.0 : 0.0;
  std::printf("%s: %zu walls; wall->cells %.2f, face cells->walls %.2f, intrusion %.2f cells\n",
              c.name, walls->segments.size(), check.wallToCells(), check.boundaryToWalls(),
              check.worstIntrusion(4000, 5));
  // Every wall point is near a wall cell: RDP tolerance plus a cell (refit
  // vertices may sit between cells).
  EXPECT_LE(check.wallToCells(), tol + 1.0 + side) << c.name;
  // Every wall cell on a face is explained by a wall: tolerance for the
  // polygon, tolerance for a removed duplicate face, a cell for short pieces.
  EXPECT_LE(check.boundaryToWalls(), 2.0 * tol + 1.0 + side) << c.name << " " << check.worstCell();
  // Walls do not cut into free space by more than the tolerance and a cell.
  EXPECT_GE(check.worstIntrusion(4000, 5), -(tol + 1.0 + side)) << c.name;
  // Deterministic.
  auto again = extractWalls(g, p);
  ASSERT_TRUE(again.ok());
  ASSERT_EQ(again->segments.size(), walls->segments.size());
  for (std::size_t i = 0; i < walls->segments.size(); ++i) {
    EXPECT_EQ(again->segments[i].a, walls->segments[i].a);
    EXPECT_EQ(again->segments[i].b, walls->segments[i].b);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Buildings, GridWallsProperty,
    ::testing::Values(Case{"default", 1.5, false, {}, {}}, Case{"fine", 1.0, false, {}, {}},
                      Case{"coarse", 3.0, false, {}, {}},
                      Case{"unknown_is_wall", 1.5, true, {}, {}},
                      Case{"rotated", 1.5, false, {-10.0, 4.0, 2.5}, {3.0, -7.0, -1.0}}),
    [](const ::testing::TestParamInfo<Case>& param) { return std::string(param.param.name); });

}  // namespace
}  // namespace pecman::mapping
