// pecman-world config input (issue 14): duplicate keys, devices and FIFOs
// as the config and as world.walls / world.map.
#include <gtest/gtest.h>

#include <string>

#include "tests/unit/support/scratch_dir.hpp"
#include "tools/world/world_builder.hpp"
#include "tools/world/world_config.hpp"

namespace pecman::world {
namespace {

std::string errorOf(const std::string& text) {
  const auto c = parseWorldConfig(text, "w.yaml", "/cfg");
  return c ? std::string("<accepted>") : c.error().message;
}

TEST(WorldConfigInput, DuplicateKeysAreRefusedNamingBothLines) {
  EXPECT_EQ(
      errorOf("world: {scenario: building}\nrobots: [{name: r1}]\nworld: {scenario: hospital}\n"),
      "w.yaml:3: key 'world' given twice (first on line 1)");
  EXPECT_EQ(errorOf("world: {scenario: building}\nrobots:\n  - name: r1\n    radius: 0.3\n"
                    "    radius: 50\n"),
            "w.yaml:5: key 'robots[0].radius' given twice (first on line 4)");
}

TEST(WorldConfigInput, ConfigDeviceAndFifoAreRefusedWithoutReading) {
  test_support::expectDevicesAndFifosRefused(
      [](const std::string& p) { return loadWorldConfig(p); });
}

TEST(WorldConfigInput, WallsAndMapDevicesAreRefusedNamingTheKey) {
  for (const std::string key : {"walls", "map"}) {
    const auto build = [&](const std::string& path) -> core::Result<BuiltWorld> {
      const auto c = parseWorldConfig(
          "world: {" + key + ": '" + path + "'}\nrobots: [{name: r1}]\n", "w.yaml", "/cfg");
      if (!c) return c.error();
      return buildWorld(*c);
    };
    test_support::expectDevicesAndFifosRefused(build, "w.yaml: world." + key + ": ");
  }
}

}  // namespace
}  // namespace pecman::world
