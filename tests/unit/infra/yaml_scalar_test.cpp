// The shared scalar conversions of every YAML reader (yaml_scalar.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "shared/infra/yaml_scalar.hpp"

namespace pecman::infra {
namespace {

TEST(YamlScalar, NumberSpellings) {
  const std::pair<const char*, double> ok[] = {
      {"1", 1.0},      {"-1.5", -1.5}, {"+2", 2.0},    {"1e3", 1000.0}, {"1E-3", 0.001},
      {".5", 0.5},     {"5.", 5.0},    {"-0.25", -0.25}, {"007", 7.0},  {"+1.5e+2", 150.0}};
  for (const auto& [text, want] : ok) {
    const auto v = yamlNumber(text);
    ASSERT_TRUE(v.has_value()) << text;
    EXPECT_DOUBLE_EQ(*v, want) << text;
  }
  for (const char* inf : {".inf", ".Inf", ".INF", "+.inf"}) {
    EXPECT_EQ(yamlNumber(inf), std::numeric_limits<double>::infinity()) << inf;
  }
  for (const char* inf : {"-.inf", "-.Inf", "-.INF"}) {
    EXPECT_EQ(yamlNumber(inf), -std::numeric_limits<double>::infinity()) << inf;
  }
  for (const char* nan : {".nan", ".NaN", ".NAN"}) {
    ASSERT_TRUE(yamlNumber(nan).has_value()) << nan;
    EXPECT_TRUE(std::isnan(*yamlNumber(nan))) << nan;
  }
  for (const char* bad : {"", "+", "-", "abc", "1.0.0", "+-1", "--1", "0x10", " 1", "1 ", "1_000",
                          "inf", "nan", "infinity", ".iNf", "1,5", "e3"}) {
    EXPECT_FALSE(yamlNumber(bad).has_value()) << "'" << bad << "'";
  }
}

TEST(YamlScalar, IntegerSpellings) {
  EXPECT_EQ(yamlInteger("0"), 0);
  EXPECT_EQ(yamlInteger("-7"), -7);
  EXPECT_EQ(yamlInteger("+7"), 7);
  EXPECT_EQ(yamlInteger("007"), 7);  // decimal, not octal
  EXPECT_EQ(yamlInteger("0x1F"), 31);
  EXPECT_EQ(yamlInteger("0o17"), 15);
  EXPECT_EQ(yamlInteger("9223372036854775807"), std::numeric_limits<long long>::max());
  EXPECT_EQ(yamlInteger("-9223372036854775808"), std::numeric_limits<long long>::min());
  for (const char* bad : {"", "-", "+-1", "9223372036854775808", "-9223372036854775809", "1.0",
                          "1e3", "0x", "x1", " 1", "1 ", "0b1", "one"}) {
    EXPECT_FALSE(yamlInteger(bad).has_value()) << "'" << bad << "'";
  }
  EXPECT_EQ(yamlUnsigned("18446744073709551615"), std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(yamlUnsigned("+5"), 5u);
  EXPECT_FALSE(yamlUnsigned("-1").has_value());
  EXPECT_FALSE(yamlUnsigned("18446744073709551616").has_value());
}

TEST(YamlScalar, BooleanSpellingsInThreeCases) {
  for (const char* t : {"true", "True", "TRUE", "yes", "Yes", "YES", "on", "On", "ON", "y", "Y"}) {
    EXPECT_EQ(yamlBool(t), true) << t;
  }
  for (const char* f : {"false", "False", "FALSE", "no", "No", "NO", "off", "Off", "OFF", "n", "N"}) {
    EXPECT_EQ(yamlBool(f), false) << f;
  }
  for (const char* bad : {"", "1", "0", "TRue", "tRUE", "truee", "yess", "nope", " true"}) {
    EXPECT_FALSE(yamlBool(bad).has_value()) << "'" << bad << "'";
  }
}

}  // namespace
}  // namespace pecman::infra
