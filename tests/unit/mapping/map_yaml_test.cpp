#include "central/mapping/map_yaml.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace pecman::mapping {
namespace {

// The three required keys; tests append the key under test (line 4).
const std::string base = "image: a.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n";

std::string errorOf(std::string_view text) {
  auto r = parseMapYaml(text, "m.yaml");
  EXPECT_FALSE(r.ok()) << "expected an error for:\n" << text;
  return r.ok() ? std::string() : r.error().message;
}

constexpr const char* kGood =
    "image: floor.pgm\nresolution: 0.05\norigin: [-1.5, 2.25, 0.5]\nnegate: 1\n"
    "occupied_thresh: 0.7\nfree_thresh: 0.2\nmode: scale\n";

TEST(MapYaml, ParsesAllKeys) {
  auto r = parseMapYaml(kGood, "m.yaml");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->image, "floor.pgm");
  EXPECT_EQ(r->image_line, 1);
  EXPECT_DOUBLE_EQ(r->resolution, 0.05);
  EXPECT_DOUBLE_EQ(r->origin.x, -1.5);
  EXPECT_DOUBLE_EQ(r->origin.y, 2.25);
  EXPECT_DOUBLE_EQ(r->origin.yaw, 0.5);
  EXPECT_TRUE(r->negate);
  EXPECT_DOUBLE_EQ(r->occupied_thresh, 0.7);
  EXPECT_DOUBLE_EQ(r->free_thresh, 0.2);
  EXPECT_EQ(r->mode, MapMode::kScale);
}

TEST(MapYaml, DefaultsAndUnknownKeys) {
  auto r = parseMapYaml(
      "# comment\nfoo: [1, {a: b}]\nimage: a.png\nresolution: 1\norigin: [0, 0, 0]\nbar: x\n", "m");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_FALSE(r->negate);
  EXPECT_DOUBLE_EQ(r->occupied_thresh, 0.65);
  EXPECT_DOUBLE_EQ(r->free_thresh, 0.196);
  EXPECT_EQ(r->mode, MapMode::kTrinary);
  EXPECT_EQ(r->image_line, 3);
  ASSERT_EQ(r->warnings.size(), 2u);
  EXPECT_EQ(r->warnings[0], "m:2: unknown key 'foo' ignored");
  EXPECT_EQ(r->warnings[1], "m:6: unknown key 'bar' ignored");
}

// Issue 14: `occupied_tresh` fell back to the default silently (the Intel
// map lost 2,428 -> 1,409 walls). A near-typo of a known key is an error.
TEST(MapYaml, TypoOfAKnownKeyIsAnError) {
  EXPECT_EQ(errorOf(base + "occupied_tresh: 0.9\n"),
            "m.yaml:4: unknown key 'occupied_tresh' (did you mean 'occupied_thresh'? its default "
            "would be used)");
  EXPECT_EQ(errorOf(base + "fre_thresh: 0.1\n"),
            "m.yaml:4: unknown key 'fre_thresh' (did you mean 'free_thresh'? its default would be "
            "used)");
  EXPECT_EQ(errorOf(base + "negative: 1\n"),
            "m.yaml:4: unknown key 'negative' (did you mean 'negate'? its default would be used)");
}

TEST(MapYaml, DuplicateKeysAnywhereAreErrors) {
  EXPECT_EQ(errorOf(base + "extra: {a: 1, a: 2}\n"),
            "m.yaml:4: key 'extra.a' given twice (first on line 4)");
}

TEST(MapYaml, ControlBytesInErrorsAreEscaped) {
  const std::string e = errorOf("image: a.pgm\nresolution: \"\\e[2J\"\norigin: [0, 0, 0]\n");
  EXPECT_EQ(e, "m.yaml:2: key 'resolution': expected a finite number, got '\\x1b[2J'");
}

