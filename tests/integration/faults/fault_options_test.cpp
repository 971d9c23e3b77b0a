// `pecman-sim run` fault options (tools/sim/fault_options.hpp) and
// FaultConfig::validate: values parsed, bad input named.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tools/sim/fault_options.hpp"

namespace pecman::tools {
namespace {

sim::FaultConfig parse(std::vector<std::string> args, int agents = 4) {
  args.insert(args.begin(), {"pecman-sim", "run"});
  std::vector<char*> argv;
  for (auto& s : args) argv.push_back(s.data());
  CliArgs a(static_cast<int>(argv.size()), argv.data(), 2);
  sim::FaultConfig f = parseFaultOptions(a, agents);
  a.finish();
  return f;
}

std::string error(std::vector<std::string> args) {
  try {
    parse(std::move(args));
  } catch (const CliError& e) {
    return e.what();
  }
  return "";
}

TEST(FaultOptions, DefaultsAreOff) {
  const sim::FaultConfig f = parse({});
  EXPECT_FALSE(f.any());
  EXPECT_EQ(describeFaults(f), "");
}

TEST(FaultOptions, ParsesDropKillRestart) {
  const sim::FaultConfig f =
      parse({"--drop-rate", "0.2", "--kill-planner", "12.5,2@3", "--restart", "2@4.5", "--plan-timeout", "0.2"});
  EXPECT_DOUBLE_EQ(f.drop_rate, 0.2);
  EXPECT_DOUBLE_EQ(f.plan_timeout, 0.2);
  ASSERT_EQ(f.kills.size(), 2u);
  EXPECT_EQ(f.kills[0].agent, 0);
  EXPECT_DOUBLE_EQ(f.kills[0].at, 12.5);
  EXPECT_LT(f.kills[0].restart, 0.0);
  EXPECT_EQ(f.kills[1].agent, 2);
  EXPECT_DOUBLE_EQ(f.kills[1].restart, 4.5);
  EXPECT_EQ(describeFaults(f),
            "drop 20%, planner 0 killed at 12.5 s, planner 2 killed at 3 s (restart 4.5 s), e-stop after 0.2 s "
            "without a plan");
}

TEST(FaultOptions, BadValuesNameTheOption) {
  EXPECT_NE(error({"--drop-rate", "1.5"}).find("--drop-rate"), std::string::npos);
  EXPECT_NE(error({"--kill-planner", "4@1"}).find("agent '4'"), std::string::npos);
  EXPECT_NE(error({"--kill-planner", "1@x"}).find("time 'x'"), std::string::npos);
  EXPECT_NE(error({"--kill-planner", "-3"}).find("--kill-planner"), std::string::npos);
  EXPECT_NE(error({"--restart", "1@3"}).find("no --kill-planner"), std::string::npos);
  EXPECT_NE(error({"--kill-planner", "1@3", "--restart", "1@2"}).find("not after its kill"), std::string::npos);
  EXPECT_NE(error({"--plan-timeout", "0"}).find("--plan-timeout"), std::string::npos);
}

TEST(FaultConfigValidate, NamesTheField) {
  sim::FaultConfig f;
  f.drop_rate = -0.1;
  EXPECT_NE(f.validate(4).error().message.find("drop_rate"), std::string::npos);
  f.drop_rate = 0.0;
  f.kills.push_back({5, 1.0, -1.0});
  EXPECT_NE(f.validate(4).error().message.find("agent index"), std::string::npos);
  f.kills[0] = {1, 2.0, 1.0};
  EXPECT_NE(f.validate(4).error().message.find("restart"), std::string::npos);
  f.kills[0] = {1, 2.0, 3.0};
  EXPECT_TRUE(f.validate(4).ok());
}

}  // namespace
}  // namespace pecman::tools
