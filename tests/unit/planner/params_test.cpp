#include <gtest/gtest.h>

#include "central/planner/params.hpp"

namespace pecman::planner {
namespace {

TEST(Params, DefaultsAreValidAndArePapersValues) {
  const Params p;
  EXPECT_TRUE(p.validate().ok());
  EXPECT_DOUBLE_EQ(p.t_rh, 0.8);
  EXPECT_DOUBLE_EQ(p.t_oh, 0.4);
  EXPECT_DOUBLE_EQ(p.lsr_static, 80.0);
  EXPECT_DOUBLE_EQ(p.swift_radius, 10.0);
}

TEST(Params, ValidationNamesTheField) {
  Params p;
  p.step = 0.0;
  auto r = p.validate();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("'step'"), std::string::npos);
  p = Params{};
  p.clearance = -1;
  EXPECT_NE(p.validate().error().message.find("'clearance'"), std::string::npos);
  p = Params{};
  p.iterations = 0;
  EXPECT_NE(p.validate().error().message.find("'iterations'"), std::string::npos);
  p = Params{};
  p.t_oh = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(p.validate().error().message.find("'t_oh'"), std::string::npos);
}

TEST(Params, StrategyNames) {
  for (Strategy s : {Strategy::kFullRebuild, Strategy::kEager, Strategy::kLazyEager, Strategy::kSwift}) {
    auto parsed = parseStrategy(toString(s));
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(*parsed, s);
  }
  auto bad = parseStrategy("lazy");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("lazy-eager"), std::string::npos);
}

}  // namespace
}  // namespace pecman::planner
