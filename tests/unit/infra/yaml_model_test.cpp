// The document model parseYaml builds from libyaml events (yaml_node.hpp):
// structure, positions, null spellings, aliases, duplicates, limits and
// libyaml's own errors.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "shared/infra/yaml_builder.hpp"
#include "shared/infra/yaml_document.hpp"

namespace pecman::infra {
namespace {

YamlDocument parsed(const std::string& text) {
  auto r = parseYaml(text, "t.yaml");
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? std::move(*r) : YamlDocument();
}

std::string errorOf(const std::string& text) {
  auto r = parseYaml(text, "t.yaml");
  EXPECT_FALSE(r.ok()) << "accepted:\n" << text;
  return r.ok() ? std::string() : r.error().message;
}

TEST(YamlModel, MappingEntriesKeepFileOrderAndPositions) {
  const YamlDocument d = parsed("# comment\nzeta: 1\nalpha:\n  - a\n  - {b: 2}\nmid: [x, y]\n");
  const YamlNode r = d.root();
  ASSERT_TRUE(r.isMap());
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r.key(0).text(), "zeta");
  EXPECT_EQ(r.key(1).text(), "alpha");
  EXPECT_EQ(r.key(2).text(), "mid");
  EXPECT_EQ(r.line(), 2);
  EXPECT_EQ(r.findKey("alpha").line(), 3);
  const YamlNode alpha = r.find("alpha");
  ASSERT_TRUE(alpha.isSequence());
  EXPECT_FALSE(alpha.flow());
  EXPECT_EQ(alpha.line(), 4);
  EXPECT_EQ(alpha.column(), 3);
  EXPECT_EQ(alpha.item(1).find("b").text(), "2");
  EXPECT_EQ(alpha.item(1).line(), 5);
  EXPECT_TRUE(alpha.item(1).flow());
  const YamlNode mid = r.find("mid");
  EXPECT_TRUE(mid.flow());
  EXPECT_EQ(mid.item(1).column(), 10);
}

TEST(YamlModel, AbsentNodesAnswerNothing) {
  const YamlDocument d = parsed("a: [1]\n");
  const YamlNode missing = d.root().find("nope");
  EXPECT_FALSE(missing.exists());
  EXPECT_TRUE(missing.isNull());
  EXPECT_EQ(missing.size(), 0u);
  EXPECT_EQ(missing.line(), 0);
  EXPECT_EQ(missing.text(), "");
  EXPECT_FALSE(missing.find("x").exists());
  EXPECT_FALSE(d.root().find("a").item(1).exists());
  EXPECT_FALSE(d.root().find("a").find("x").exists());  // not a mapping
  EXPECT_FALSE(d.root().item(0).exists());              // not a sequence
}

TEST(YamlModel, NullSpellingsAndQuotedText) {
  const YamlDocument d = parsed(
      "a:\nb: ~\nc: null\nd: Null\ne: NULL\nf: \"null\"\ng: ''\nh: !!str null\ni: nil\n");
  const YamlNode r = d.root();
  for (const char* k : {"a", "b", "c", "d", "e"}) {
    EXPECT_TRUE(r.find(k).exists()) << k;
    EXPECT_TRUE(r.find(k).isNull()) << k;
  }
  EXPECT_TRUE(r.find("f").isScalar());
  EXPECT_TRUE(r.find("f").quoted());
  EXPECT_EQ(r.find("f").text(), "null");
  EXPECT_TRUE(r.find("g").isScalar());  // a quoted empty text is text
  EXPECT_TRUE(r.find("h").isScalar());  // tagged: not null
  EXPECT_FALSE(r.find("i").quoted());
  EXPECT_EQ(r.find("i").text(), "nil");
  EXPECT_TRUE(parsed("").root().isNull());
  EXPECT_TRUE(parsed("# only a comment\n").root().isNull());
  EXPECT_TRUE(parsed("---\n").root().isNull());
}

TEST(YamlModel, BlockScalarsAndEscapes) {
  const YamlDocument d = parsed("a: |\n  one\n  two\nb: >\n  x\n  y\nc: \"tab\\there\"\n");
  EXPECT_EQ(d.root().find("a").text(), "one\ntwo\n");
  EXPECT_EQ(d.root().find("b").text(), "x y\n");
  EXPECT_EQ(d.root().find("c").text(), "tab\there");
}

TEST(YamlModel, LinesCountCrLfAndIgnoreTheBom) {
  const YamlDocument d = parsed("\xEF\xBB\xBF" "a: 1\r\nb:\r\n  c: 2\r\n");
  EXPECT_EQ(d.root().find("a").line(), 1);
  EXPECT_EQ(d.root().find("b").find("c").line(), 3);
  EXPECT_EQ(d.root().find("b").find("c").text(), "2");
}

TEST(YamlModel, AliasesShareTheAnchoredNode) {
  const YamlDocument d = parsed("base: &b {x: 1, y: [2, 3]}\nuse: *b\nlist: [*b, *b]\nk: &s seven\nv: *s\n");
  const YamlNode use = d.root().find("use");
  ASSERT_TRUE(use.isMap());
  EXPECT_EQ(use.find("y").item(1).text(), "3");
  EXPECT_EQ(use.line(), 1);  // the anchored node's position
  EXPECT_EQ(d.root().find("list").item(1).find("x").text(), "1");
  EXPECT_EQ(d.root().find("v").text(), "seven");
  EXPECT_LT(d.storedNodes(), 20u);  // nothing copied
}

TEST(YamlModel, AliasesNeedAnAnchorDefinedBefore) {
  EXPECT_EQ(errorOf("a: *nope\n"),
            "t.yaml:1: YAML syntax: alias '*nope' names no anchor defined before it");
  // An alias inside its own anchor would be a cycle: the anchor is not
  // defined until its collection ends.
  EXPECT_EQ(errorOf("a: &a [1, *a]\n"),
            "t.yaml:1: YAML syntax: alias '*a' names no anchor defined before it");
}

// l0 holds 3 nodes and each level holds two aliases of the one before it:
// level i expands to ~2^(i+2) nodes, the document to ~2^(levels+3).
std::string doubling(int levels) {
  std::ostringstream text;
  text << "l0: &l0 [x, x]\n";
  for (int i = 1; i <= levels; ++i)
    text << "l" << i << ": &l" << i << " [*l" << i - 1 << ", *l" << i - 1 << "]\n";
  return text.str();
}

TEST(YamlModel, AliasExpansionCountsAgainstTheNodeCap) {
  EXPECT_TRUE(parseYaml(doubling(15), "t.yaml").ok());  // ~2^18 nodes expanded
  const std::string e = errorOf(doubling(18));          // ~2^21
  EXPECT_EQ(e, "t.yaml:19: more than 1048576 YAML nodes (aliases expanding?)");
}

TEST(YamlModel, DuplicateKeysInNestedAndFlowMappings) {
  EXPECT_EQ(errorOf("a:\n  b:\n    c: 1\n    c: 2\n"),
            "t.yaml:4: key 'a.b.c' given twice (first on line 3)");
  EXPECT_EQ(errorOf("a: {x: 1, y: 2, x: 3}\n"), "t.yaml:1: key 'a.x' given twice (first on line 1)");
  EXPECT_EQ(errorOf("a: [[{p: 1}], [{q: 1, q: 2}]]\n"),
            "t.yaml:1: key 'a[1][0].q' given twice (first on line 1)");
  EXPECT_EQ(errorOf("- {x: 1}\n- {x: 1, x: 2}\n"), "t.yaml:2: key '[1].x' given twice (first on line 2)");
  EXPECT_EQ(errorOf("&k a: 1\n*k : 2\n"), "t.yaml:1: key 'a' given twice (first on line 1)");
  // Quoting does not make a key different.
  EXPECT_EQ(errorOf("a: 1\n'a': 2\n"), "t.yaml:2: key 'a' given twice (first on line 1)");
}

TEST(YamlModel, DuplicateKeysInLargeMappings) {
  std::ostringstream os;
  for (int i = 0; i < 100; ++i) os << "k" << i << ": " << i << "\n";
  const std::string text = os.str();
  EXPECT_TRUE(parseYaml(text, "t.yaml").ok());
  EXPECT_EQ(errorOf(text + "k17: x\n"), "t.yaml:101: key 'k17' given twice (first on line 18)");
}

TEST(YamlModel, TheFirstRefusalInDocumentOrderIsReported) {
  EXPECT_EQ(errorOf("a: {x: 1, x: 2}\nb: 1\nb: 2\n"), "t.yaml:1: key 'a.x' given twice (first on line 1)");
  // A syntax error anywhere wins, as when the text is parsed before checks.
  EXPECT_EQ(errorOf("a: 1\na: 2\nb: [\n").substr(0, 22), "t.yaml:4: YAML syntax:");
}

TEST(YamlModel, DeepNestingIsRefusedWithoutACrash) {
  EXPECT_EQ(errorOf(std::string(100000, '[')), "t.yaml:1: nesting of [ ] / { } deeper than 16");
  EXPECT_EQ(errorOf(std::string(100000, '{')), "t.yaml:1: nesting of [ ] / { } deeper than 16");
  std::string deep;  // 120 nested block mappings: within the guard, built without recursion
  for (int i = 0; i < 120; ++i) deep += std::string(static_cast<std::size_t>(i), ' ') + "k:\n";
  EXPECT_TRUE(parseYaml(deep, "t.yaml").ok());
  // The builder's own bound, behind the text guard (it stops at once: the
  // rest of the text is not parsed).
  auto r = detail::buildYaml(std::string(1000, '['), "t.yaml", kMaxYamlNodes);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "t.yaml:1: nesting deeper than 200 levels");
}

TEST(YamlModel, LibyamlSyntaxErrorsNameTheLine) {
  EXPECT_EQ(errorOf("a: 1\nb: c: d\n"),
            "t.yaml:2: YAML syntax: mapping values are not allowed in this context");
  EXPECT_EQ(errorOf("a: 1\nb: [1, 2\n"),
            "t.yaml:3: YAML syntax: did not find expected ',' or ']' (while parsing a flow "
            "sequence on line 2)");
  EXPECT_EQ(errorOf("a: 1\nb: \"open\n").substr(0, 22), "t.yaml:3: YAML syntax:");
  EXPECT_EQ(errorOf("a:\n\tb: 1\n").substr(0, 22), "t.yaml:2: YAML syntax:");
  EXPECT_EQ(errorOf("a: 1\nb: \xff\n"), "t.yaml:2: YAML syntax: invalid leading UTF-8 octet (0xFF)");
  EXPECT_EQ(errorOf("a: 1\n---\nb: 2\n"),
            "t.yaml:2: a second YAML document ('---'): one document per file");
}

}  // namespace
}  // namespace pecman::infra
