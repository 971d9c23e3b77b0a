// YamlTree / emitYaml (tools/demo/demo_yaml.hpp): what pecman-demo writes
// reads back as the same document.
#include <gtest/gtest.h>

#include <string>

#include "shared/infra/yaml_document.hpp"
#include "tools/demo/demo_yaml.hpp"

namespace pecman::demo {
namespace {

using infra::YamlNode;

// Same kinds, texts, order and quoted-ness where it matters (null vs text).
void expectSame(const YamlNode& a, const YamlNode& b, const std::string& path) {
  ASSERT_EQ(a.kind(), b.kind()) << path;
  ASSERT_EQ(a.size(), b.size()) << path;
  if (a.isScalar()) {
    EXPECT_EQ(a.text(), b.text()) << path;
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    std::string sub = path;  // appended piecewise: GCC 12 -Wrestrict on "x" + std::string
    if (a.isSequence()) {
      sub += '[';
      sub += std::to_string(i);
      sub += ']';
      expectSame(a.item(i), b.item(i), sub);
    } else {
      EXPECT_EQ(a.key(i).text(), b.key(i).text()) << path;
      sub += '.';
      sub += a.key(i).text();
      expectSame(a.value(i), b.value(i), sub);
    }
  }
}

std::string key(std::size_t i) {
  std::string k = "k";
  k += std::to_string(i);
  return k;
}

infra::YamlDocument parsed(const std::string& text) {
  auto r = infra::parseYaml(text, "emitted");
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message) << "\n" << text;
  return r.ok() ? std::move(*r) : infra::YamlDocument();
}

TEST(DemoYaml, ShippedConfigsRoundTrip) {
  for (const char* name : {"central.yaml", "onboard.yaml", "world.yaml"}) {
    auto doc = infra::loadYamlFile(std::string(PECMAN_SOURCE_DIR) + "/config/" + name);
    ASSERT_TRUE(doc.ok()) << doc.error().message;
    const std::string text = emitYaml(YamlTree::fromNode(doc->root()));
    const infra::YamlDocument back = parsed(text);
    expectSame(doc->root(), back.root(), name);
  }
}

TEST(DemoYaml, AwkwardScalarsAreQuoted) {
  const char* texts[] = {"null", "~", "", "- x", "a: b", "#c", "x #c", "unix:/tmp/{robot}-can",
                         "tab\there", "say \"hi\"", "back\\slash", " lead", "trail ", "[1]",
                         "*star", "&amp", "!bang", "%pct", "@at", "`tick", "a,b", "line\nbreak",
                         "\x1b[2J", "é", "-", "-1.5", ":", "key:"};
  YamlTree t;
  for (std::size_t i = 0; i < std::size(texts); ++i) t[key(i)] = YamlTree::text(texts[i]);
  std::vector<YamlTree> flow;
  for (const char* s : texts) flow.push_back(YamlTree::text(s));
  t["flow"] = YamlTree::flowList(std::move(flow));
  const infra::YamlDocument back = parsed(emitYaml(t));
  for (std::size_t i = 0; i < std::size(texts); ++i) {
    const YamlNode n = back.root().find(key(i));
    EXPECT_TRUE(n.isScalar()) << texts[i];
    EXPECT_EQ(n.text(), texts[i]);
    EXPECT_EQ(back.root().find("flow").item(i).text(), texts[i]);
  }
}

TEST(DemoYaml, LayoutOfMapsSequencesAndFlowCollections) {
  YamlTree t;
  t["dds"]["domain_id"] = YamlTree::integer(42);
  t["planning"]["bounds"] = YamlTree::flowList({YamlTree::number(-1.5), YamlTree::number(20)});
  YamlTree robot;
  robot["name"] = YamlTree::text("robot1");
  robot["transform"] = YamlTree::flowMap({{"x", YamlTree::number(0.1)}, {"yaw", YamlTree::number(0)}});
  t["robots"].push(std::move(robot));
  t["empty"] = YamlTree();
  EXPECT_EQ(emitYaml(t),
            "dds:\n  domain_id: 42\nplanning:\n  bounds: [-1.5, 20]\nrobots:\n  - name: robot1\n"
            "    transform: {x: 0.1, yaw: 0}\nempty: ~\n");
}

}  // namespace
}  // namespace pecman::demo
