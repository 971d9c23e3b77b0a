// gridToWallMap: occupied cells -> short segments (the onboard's known walls).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "onboard/app/grid_walls.hpp"

namespace pecman::onboard::app {
namespace {

struct Grid {
  std::uint32_t w, h;
  std::vector<std::int8_t> cells;
  Grid(std::uint32_t w_, std::uint32_t h_) : w(w_), h(h_), cells(std::size_t{w_} * h_, 0) {}
  void set(std::uint32_t x, std::uint32_t y, std::int8_t v = 100) { cells[std::size_t{y} * w + x] = v; }
  GridView view(double res = 0.1, core::Pose2 origin = {}) const {
    GridView g;
    g.width = w;
    g.height = h;
    g.resolution = res;
    g.origin = origin;
    g.data = cells.data();
    g.size = cells.size();
    return g;
  }
};

TEST(GridWalls, RoomOutlineBecomesFourSegments) {
  Grid g(50, 30);
  for (std::uint32_t x = 0; x < 50; ++x) g.set(x, 0), g.set(x, 29);
  for (std::uint32_t y = 0; y < 30; ++y) g.set(0, y), g.set(49, y);
  GridWallStats st;
  auto m = gridToWallMap(g.view(), GridWallParams{}, &st);
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(st.horizontal, 2u);
  EXPECT_EQ(st.vertical, 2u);  // the side columns minus the corner cells
  EXPECT_EQ(m->size(), 4u);
  EXPECT_EQ(st.occupied, 2u * 50 + 2u * 28);
  // A point on the bottom wall is explained, the room centre is not.
  EXPECT_LT(m->nearestWallDistance(core::Vec2(2.5, 0.05)), 0.06);
  EXPECT_NEAR(m->nearestWallDistance(core::Vec2(2.5, 1.5)), 1.45, 0.01);
}

TEST(GridWalls, ThresholdUnknownAndIsolatedCells) {
  Grid g(10, 10);
  g.set(3, 3, 64);   // below the default threshold 65
  g.set(4, 4, -1);   // unknown
  g.set(7, 2, 65);   // isolated: a point segment
  GridWallStats st;
  auto m = gridToWallMap(g.view(), GridWallParams{}, &st);
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->size(), 1u);
  EXPECT_EQ(st.vertical, 1u);
  EXPECT_NEAR(m->nearestWallDistance(core::Vec2(0.75, 0.25)), 0.0, 1e-9);  // cell (7,2) centre
  GridWallParams p;
  p.occupied_threshold = 60;
  auto m2 = gridToWallMap(g.view(), p);
  ASSERT_TRUE(m2.ok());
  EXPECT_EQ(m2->size(), 2u);
}

TEST(GridWalls, DiagonalWallIsExplainedAlongItsLength) {
  Grid g(20, 20);
  for (std::uint32_t i = 0; i < 20; ++i) g.set(i, i);
  auto m = gridToWallMap(g.view(0.05), GridWallParams{});
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->size(), 20u);  // one point per cell
  for (double s = 0.05; s < 0.95; s += 0.013) {
    // Points on the true diagonal stay within resolution/sqrt(2) of a cell centre.
    EXPECT_LE(m->nearestWallDistance(core::Vec2(s, s)), 0.05 / std::sqrt(2.0) + 1e-9) << s;
  }
}

TEST(GridWalls, OriginPoseIsApplied) {
  Grid g(10, 1);
  for (std::uint32_t x = 0; x < 10; ++x) g.set(x, 0);
  const core::Pose2 origin{5.0, -2.0, M_PI / 2.0};  // grid x axis along map +y
  auto m = gridToWallMap(g.view(0.1, origin), GridWallParams{});
  ASSERT_TRUE(m.ok());
  ASSERT_EQ(m->size(), 1u);
  const core::Segment& s = m->wall(0);
  EXPECT_NEAR(s.a.x(), 5.0 - 0.05, 1e-9);
  EXPECT_NEAR(s.a.y(), -2.0 + 0.05, 1e-9);
  EXPECT_NEAR(s.b.y(), -2.0 + 0.95, 1e-9);
}

TEST(GridWalls, ErrorsNameTheField) {
  Grid g(4, 4);
  GridView v = g.view();
  v.size = 15;
  auto e1 = gridToWallMap(v, GridWallParams{});
  ASSERT_FALSE(e1.ok());
  EXPECT_EQ(e1.error().message, "OccupancyGrid: data has 15 cells but width*height = 16");
  v = g.view(0.0);
  auto e2 = gridToWallMap(v, GridWallParams{});
  ASSERT_FALSE(e2.ok());
  EXPECT_NE(e2.error().message.find("info.resolution"), std::string::npos);
  GridWallParams small;
  small.max_cells = 10;
  EXPECT_NE(gridToWallMap(g.view(), small).error().message.find("perception.max_map_cells"), std::string::npos);
  for (std::uint32_t x = 0; x < 4; x += 2) g.set(x, 0), g.set(x, 2);
  GridWallParams few;
  few.max_walls = 3;
  auto e3 = gridToWallMap(g.view(), few);
  ASSERT_FALSE(e3.ok());
  EXPECT_NE(e3.error().message.find("perception.max_walls"), std::string::npos);
  v = g.view(0.1, core::Pose2{std::nan(""), 0.0, 0.0});
  EXPECT_NE(gridToWallMap(v, GridWallParams{}).error().message.find("info.origin"), std::string::npos);
}

}  // namespace
}  // namespace pecman::onboard::app
