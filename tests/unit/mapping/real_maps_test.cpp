// The four real maps of tests/data/maps (see SOURCES.md there): the loader
// against independently computed numbers, and properties of the extracted
// walls that can fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <opencv2/imgproc.hpp>

#include "central/mapping/grid_walls.hpp"
#include "central/mapping/map_loader.hpp"
#include "central/mapping/map_walls.hpp"
#include "tests/unit/mapping/test_util.hpp"
#include "tests/unit/mapping/wall_checks.hpp"

namespace pecman::mapping {
namespace {

using core::Vec2;

struct FreePoint {
  Vec2 p;
  double radius;  ///< [m] the grid is free within this radius (checked)
};

struct RealMap {
  const char* name;
  std::uint32_t width, height;
  double resolution;
  core::Pose2 origin;
  double occupied, free, unknown;  ///< fractions, SOURCES.md (notes/check_maps.py)
  std::vector<FreePoint> inside;   ///< picked from the image: rooms and corridors
  std::size_t min_walls, max_walls;
};

// Free points: cells with at least `radius` of free space around them, found
// with a distance transform of the free cells and checked by eye in the
// previews (docs/img/mapping-*.png). Wall ranges: see docs/MAPPING.md.
const std::vector<RealMap>& realMaps() {
  static const std::vector<RealMap> maps = {
      {"building_31",
       693,
       648,
       0.05,
       {-26, -11, 0},
       0.0391,
       0.9599,
       0.0010,
       {{{0.23, 1.58}, 5.5},
        {{-3.52, 1.28}, 2.2},
        {{4.03, -3.47}, 2.3},
        {{-14.52, -2.53}, 1.2},
        {{0.38, 11.58}, 5.5}},
       900,
       1900},
      {"intel",
       579,
       581,
       0.1,
       {0, 0, 0},
       0.0890,
       0.5736,
       0.3374,
       {{{11.05, 8.75}, 3.0},
        {{39.45, 8.05}, 2.0},
        {{9.75, 44.85}, 3.2},
        {{44.75, 35.75}, 2.5},
        {{33.25, 47.55}, 3.1},
        {{35.05, 29.95}, 1.3}},
       1600,
       3400},
      {"warehouse",
       1006,
       1674,
       0.03,
       {-15.1, -25, 0},
       0.0184,
       0.8446,
       0.1371,
       {{{-12.45, -22.41}, 2.3},
        {{2.08, -20.48}, 2.8},
        {{-3.05, 3.06}, 4.7},
        {{11.22, 13.84}, 3.5},
        {{-0.56, 22.14}, 2.8},
        {{-6.12, -12.42}, 1.7}},
       800,
       1800},
      {"willow-2010-02-18-0.10",
       566,
       608,
       0.1,
       {0, 0, 0},
       0.0016,
       0.3173,
       0.6811,
       {{{17.45, 16.35}, 1.9},
        {{20.25, 38.45}, 2.0},
        {{41.85, 39.85}, 1.8},
        {{29.95, 8.85}, 1.6},
        {{34.85, 16.35}, 1.7}},
       50,
       544},
  };
  return maps;
}

const LoadedMap& load(const std::string& name) {
  static std::map<std::string, LoadedMap> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    auto m = loadMap(test::realMapsDir() + "/" + name + ".yaml");
    EXPECT_TRUE(m.ok()) << m.error().message;
    it = cache.emplace(name, m.ok() ? std::move(*m) : LoadedMap{}).first;
  }
  return it->second;
}

// All cells whose centre lies within r of p are free.
bool freeDisc(const core::OccupancyGrid& g, const Vec2& p, double r) {
  const int cx = static_cast<int>((p.x() - g.origin.x) / g.resolution);
  const int cy = static_cast<int>((p.y() - g.origin.y) / g.resolution);
  const int n = static_cast<int>(r / g.resolution) + 1;
  for (int y = cy - n; y <= cy + n; ++y) {
    for (int x = cx - n; x <= cx + n; ++x) {
      const Vec2 c(g.origin.x + (x + 0.5) * g.resolution, g.origin.y + (y + 0.5) * g.resolution);
      if (core::dist(c, p) > r) continue;
      if (x < 0 || y < 0 || x >= static_cast<int>(g.width) || y >= static_cast<int>(g.height) ||
          g.at(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y)) != 0) {
        return false;
      }
    }
  }
  return true;
}

