#include "shared/core/walls_io.hpp"
#include "tests/unit/support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

namespace pecman::core {
namespace {

std::string errorOf(std::string_view text) {
  auto r = parseWalls(text, "test.walls");
  EXPECT_FALSE(r.ok()) << "expected an error for:\n" << text;
  return r.ok() ? std::string() : r.error().message;
}

TEST(WallsIo, ParsesCommentsBlankLinesAndOrigin) {
  auto r = parseWalls("# a map\n\nbounds 32 16   # metres\n  1 2 3 4\n\n5 6 7 8\n", "m");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->size(), 2u);
  EXPECT_DOUBLE_EQ(r->bounds().width(), 32.0);
  EXPECT_DOUBLE_EQ(r->wall(1).b.y(), 8.0);
  auto o = parseWalls("bounds 10 10\norigin -5 -5\n-4 -4 4 4", "m");
  ASSERT_TRUE(o.ok()) << o.error().message;
  EXPECT_DOUBLE_EQ(o->bounds().min.x(), -5.0);
  EXPECT_EQ(o->size(), 1u);
}

TEST(WallsIo, ErrorsNameSourceLineAndExpectation) {
  EXPECT_EQ(errorOf(""), "test.walls:1: expected 'bounds W H' but the input has no bounds line");
  EXPECT_EQ(errorOf("# only a comment\n"),
            "test.walls:2: expected 'bounds W H' but the input has no bounds line");
  EXPECT_EQ(errorOf("1 2 3 4\n"),
            "test.walls:1: expected 'bounds W H' (map size in metres) before any wall, got '1'");
  EXPECT_EQ(errorOf("bounds 10\n"), "test.walls:1: expected 'bounds W H' with 2 numbers, got 1");
  EXPECT_EQ(errorOf("bounds 10 abc\n"),
            "test.walls:1: expected a finite number for bounds, got 'abc'");
  EXPECT_EQ(errorOf("bounds -1 5\n"), "test.walls:1: expected bounds W H with 0 < W, H <= 100000 m");
  EXPECT_EQ(errorOf("bounds 10 10\n1 2 3\n"),
            "test.walls:2: expected a wall 'x1 y1 x2 y2' (4 numbers), got 3 fields");
  EXPECT_EQ(errorOf("bounds 10 10\n\n1 2 3 4 5\n"),
            "test.walls:3: expected a wall 'x1 y1 x2 y2' (4 numbers), got 5 fields");
  EXPECT_EQ(errorOf("bounds 10 10\n1 2 nan 4\n"), "test.walls:2: expected a finite number, got 'nan'");
  EXPECT_EQ(errorOf("bounds 10 10\n1 2 inf 4\n"), "test.walls:2: expected a finite number, got 'inf'");
  EXPECT_EQ(errorOf("bounds 10 10\n1 2 1e999 4\n"),
            "test.walls:2: expected a finite number, got '1e999'");
  EXPECT_NE(errorOf("bounds 10 10\n1 2 11 4\n").find("test.walls:2: wall (1, 2)-(11, 4) lies outside"),
            std::string::npos);
  EXPECT_EQ(errorOf("bounds 10 10\n1 1 2 2\nbounds 5 5\n"), "test.walls:3: 'bounds' given twice");
  EXPECT_EQ(errorOf("bounds 10 10\n1 1 2 2\norigin 1 1\n"),
            "test.walls:3: 'origin X Y' must directly follow 'bounds'");
  EXPECT_EQ(errorOf("bounds 1e9 10\n"), "test.walls:1: expected bounds W H with 0 < W, H <= 100000 m");
}

// Fuzz finding (tests/fuzz/regressions/walls_text/huge_origin): an origin of
// 1e300 was accepted, the bounds lost their width to rounding and
// formatWalls wrote "bounds 0 1", which does not parse.
TEST(WallsIo, HugeOriginIsRejectedAndLargeOriginsRoundTrip) {
  EXPECT_EQ(errorOf("bounds 1 1\norigin 1e300 0\n"),
            "test.walls:2: expected origin X Y with |X|, |Y| <= 1000000 m");
  EXPECT_EQ(errorOf("bounds 1 1\norigin 0 -1000001\n"),
            "test.walls:2: expected origin X Y with |X|, |Y| <= 1000000 m");
  auto r = parseWalls("bounds 0.5 2\norigin 1000000 -1000000\n", "m");
  ASSERT_TRUE(r.ok()) << r.error().message;
  auto again = parseWalls(formatWalls(*r), "formatted");
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_EQ(again->bounds().min, r->bounds().min);
  EXPECT_EQ(again->bounds().max, r->bounds().max);
}

TEST(WallsIo, WindowsLineEndingsAndTabs) {
  auto r = parseWalls("bounds\t10 10\r\n1\t1 2 2\r\n", "m");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->size(), 1u);
}

TEST(WallsIo, FormatRoundTripsExactly) {
  auto r = parseWalls("bounds 32.5 20\n0.1 0.2 0.30000000000000004 19.999\n3 3 3 3\n", "m");
  ASSERT_TRUE(r.ok());
  auto again = parseWalls(formatWalls(*r), "formatted");
  ASSERT_TRUE(again.ok()) << again.error().message;
  ASSERT_EQ(again->size(), r->size());
  for (std::size_t i = 0; i < r->size(); ++i) {
    EXPECT_EQ(again->wall(i).a, r->wall(i).a);
    EXPECT_EQ(again->wall(i).b, r->wall(i).b);
  }
  EXPECT_EQ(formatWalls(*again), formatWalls(*r));
}

TEST(WallsIo, FilesLoadSaveAndMissingFile) {
  const std::string path = ::testing::TempDir() + "walls_io_test.walls";
  auto r = parseWalls("bounds 8 8\n1 1 7 7\n", "m");
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(saveWallsFile(*r, path).ok());
  auto loaded = loadWallsFile(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->size(), 1u);
  std::remove(path.c_str());
  auto missing = loadWallsFile("/nonexistent/dir/x.walls");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message, "/nonexistent/dir/x.walls: cannot open: no such file");
}

// Issue 14: `--walls /dev/zero` ran until killed (RSS 1.8 GB); a FIFO blocked forever.
TEST(WallsIo, DevicesAndFifosAreRefusedWithoutReading) {
  test_support::expectDevicesAndFifosRefused([](const std::string& p) { return loadWallsFile(p); });
}

// The YAML loaders accept a UTF-8 BOM; the walls format now does too.
TEST(WallsIo, Utf8BomIsSkipped) {
  auto r = parseWalls(
      "\xEF\xBB\xBF"
      "bounds 8 8\n1 1 7 7\n",
      "m");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->size(), 1u);
  // Only at the very start: elsewhere it is not a number.
  EXPECT_FALSE(parseWalls("bounds 8 8\n\xEF\xBB\xBF"
                          "1 1 7 7\n",
                          "m")
                   .ok());
}

TEST(WallsIo, ControlBytesInErrorsAreEscaped) {
  auto r = parseWalls("bounds 8 8\n1 1 7 \x1b[2J\n", "m");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "m:2: expected a finite number, got '\\x1b[2J'");
}

}  // namespace
}  // namespace pecman::core
