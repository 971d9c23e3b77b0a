// parseYaml: the strict YAML entry point of every loader.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "shared/infra/yaml_document.hpp"

namespace pecman::infra {
namespace {

std::string errorOf(const std::string& text) {
  auto r = parseYaml(text, "t.yaml");
  EXPECT_FALSE(r.ok()) << "accepted:\n" << text;
  return r.ok() ? std::string() : r.error().message;
}

TEST(YamlDocument, ParsesAndKeepsLines) {
  auto r = parseYaml("a: 1\nb:\n  c: [1, 2]\n", "t.yaml");
  ASSERT_TRUE(r.ok()) << r.error().message;
  const YamlNode doc = r->root();
  EXPECT_EQ(doc.find("b").find("c").item(1).text(), "2");
  EXPECT_EQ(doc.find("b").find("c").line(), 3);
  EXPECT_TRUE(parseYaml("", "t.yaml")->root().isNull());
}

TEST(YamlDocument, DuplicateTopLevelSectionNamesBothLines) {
  // A parser keeping the first `limiter` would drop the second: refused.
  EXPECT_EQ(errorOf("limiter: {max_v: 1.0}\nrobot: {}\nlimiter: {max_v: 0.3}\n"),
            "t.yaml:3: key 'limiter' given twice (first on line 1)");
}

TEST(YamlDocument, DuplicateNestedKeyNamesItsPath) {
  EXPECT_EQ(errorOf("robot:\n  max_speed: 1.0\n  max_speed: 50.0\n"),
            "t.yaml:3: key 'robot.max_speed' given twice (first on line 2)");
  EXPECT_EQ(errorOf("robots:\n  - name: a\n  - name: b\n    name: c\n"),
            "t.yaml:4: key 'robots[1].name' given twice (first on line 3)");
  EXPECT_EQ(errorOf("a: [{x: 1, x: 2}]\n"), "t.yaml:1: key 'a[0].x' given twice (first on line 1)");
}

TEST(YamlDocument, SameKeyInDifferentMappingsIsFine) {
  EXPECT_TRUE(parseYaml("a: {x: 1}\nb: {x: 1}\nc: [{x: 1}, {x: 2}]\n", "t.yaml").ok());
}

TEST(YamlDocument, SyntaxErrorNamesTheLine) {
  EXPECT_EQ(errorOf("a: 1\nb: [1, 2\n").substr(0, 21), "t.yaml:3: YAML syntax");
}

TEST(YamlDocument, BinaryAndDeepNestingAreRefusedBeforeParsing) {
  EXPECT_EQ(errorOf(std::string("a: 1\nb\0", 7)),
            "t.yaml:2: unexpected NUL byte (is this a binary file?)");
  EXPECT_EQ(errorOf(std::string(100000, '[')), "t.yaml:1: nesting of [ ] / { } deeper than 16");
  EXPECT_EQ(errorOf(std::string(200, ' ') + "a: 1"),
            "t.yaml:1: indentation deeper than 128 columns");
  auto big = parseYaml("a: 1\n", "t.yaml", 4);
  ASSERT_FALSE(big.ok());
  EXPECT_EQ(big.error().message, "t.yaml: expected a YAML file of at most 4 bytes, got 5 bytes");
}

TEST(YamlDocument, AliasExpansionIsBounded) {
  // Each level doubles: 2^21 nodes when walked.
  std::ostringstream text;
  text << "l0: &l0 [x, x]\n";
  for (int i = 1; i <= 21; ++i)
    text << "l" << i << ": &l" << i << " [*l" << i - 1 << ", *l" << i - 1 << "]\n";
  EXPECT_NE(errorOf(text.str()).find("YAML nodes (aliases expanding?)"), std::string::npos);
}

TEST(YamlDocument, ControlBytesInMessagesAreEscaped) {
  // Raw control bytes are a libyaml syntax error; "\e" in a double-quoted
  // scalar is an ESC byte in the key.
  EXPECT_EQ(errorOf("\"\\e[31m\": 1\n\"\\e[31m\": 2\n"),
            "t.yaml:2: key '\\x1b[31m' given twice (first on line 1)");
  EXPECT_EQ(errorOf("\x1b[31m: 1\n"),
            "t.yaml:1: YAML syntax: control characters are not allowed (0x1B)");
}

TEST(YamlDocument, Utf8BomIsAccepted) {
  auto r = parseYaml(
      "\xEF\xBB\xBF"
      "a: 1\n",
      "t.yaml");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->root().find("a").text(), "1");
}

TEST(YamlDocument, LoadYamlFileRefusesDevices) {
  auto r = loadYamlFile("/dev/zero");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message,
            "/dev/zero: cannot open: it is a character device, expected a regular file");
}

}  // namespace
}  // namespace pecman::infra
