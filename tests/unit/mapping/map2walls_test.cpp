#include "central/mapping/tools/map2walls.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "central/mapping/grid_walls.hpp"
#include "central/mapping/map_image.hpp"
#include "central/mapping/map_loader.hpp"
#include "shared/core/walls_io.hpp"
#include "tests/unit/mapping/test_util.hpp"

namespace pecman::mapping::tools {
namespace {

struct Run {
  int status;
  std::string out, err;
};

Run run(const std::vector<std::string>& args) {
  std::vector<std::string> all(args.size() + 1);
  all[0] = std::string("pecman-map2walls");
  std::copy(args.begin(), args.end(), all.begin() + 1);
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  std::ostringstream out, err;
  const int status = map2wallsMain(static_cast<int>(argv.size()), argv.data(), out, err);
  return {status, out.str(), err.str()};
}

const std::string kBuilding = test::realMapsDir() + "/building_31.yaml";

TEST(Map2Walls, WritesALoadableWallsFileAndAPreview) {
  test::TempDir dir;
  const auto r =
      run({"--map", kBuilding, "--out", dir.file("b.walls"), "--png", dir.file("b.png")});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("693 x 648 cells"), std::string::npos) << r.out;
  auto walls = core::loadWallsFile(dir.file("b.walls"));
  ASSERT_TRUE(walls.ok()) << walls.error().message;
  EXPECT_NEAR(walls->bounds().min.x(), -26.0, 1e-9);
  EXPECT_NEAR(walls->bounds().min.y(), -11.0, 1e-9);
  EXPECT_NEAR(walls->bounds().width(), 34.65, 1e-9);
  EXPECT_NEAR(walls->bounds().height(), 32.4, 1e-9);
  auto map = loadMap(kBuilding);
  ASSERT_TRUE(map.ok());
  auto direct = extractWalls(map->grid, {});
  ASSERT_TRUE(direct.ok());
  ASSERT_EQ(walls->size(), direct->segments.size());
  EXPECT_EQ(walls->wall(7).a, direct->segments[7].a);  // 17 digits: exact round trip
  auto png = readFileBytes(dir.file("b.png"), 1 << 24);
  ASSERT_TRUE(png.ok());
  auto img = decodeMapImage(*png, "b.png");
  ASSERT_TRUE(img.ok()) << img.error().message;
  EXPECT_EQ(img->width, 1200u);  // 693 px enlarged to the default 1200 px side
  EXPECT_EQ(img->channels, 3u);
}

TEST(Map2Walls, TransformAndOptions) {
  test::TempDir dir;
  const auto r = run({"--map", kBuilding, "--out", dir.file("t.walls"), "--transform",
                      "100,-5,1.5707963267948966", "--tolerance", "0.1", "--min-length", "0.3",
                      "--unknown-is-wall"});
  ASSERT_EQ(r.status, 0) << r.err;
  auto walls = core::loadWallsFile(dir.file("t.walls"));
  ASSERT_TRUE(walls.ok()) << walls.error().message;
  // Rotated by 90 degrees about (0, 0) then moved: x' = 100 - y, y' = -5 + x.
  EXPECT_NEAR(walls->bounds().min.x(), 100.0 - (-11.0 + 32.4), 1e-6);
  EXPECT_NEAR(walls->bounds().max.x(), 100.0 + 11.0, 1e-6);
  EXPECT_NEAR(walls->bounds().min.y(), -5.0 - 26.0, 1e-6);
  EXPECT_GT(walls->size(), 100u);
}

TEST(Map2Walls, BadInputExitsWithStatus2AndAMessage) {
  test::TempDir dir;
  auto r = run({"--out", dir.file("x.walls")});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing required option --map"), std::string::npos) << r.err;
  r = run({"--map", kBuilding, "--out", dir.file("x.walls"), "--transform", "1,2"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--transform expects X,Y,YAW"), std::string::npos) << r.err;
  r = run({"--map", kBuilding, "--out", dir.file("x.walls"), "--colour", "red"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--colour"), std::string::npos) << r.err;
  r = run({"--map", dir.file("none.yaml"), "--out", dir.file("x.walls")});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(dir.file("none.yaml") + ": cannot open"), std::string::npos) << r.err;
  r = run({"--map", kBuilding, "--out", dir.file("x.walls"), "--tolerance", "-1"});
  EXPECT_EQ(r.status, 2);
  r = run({"--map", kBuilding, "--out", dir.file("no/such/dir/x.walls")});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("cannot write the walls file"), std::string::npos) << r.err;
  r = run({"--help"});
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("usage: pecman-map2walls"), std::string::npos);
}

std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Map2Walls, NeverOverwritesItsInputs) {
  test::TempDir dir;
  const std::string yaml = dir.file("b.yaml"), image = dir.file("building_31.png");
  std::filesystem::copy_file(kBuilding, yaml);
  std::filesystem::copy_file(test::realMapsDir() + "/building_31.png", image);
  const std::string yaml_text = fileText(yaml), image_bytes = fileText(image);
  ASSERT_FALSE(yaml_text.empty());
  struct Case {
    std::vector<std::string> args;
    std::string says;
  } cases[] = {
      {{"--map", yaml, "--out", yaml}, "--out " + yaml + " is the map (--map)"},
      {{"--map", yaml, "--out", dir.path().string() + "/./b.yaml"}, "is the map (--map)"},
      {{"--map", yaml, "--out", dir.file("x.walls"), "--png", image},
       "--png " + image + " is the map's image"},
      {{"--map", yaml, "--out", image}, "is the map's image"},
      {{"--map", yaml, "--out", dir.file("x.walls"), "--png", dir.file("x.walls")},
       "the same file"},
  };
  for (const Case& c : cases) {
    const auto r = run(c.args);
    EXPECT_EQ(r.status, 2) << c.says;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
    EXPECT_EQ(fileText(yaml), yaml_text);
    EXPECT_EQ(fileText(image), image_bytes);
    EXPECT_FALSE(std::filesystem::exists(dir.file("x.walls")));  // nothing written
  }
  ASSERT_EQ(::symlink(yaml.c_str(), dir.file("link.walls").c_str()), 0);
  EXPECT_EQ(run({"--map", yaml, "--out", dir.file("link.walls")}).status, 2);
  EXPECT_EQ(fileText(yaml), yaml_text);
}

}  // namespace
}  // namespace pecman::mapping::tools