TEST(MapYaml, RealMapQuirks) {
  // building_31: two spaces and a "0." literal; warehouse: mode key; stata: yaw 3.14.
  auto b = parseMapYaml(
      "image: b.png\nresolution: 0.05\norigin:  [-26.00000, -11.0000, 0.]\n"
      "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
      "b");
  ASSERT_TRUE(b.ok()) << b.error().message;
  EXPECT_DOUBLE_EQ(b->origin.x, -26.0);
  EXPECT_DOUBLE_EQ(b->origin.y, -11.0);
  EXPECT_DOUBLE_EQ(b->origin.yaw, 0.0);
  auto s = parseMapYaml(
      "image: s.pgm\nresolution: 0.05\norigin: [1, 2, 3.14]\nnegate: true\n"
      "mode: raw\r\n",
      "s");
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_DOUBLE_EQ(s->origin.yaw, 3.14);
  EXPECT_TRUE(s->negate);
  auto n = parseMapYaml("image: s.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 1.0\n", "n");
  ASSERT_TRUE(n.ok()) << n.error().message;
  EXPECT_TRUE(n->negate);
  EXPECT_EQ(s->mode, MapMode::kRaw);
  auto block =
      parseMapYaml("image: s.pgm\nresolution: 0.05\norigin:\n  - 1\n  - +2\n  - -3\n", "s");
  ASSERT_TRUE(block.ok()) << block.error().message;
  EXPECT_DOUBLE_EQ(block->origin.y, 2.0);
  EXPECT_DOUBLE_EQ(block->origin.yaw, -3.0);
}

TEST(MapYaml, MissingKeys) {
  EXPECT_EQ(errorOf("resolution: 1\norigin: [0, 0, 0]\n"),
            "m.yaml: missing required key 'image' (the image file name)");
  EXPECT_EQ(errorOf("image: a.pgm\norigin: [0, 0, 0]\n"),
            "m.yaml: missing required key 'resolution' (metres per cell)");
  EXPECT_EQ(errorOf("image: a.pgm\nresolution: 1\n"),
            "m.yaml: missing required key 'origin' ([x, y, yaw] of the bottom-left cell corner)");
}

TEST(MapYaml, BadValuesNameLineKeyAndExpectation) {
  EXPECT_EQ(errorOf("image:\nresolution: 1\norigin: [0, 0, 0]\n"),
            "m.yaml:1: key 'image': expected the image file name, got nothing");
  EXPECT_EQ(errorOf("image: [a, b]\nresolution: 1\norigin: [0, 0, 0]\n"),
            "m.yaml:1: key 'image': expected the image file name, got a list");
  EXPECT_EQ(errorOf("image: a.pgm\nresolution: abc\norigin: [0, 0, 0]\n"),
            "m.yaml:2: key 'resolution': expected a finite number, got 'abc'");
  EXPECT_EQ(errorOf("image: a.pgm\nresolution: -0.1\norigin: [0, 0, 0]\n"),
            "m.yaml:2: key 'resolution': expected metres per cell in (0, 1000], got '-0.1'");
  EXPECT_EQ(errorOf("image: a.pgm\nresolution: 0\norigin: [0, 0, 0]\n"),
            "m.yaml:2: key 'resolution': expected metres per cell in (0, 1000], got '0'");
  EXPECT_EQ(errorOf("image: a.pgm\nresolution: .nan\norigin: [0, 0, 0]\n"),
            "m.yaml:2: key 'resolution': expected a finite number, got '.nan'");
  EXPECT_EQ(errorOf("image: a.pgm\nresolution: 1e999\norigin: [0, 0, 0]\n"),
            "m.yaml:2: key 'resolution': expected a finite number, got '1e999'");
  EXPECT_EQ(errorOf("image: a.pgm\nresolution: 0.1\norigin: [0, 0]\n"),
            "m.yaml:3: key 'origin': expected [x, y, yaw] (3 numbers), got 2 elements");
  EXPECT_EQ(errorOf("image: a.pgm\nresolution: 0.1\norigin: 5\n"),
            "m.yaml:3: key 'origin': expected [x, y, yaw] (3 numbers), got '5'");
  EXPECT_EQ(errorOf("image: a.pgm\nresolution: 0.1\norigin: [0, north, 0]\n"),
            "m.yaml:3: key 'origin' element 2 (y): expected a finite number, got 'north'");
  EXPECT_EQ(errorOf("image: a.pgm\nresolution: 0.1\norigin: [0, 0, inf]\n"),
            "m.yaml:3: key 'origin' element 3 (yaw): expected a finite number, got 'inf'");
  EXPECT_EQ(errorOf("image: a.pgm\nresolution: 0.1\norigin: [2e6, 0, 0]\n"),
            "m.yaml:3: key 'origin' element 1 (x): expected metres within +-1e6, got '2e6'");
  EXPECT_EQ(errorOf(base + "negate: 2\n"),
            "m.yaml:4: key 'negate': expected 0, 1, true or false, got '2'");
  EXPECT_EQ(errorOf(base + "mode: ternary\n"),
            "m.yaml:4: key 'mode': expected trinary, scale or raw, got 'ternary'");
  EXPECT_EQ(errorOf(base + "occupied_thresh: 1.5\n"),
            "m.yaml:4: key 'occupied_thresh': expected a value in [0, 1], got '1.5'");
  EXPECT_EQ(errorOf(base + "free_thresh: -0.1\n"),
            "m.yaml:4: key 'free_thresh': expected a value in [0, 1], got '-0.1'");
  EXPECT_EQ(errorOf(base + "free_thresh: lots\n"),
            "m.yaml:4: key 'free_thresh': expected a finite number, got 'lots'");
  EXPECT_EQ(errorOf(base + "occupied_thresh: 0.2\nfree_thresh: 0.3\n"),
            "m.yaml:4: key 'occupied_thresh': expected a value greater than free_thresh (0.3), "
            "got 0.2");
  EXPECT_EQ(errorOf(base + "occupied_thresh: 0.3\nfree_thresh: 0.3\n"),
            "m.yaml:4: key 'occupied_thresh': expected a value greater than free_thresh (0.3), "
            "got 0.3");
  EXPECT_EQ(errorOf(base + "resolution: 0.2\n"),
            "m.yaml:4: key 'resolution' given twice (first on line 2)");
}

