// pecman-onboard config input (issue 14): duplicate keys, devices and FIFOs,
// control bytes, and a supervisor with every e-stop source switched off.
#include <gtest/gtest.h>

#include <string>

#include "onboard/app/config.hpp"
#include "tests/unit/support/scratch_dir.hpp"

namespace pecman::onboard::app {
namespace {

std::string errorOf(const std::string& yaml) {
  auto c = parseConfig(yaml, "t.yaml");
  return c ? std::string("<accepted>") : c.error().message;
}

// A parser keeping the first of two equal keys (yaml-cpp did): an appended section that
// lowers the speed limit was silently ignored (still 1 m/s).
TEST(AppConfigInput, DuplicateSectionIsRefusedNamingBothLines) {
  EXPECT_EQ(errorOf("limiter: {max_v: 1.0}\nrobot: {name: r1}\nlimiter: {max_v: 0.3}\n"),
            "t.yaml:3: key 'limiter' given twice (first on line 1)");
}

TEST(AppConfigInput, DuplicateKeyInASectionIsRefusedEvenIfInvalid) {
  // The second value was not even validated ("ok" for 50 m/s).
  EXPECT_EQ(errorOf("robot:\n  max_speed: 1.0\n  max_speed: 50.0\n"),
            "t.yaml:3: key 'robot.max_speed' given twice (first on line 2)");
}

TEST(AppConfigInput, EmptyEstopSourceListIsRefused) {
  const std::string e = errorOf("supervisor:\n  enabled: []\n");
  EXPECT_EQ(
      e.rfind("t.yaml:2: supervisor.enabled: an empty list switches every e-stop source off", 0),
      0u)
      << e;
  // One source is still a choice the operator made.
  auto one = parseConfig("supervisor:\n  enabled: [external]\n", "t.yaml");
  ASSERT_TRUE(one.ok()) << one.error().message;
  EXPECT_EQ(one->control.supervisor.enabled, static_cast<std::uint32_t>(kReasonExternal));
}

TEST(AppConfigInput, DevicesAndFifosAreRefusedWithoutReading) {
  test_support::expectDevicesAndFifosRefused([](const std::string& p) { return loadConfig(p); });
}

TEST(AppConfigInput, OversizeFileIsRefusedBySize) {
  test_support::ScratchDir d;
  const std::string p = d.write("big.yaml", "# " + std::string(std::size_t{1} << 20, 'x') + "\n");
  auto c = loadConfig(p);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(
      c.error().message.find(p + ": file of 1048579 bytes is larger than the limit of 1048576"),
      std::string::npos)
      << c.error().message;
}

TEST(AppConfigInput, ControlBytesInErrorsAreEscaped) {
  EXPECT_EQ(errorOf("robot:\n  name: \"\\e[2J\"\n").find('\x1b'), std::string::npos);
  EXPECT_NE(errorOf("robot:\n  name: \"\\e[2J\"\n").find("'\\x1b[2J'"), std::string::npos)
      << errorOf("robot:\n  name: \"\\e[2J\"\n");
}

}  // namespace
}  // namespace pecman::onboard::app