double totalLength(const std::vector<core::Segment>& s) {
  double l = 0.0;
  for (const auto& w : s) l += w.length();
  return l;
}

class RealMaps : public ::testing::TestWithParam<std::size_t> {};

TEST_P(RealMaps, LoaderMatchesTheIndependentCheck) {
  const RealMap& m = realMaps()[GetParam()];
  const LoadedMap& map = load(m.name);
  const auto& g = map.grid;
  ASSERT_EQ(g.width, m.width);
  ASSERT_EQ(g.height, m.height);
  EXPECT_DOUBLE_EQ(g.resolution, m.resolution);
  EXPECT_DOUBLE_EQ(g.origin.x, m.origin.x);
  EXPECT_DOUBLE_EQ(g.origin.y, m.origin.y);
  EXPECT_DOUBLE_EQ(g.origin.yaw, m.origin.yaw);
  double occ = 0, fre = 0, unk = 0;
  for (const std::int8_t v : g.data) (v == 100 ? occ : v == 0 ? fre : unk) += 1;
  EXPECT_EQ(unk, static_cast<double>(std::count(g.data.begin(), g.data.end(), -1)));  // trinary
  const double n = static_cast<double>(g.data.size());
  EXPECT_NEAR(occ / n, m.occupied, 5e-5);
  EXPECT_NEAR(fre / n, m.free, 5e-5);
  EXPECT_NEAR(unk / n, m.unknown, 5e-5);
}

TEST_P(RealMaps, WallsFollowOccupiedCellsAndFreePointsKeepClearance) {
  const RealMap& m = realMaps()[GetParam()];
  const auto& g = load(m.name).grid;
  ExtractParams p;
  auto walls = extractWalls(g, p);
  ASSERT_TRUE(walls.ok()) << walls.error().message;
  test::WallChecks check(g, p, *walls);
  ASSERT_TRUE(check.ok());
  const double tol = 1.5;  // cells, the default
  std::printf("%s: %zu walls, %.1f m; wall->cells %.2f, face cells->walls %.2f, intrusion %.2f\n",
              m.name, walls->segments.size(), totalLength(walls->segments), check.wallToCells(),
              check.boundaryToWalls(), check.worstIntrusion(20000, 9));
  EXPECT_LE(check.wallToCells(), tol + 1.0);
  EXPECT_LE(check.boundaryToWalls(), 2.0 * tol + 1.0);
  EXPECT_GE(check.worstIntrusion(20000, 9), -(tol + 1.0));
  for (const FreePoint& f : m.inside) {
    ASSERT_TRUE(freeDisc(g, f.p, f.radius)) << m.name << ": bad pick " << f.p.transpose();
    EXPECT_GE(check.map().nearestWallDistance(f.p), f.radius - (tol + 1.0) * g.resolution)
        << m.name << " at " << f.p.transpose();
  }
  EXPECT_GE(walls->segments.size(), m.min_walls) << m.name;
  EXPECT_LE(walls->segments.size(), m.max_walls) << m.name;
}

INSTANTIATE_TEST_SUITE_P(Maps, RealMaps, ::testing::Range<std::size_t>(0, 4),
                         [](const ::testing::TestParamInfo<std::size_t>& param) {
                           std::string n = realMaps()[param.param].name;
                           return n.substr(0, n.find('-'));
                         });

TEST(RealMapsBuilding31, OutsideStaysFree) {
  const auto& g = load("building_31").grid;
  auto walls = extractWalls(g, {});
  ASSERT_TRUE(walls.ok());
  auto map = toWallMap(*walls);
  ASSERT_TRUE(map.ok());
  // Points outside the building (the outside is white): below it and left of it.
  for (const FreePoint& f : std::vector<FreePoint>{{{-8.27, -8.53}, 2.3},
                                                   {{5.78, -8.53}, 2.3},
                                                   {{-21.02, -8.28}, 2.5},
                                                   {{-24.07, -2.97}, 1.7},
                                                   {{-24.48, 6.57}, 1.4}}) {
    ASSERT_TRUE(freeDisc(g, f.p, f.radius)) << f.p.transpose();
    EXPECT_GE(map->nearestWallDistance(f.p), f.radius - 2.5 * g.resolution) << f.p.transpose();
  }
  // The bottom image row is free from side to side, and so is a path along it:
  // no wall closes the map at its edge.
  for (std::uint32_t x = 0; x < g.width; ++x) ASSERT_EQ(g.at(x, 0), 0) << x;
  const double y = g.origin.y + 0.5 * g.resolution;
  EXPECT_TRUE(map->segmentClear(Vec2(-25.97, y), Vec2(8.6, y), 0.0));
  // And the building is there: the long bottom wall blocks a path from outside in.
  EXPECT_FALSE(map->segmentClear(Vec2(0.23, 1.58), Vec2(8.62, -10.97), 0.0));
}