TEST(MapYaml, SyntaxAndShapeErrors) {
  EXPECT_EQ(errorOf(""),
            "m.yaml:1: expected a mapping of map_server keys (image, resolution, "
            "origin, ...), got nothing");
  EXPECT_EQ(errorOf("- a\n- b\n"),
            "m.yaml:1: expected a mapping of map_server keys (image, "
            "resolution, origin, ...), got a list");
  const std::string bad = errorOf("image: a.pgm\norigin: [0, 0, 0\nresolution: 1\n");
  EXPECT_EQ(bad.rfind("m.yaml:", 0), 0u) << bad;
  EXPECT_NE(bad.find("YAML syntax"), std::string::npos) << bad;
  EXPECT_EQ(errorOf(std::string_view("image: a\0b\n", 11)),
            "m.yaml:1: unexpected NUL byte (is this a binary file?)");
}

TEST(MapYaml, HostileInputIsRefusedNotCrashed) {
  EXPECT_EQ(errorOf(std::string(70000, 'a')),
            "m.yaml: expected a YAML file of at most 65536 bytes, got 70000 bytes");
  EXPECT_EQ(errorOf("a: " + std::string(5000, '[')),
            "m.yaml:1: nesting of [ ] / { } deeper than 16");
  std::string dashes;
  for (int i = 0; i < 40; ++i) dashes += "- ";
  EXPECT_EQ(errorOf(dashes + "x\n"),
            "m.yaml:1: more than 16 nested '-' / '?' indicators on one line");
  std::string deep;
  for (int i = 0; i < 200; ++i) deep += std::string(static_cast<std::size_t>(i), ' ') + "k:\n";
  EXPECT_NE(errorOf(deep).find("indentation deeper than 128 columns"), std::string::npos);
  // Random bytes: any answer but a crash; a few fixed seeds.
  for (unsigned seed = 1; seed <= 200; ++seed) {
    std::string t;
    unsigned x = seed;
    for (int i = 0; i < 300; ++i) {
      x = x * 1103515245u + 12345u;
      static constexpr char kAlphabet[] = " :-[]{}#\n'\"&*!|>abc019.,?";
      t += kAlphabet[(x >> 16) % (sizeof(kAlphabet) - 1)];
    }
    (void)parseMapYaml(t, "fuzz");
  }
}

}  // namespace
}  // namespace pecman::mapping
