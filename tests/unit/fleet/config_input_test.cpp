// pecman-central config input (issue 14): duplicate keys, devices and FIFOs,
// and geometry the server cannot use (coordinates, bounds, grid memory).
#include <gtest/gtest.h>

#include <string>

#include "central/fleet/config.hpp"
#include "tests/unit/support/scratch_dir.hpp"

namespace pecman::fleet {
namespace {

std::string errorOf(const std::string& yaml) {
  auto c = parseConfig(yaml, "t.yaml");
  return c ? std::string("<accepted>") : c.error().message;
}

TEST(FleetConfigInput, DuplicateKeysAreRefusedNamingBothLines) {
  EXPECT_EQ(errorOf("robot:\n  max_speed: 1.0\n  max_speed: 50.0\nrobots: [{name: r1}]\n"),
            "t.yaml:3: key 'robot.max_speed' given twice (first on line 2)");
  EXPECT_EQ(errorOf("robots: [{name: r1}]\nplanning: {seed: 1}\nrobots: [{name: r2}]\n"),
            "t.yaml:3: key 'robots' given twice (first on line 1)");
  EXPECT_EQ(errorOf("robots:\n  - name: r1\n    transform: {x: 1, x: 2}\n"),
            "t.yaml:3: key 'robots[0].transform.x' given twice (first on line 3)");
}

TEST(FleetConfigInput, DevicesAndFifosAreRefusedWithoutReading) {
  test_support::expectDevicesAndFifosRefused([](const std::string& p) { return loadConfig(p); });
}

// 1e300 passed; every map from that robot was then rejected each second
// while plans kept going out.
TEST(FleetConfigInput, TransformOutOfRangeIsRefused) {
  for (const char* key : {"x", "y"}) {
    const std::string e =
        errorOf(std::string("robots:\n  - name: r1\n    transform: {") + key + ": 1e300}\n");
    EXPECT_NE(e.find(std::string("robots[0].transform.") + key + "': expected metres within +-1e6"),
              std::string::npos)
        << e;
  }
  EXPECT_NE(errorOf("robots:\n  - name: r1\n    transform: {yaw: 1e9}\n")
                .find("robots[0].transform.yaw': expected radians within +-100"),
            std::string::npos);
  EXPECT_EQ(errorOf("robots:\n  - name: r1\n    transform: {x: 1e6, y: -1e6, yaw: 3}\n"),
            "<accepted>");
}

TEST(FleetConfigInput, BoundsOutOfRangeAreRefused) {
  const std::string e =
      errorOf("planning: {bounds: [-1e9, -1e9, 1e9, 1e9]}\nrobots: [{name: r}]\n");
  EXPECT_NE(e.find("planning.bounds': expected coordinates within +-1e6"), std::string::npos) << e;
  const std::string w = errorOf("planning: {bounds: [-6e5, 0, 6e5, 10]}\nrobots: [{name: r}]\n");
  EXPECT_NE(w.find("planning.bounds': expected a width and height of at most 100000 m"),
            std::string::npos)
      << w;
}

TEST(FleetConfigInput, WallCellOutOfRangeIsRefused) {
  EXPECT_NE(errorOf("planning: {wall_cell: 1e-6}\nrobots: [{name: r}]\n")
                .find("planning.wall_cell': expected metres in [0.01, 1000]"),
            std::string::npos);
}

// Bounds and cells that each pass can still ask for gigabytes of grids
// (WallMap and tree cells, per robot): the total is bounded from the config.
TEST(FleetConfigInput, GridMemoryIsBoundedFromTheConfig) {
  const std::string big = "planning: {bounds: [-5000, -5000, 5000, 5000], wall_cell: 0.01}\n";
  const std::string e = errorOf(big + "robots: [{name: a}, {name: b}, {name: c}]\n");
  EXPECT_NE(e.find("planning.max_grid_mb': the grids for 3 robots need 1388 MiB, more than 1024"),
            std::string::npos)
      << e;
  // The same area for 2 robots (989 MiB), or 3 with a raised bound, passes.
  EXPECT_EQ(errorOf(big + "robots: [{name: a}, {name: b}]\n"), "<accepted>");
  EXPECT_EQ(errorOf("planning: {bounds: [-5000, -5000, 5000, 5000], wall_cell: 0.01, max_grid_mb: "
                    "2000}\nrobots: [{name: a}, {name: b}, {name: c}]\n"),
            "<accepted>");
  EXPECT_EQ(
      errorOf("planning: {bounds: [-500, -500, 500, 500], wall_cell: 1}\nrobots: [{name: r}]\n"),
      "<accepted>");
}

TEST(FleetConfigInput, GoalOutOfRangeIsRefused) {
  EXPECT_NE(errorOf("robots:\n  - name: r1\n    goal: [1e300, 0]\n").find("robots[0].goal"),
            std::string::npos);
}

}  // namespace
}  // namespace pecman::fleet