TEST(RealMapsWillow, FaintWallsNeedUnknownIsWall) {
  const auto& g = load("willow-2010-02-18-0.10").grid;
  auto plain = extractWalls(g, {});
  ASSERT_TRUE(plain.ok());
  ExtractParams p;
  p.unknown_is_wall = true;
  auto outline = extractWalls(g, p);
  ASSERT_TRUE(outline.ok());
  const double plain_len = totalLength(plain->segments);
  const double outline_len = totalLength(outline->segments);
  std::printf("willow: %zu walls %.1f m plain; %zu walls %.1f m with unknown_is_wall\n",
              plain->segments.size(), plain_len, outline->segments.size(), outline_len);
  // 544 occupied cells, mostly specks: very little wall without the option...
  EXPECT_LT(plain_len, 50.0);
  // ...and the whole outline with it (the building is about 56 x 60 m with rooms).
  EXPECT_GT(outline_len, 1000.0);
  EXPECT_GT(outline->segments.size(), 10 * plain->segments.size() / 2);
  test::WallChecks check(g, p, *outline);
  ASSERT_TRUE(check.ok());
  std::printf("willow outline: wall->cells %.2f, face cells->walls %.2f, intrusion %.2f\n",
              check.wallToCells(), check.boundaryToWalls(), check.worstIntrusion(20000, 3));
  // As the synthetic case: the outline runs along the free side of the wall cells.
  EXPECT_LE(check.wallToCells(), 1.5 + 2.0);
  EXPECT_LE(check.boundaryToWalls(), 2 * 1.5 + 2.0) << check.worstCell();
  EXPECT_GE(check.worstIntrusion(20000, 3), -(1.5 + 2.0));
}

TEST(RealMapsWillow, OutlineIsClosed) {
  const auto& g = load("willow-2010-02-18-0.10").grid;
  ExtractParams p;
  p.unknown_is_wall = true;
  auto walls = extractWalls(g, p);
  ASSERT_TRUE(walls.ok());
  // Rasterise the walls (8-connected lines) and flood-fill 4-connected from
  // points inside: the fill must not reach the image edge.
  cv::Mat raster(static_cast<int>(g.height), static_cast<int>(g.width), CV_8UC1, cv::Scalar(0));
  auto cell = [&](const Vec2& q) {
    return cv::Point(static_cast<int>(std::floor((q.x() - g.origin.x) / g.resolution)),
                     static_cast<int>(std::floor((q.y() - g.origin.y) / g.resolution)));
  };
  for (const auto& s : walls->segments) cv::line(raster, cell(s.a), cell(s.b), 255, 1, cv::LINE_8);
  std::size_t free_cells = 0;
  for (const std::int8_t v : g.data) free_cells += v == 0;
  for (const Vec2& seed : {Vec2(17.45, 16.35), Vec2(20.25, 38.45), Vec2(41.85, 39.85)}) {
    cv::Mat fill = raster.clone();
    const int area = cv::floodFill(fill, cell(seed), 128, nullptr, 0, 0, 4);
    bool edge = false;
    for (int x = 0; x < fill.cols; ++x) {
      edge = edge || fill.at<std::uint8_t>(0, x) == 128 ||
             fill.at<std::uint8_t>(fill.rows - 1, x) == 128;
    }
    for (int y = 0; y < fill.rows; ++y) {
      edge = edge || fill.at<std::uint8_t>(y, 0) == 128 ||
             fill.at<std::uint8_t>(y, fill.cols - 1) == 128;
    }
    EXPECT_FALSE(edge) << "leak from " << seed.transpose();
    // The enclosed region is the building's free space (not a small pocket).
    EXPECT_GT(static_cast<double>(area), 0.5 * static_cast<double>(free_cells));
    EXPECT_LT(static_cast<double>(area), 1.2 * static_cast<double>(free_cells));
  }
}

TEST(RealMapsOneCall, LoadMapAsWallsMatchesTheSteps) {
  const std::string yaml = test::realMapsDir() + "/warehouse.yaml";
  ExtractParams p;
  p.transform = core::Pose2{5.0, 5.0, 0.5};
  auto map = loadMapAsWalls(yaml, p, 0.5);
  ASSERT_TRUE(map.ok()) << map.error().message;
  auto steps = extractWalls(load("warehouse").grid, p);
  ASSERT_TRUE(steps.ok());
  ASSERT_EQ(map->size(), steps->segments.size());
  EXPECT_EQ(map->wall(0).a, steps->segments[0].a);
  EXPECT_DOUBLE_EQ(map->bounds().min.x(), steps->bounds.min.x());
  EXPECT_DOUBLE_EQ(map->cellSize(), 0.5);
  p.closing_cells = -1;
  auto bad = loadMapAsWalls(yaml, p);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, yaml + ": wall extraction: closing_cells: expected 0..50");
}

// The same map as PNG, binary PGM and plain PGM (the hidden levinelobby map
// is a plain P2), and with a yaw of 3.14 (as the hidden stata_basement):
// the grids are identical and the walls are the rotated walls.
TEST(RealMapsEncodings, PngP5AndP2GiveTheSameGrid) {
  const auto& ref = load("building_31");
  auto bytes = readFileBytes(ref.image_path, 1 << 24);
  ASSERT_TRUE(bytes.ok());
  auto img = decodeMapImage(*bytes, ref.image_path);
  ASSERT_TRUE(img.ok());
  ASSERT_EQ(img->channels, 1u);
  std::vector<int> px(img->samples.begin(), img->samples.end());
  const int w = static_cast<int>(img->width), h = static_cast<int>(img->height);
  test::TempDir dir;
  test::writeFile(dir.file("b5.pgm"), test::pgmP5(w, h, 255, px));
  test::writeFile(dir.file("b2.pgm"), test::pgmP2(w, h, 255, px, 17));
  const std::string keys =
      "resolution: 0.05\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  test::writeFile(dir.file("b5.yaml"), "image: b5.pgm\norigin: [-26, -11, 0]\n" + keys);
  test::writeFile(dir.file("b2.yaml"), "image: b2.pgm\norigin: [-26, -11, 3.14]\n" + keys);
  auto p5 = loadMap(dir.file("b5.yaml"));
  auto p2 = loadMap(dir.file("b2.yaml"));
  ASSERT_TRUE(p5.ok()) << p5.error().message;
  ASSERT_TRUE(p2.ok()) << p2.error().message;
  EXPECT_EQ(p5->grid.data, ref.grid.data);
  EXPECT_EQ(p2->grid.data, ref.grid.data);
  auto straight = extractWalls(p5->grid, {});
  auto turned = extractWalls(p2->grid, {});
  ASSERT_TRUE(straight.ok() && turned.ok());
  ASSERT_EQ(straight->segments.size(), turned->segments.size());
  // Rotating about the origin corner by 3.14 rad.
  const core::Pose2 o5 = p5->grid.origin, o2 = p2->grid.origin;
  const core::Pose2 rot = o2.compose(o5.inverse());
  for (std::size_t i = 0; i < straight->segments.size(); ++i) {
    EXPECT_LT(core::dist(rot.apply(straight->segments[i].a), turned->segments[i].a), 1e-9);
  }
  auto map = toWallMap(*turned);
  ASSERT_TRUE(map.ok()) << map.error().message;
}

TEST(RealMapsIntel, ThresholdsMakeTheBackgroundUnknown) {
  const auto& m = load("intel");
  // Background grey 230: occ = 25/255 = 0.098, between 0.05 and 0.2.
  EXPECT_EQ(m.grid.at(0, 0), -1);
  EXPECT_DOUBLE_EQ(m.yaml.occupied_thresh, 0.2);
  EXPECT_DOUBLE_EQ(m.yaml.free_thresh, 0.05);
}

}  // namespace
}  // namespace pecman::mapping
