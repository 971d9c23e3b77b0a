#include "central/mapping/map_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "tests/unit/mapping/test_util.hpp"

namespace pecman::mapping {
namespace {

MapYaml yamlWith(MapMode mode, bool negate = false, double occ = 0.65, double fr = 0.196) {
  MapYaml y;
  y.image = std::string(1, 'x');
  y.resolution = 0.1;
  y.mode = mode;
  y.negate = negate;
  y.occupied_thresh = occ;
  y.free_thresh = fr;
  return y;
}

// One row of grey pixels -> cell values.
std::vector<int> cellsOf(const std::vector<int>& grey, const MapYaml& y, int maxval = 255) {
  auto g = gridFromImageBytes(test::pgmP5(static_cast<int>(grey.size()), 1, maxval, grey), y, "t");
  EXPECT_TRUE(g.ok()) << (g.ok() ? "" : g.error().message);
  if (!g.ok()) return {};
  return std::vector<int>(g->data.begin(), g->data.end());
}

TEST(MapLoader, RowsAreFlippedAndOriginKept) {
  MapYaml y = yamlWith(MapMode::kTrinary);
  y.origin = core::Pose2{-3.0, 4.0, 0.25};
  // Image (top row first): row 0 = [0 255], row 1 = [255 205].
  auto g = gridFromImageBytes(test::pgmP5(2, 2, 255, {0, 255, 255, 205}), y, "t");
  ASSERT_TRUE(g.ok()) << g.error().message;
  EXPECT_EQ(g->width, 2u);
  EXPECT_EQ(g->height, 2u);
  EXPECT_DOUBLE_EQ(g->resolution, 0.1);
  EXPECT_DOUBLE_EQ(g->origin.yaw, 0.25);
  EXPECT_EQ(g->at(0, 1), 100);  // image top-left is grid (0, height-1)
  EXPECT_EQ(g->at(1, 1), 0);
  EXPECT_EQ(g->at(0, 0), 0);  // image bottom-left is grid (0, 0)
  EXPECT_EQ(g->at(1, 0), -1);
}

TEST(MapLoader, TrinaryThresholdsAreStrict) {
  // occ = (255 - p) / 255. occ > 0.65 <=> p <= 89; occ < 0.196 <=> p >= 206.
  EXPECT_EQ(cellsOf({0, 89, 90, 150, 205, 206, 254, 255}, yamlWith(MapMode::kTrinary)),
            (std::vector<int>{100, 100, -1, -1, -1, 0, 0, 0}));
  // intel's 0.2 / 0.05: occupied below grey 204, free above 242.25, 230 unknown.
  EXPECT_EQ(cellsOf({203, 204, 230, 242, 243}, yamlWith(MapMode::kTrinary, false, 0.2, 0.05)),
            (std::vector<int>{100, -1, -1, -1, 0}));
  // Exactly on the threshold is neither: occ = 51/255 = 0.2.
  EXPECT_EQ(cellsOf({204}, yamlWith(MapMode::kTrinary, false, 0.2, 0.1)), (std::vector<int>{-1}));
}

TEST(MapLoader, NegateSwapsBlackAndWhite) {
  EXPECT_EQ(cellsOf({0, 255, 128}, yamlWith(MapMode::kTrinary, true)),
            (std::vector<int>{0, 100, -1}));
  EXPECT_EQ(cellsOf({0, 255, 128}, yamlWith(MapMode::kTrinary, false)),
            (std::vector<int>{100, 0, -1}));
}

TEST(MapLoader, ScaleModeInterpolatesBetweenThresholds) {
  const MapYaml y = yamlWith(MapMode::kScale);
  std::vector<int> expect;
  for (int p : {0, 100, 150, 200, 255}) {
    const double occ = (255.0 - p) / 255.0;
    if (occ > 0.65) {
      expect.push_back(100);
    } else if (occ < 0.196) {
      expect.push_back(0);
    } else {
      expect.push_back(static_cast<int>(std::nearbyint((occ - 0.196) / (0.65 - 0.196) * 100.0)));
    }
  }
  EXPECT_EQ(expect, (std::vector<int>{100, 91, 48, 4, 0}));  // the formula, worked by hand
  EXPECT_EQ(cellsOf({0, 100, 150, 200, 255}, y), expect);
  // Trinary makes the same in-between pixels unknown.
  EXPECT_EQ(cellsOf({150, 200}, yamlWith(MapMode::kTrinary)), (std::vector<int>{-1, -1}));
}

TEST(MapLoader, RawModeCopiesValuesUpTo100) {
  EXPECT_EQ(cellsOf({0, 50, 100, 101, 255}, yamlWith(MapMode::kRaw)),
            (std::vector<int>{0, 50, 100, -1, -1}));
  EXPECT_EQ(cellsOf({0, 50}, yamlWith(MapMode::kRaw, true)), (std::vector<int>{0, 50}));
}

TEST(MapLoader, OtherMaxvalsScale) {
  // maxval 100: occ = (100 - p) / 100.
  EXPECT_EQ(cellsOf({0, 34, 35, 81, 100}, yamlWith(MapMode::kTrinary), 100),
            (std::vector<int>{100, 100, -1, 0, 0}));
  EXPECT_EQ(cellsOf({0, 65535, 30000}, yamlWith(MapMode::kTrinary), 65535),
            (std::vector<int>{100, 0, -1}));
}

TEST(MapLoader, SmallImagesGiveTheLookupTablesValues) {
  // 256 pixels > maxval 255: fillGrey uses its lookup table; a 1-pixel image
  // computes the pixel directly. Both must give the same value, every mode.
  std::vector<int> every_level(256);
  for (int v = 0; v < 256; ++v) every_level[static_cast<std::size_t>(v)] = v;
  for (const MapMode mode : {MapMode::kTrinary, MapMode::kScale, MapMode::kRaw}) {
    for (const bool negate : {false, true}) {
      const MapYaml y = yamlWith(mode, negate);
      const std::vector<int> table = cellsOf(every_level, y);
      ASSERT_EQ(table.size(), 256u);
      for (int v = 0; v < 256; ++v) {
        EXPECT_EQ(cellsOf({v}, y), std::vector<int>{table[static_cast<std::size_t>(v)]})
            << "grey " << v << ", mode " << static_cast<int>(mode) << ", negate " << negate;
      }
    }
  }
}

TEST(MapLoader, ColourIsAveragedAndAlphaFollowsTheMode) {
  // BGR order in OpenCV; only the mean matters.
  cv::Mat c(1, 3, CV_8UC3);
  c.at<cv::Vec3b>(0, 0) = {0, 0, 255};      // mean 85: occ 0.667 -> occupied
  c.at<cv::Vec3b>(0, 1) = {0, 255, 255};    // mean 170: unknown
  c.at<cv::Vec3b>(0, 2) = {255, 255, 240};  // mean 250: free
  std::vector<std::uint8_t> pngc;
  ASSERT_TRUE(cv::imencode(".png", c, pngc));
  auto g = gridFromImageBytes(pngc, yamlWith(MapMode::kTrinary), "c.png");
  ASSERT_TRUE(g.ok()) << g.error().message;
  EXPECT_EQ(std::vector<int>(g->data.begin(), g->data.end()), (std::vector<int>{100, -1, 0}));

  cv::Mat a(1, 3, CV_8UC4);
  a.at<cv::Vec4b>(0, 0) = {255, 255, 255, 255};  // opaque white: free
  a.at<cv::Vec4b>(0, 1) = {255, 255, 255, 0};    // transparent white
  a.at<cv::Vec4b>(0, 2) = {150, 150, 150, 255};  // opaque mid grey
  std::vector<std::uint8_t> pnga;
  ASSERT_TRUE(cv::imencode(".png", a, pnga));
  // Trinary: alpha averaged in: (3 * 255 + 0) / 4 = 191.25 -> occ 0.25 -> unknown.
  auto t = gridFromImageBytes(pnga, yamlWith(MapMode::kTrinary), "a.png");
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(std::vector<int>(t->data.begin(), t->data.end()), (std::vector<int>{0, -1, -1}));
  // Scale: transparent -> unknown, opaque grey 150 -> 48.
  auto s = gridFromImageBytes(pnga, yamlWith(MapMode::kScale), "a.png");
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(std::vector<int>(s->data.begin(), s->data.end()), (std::vector<int>{0, -1, 48}));
}

TEST(MapLoader, InconsistentImageIsAnError) {
  MapImage img;
  img.width = 2;
  img.height = 2;
  img.samples = {1, 2, 3};
  auto r = imageToGrid(img, yamlWith(MapMode::kTrinary), "i");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "i: inconsistent image (size, channels or sample count)");
}

TEST(MapLoader, LoadsFilesRelativeToTheYaml) {
  test::TempDir dir;
  std::filesystem::create_directories(dir.path() / "maps" / "img");
  test::writeFile(dir.file("maps/img/f.pgm"), test::pgmP5(2, 1, 255, {0, 254}));
  test::writeFile(dir.file("maps/f.yaml"),
                  std::string("image: img/f.pgm\nresolution: 0.5\norigin: [1, 2, 0]\n"));
  auto m = loadMap(dir.file("maps/f.yaml"));
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->image_path, dir.file("maps/img/f.pgm"));
  EXPECT_EQ(m->grid.width, 2u);
  EXPECT_EQ(m->grid.at(0, 0), 100);
  EXPECT_DOUBLE_EQ(m->grid.origin.y, 2.0);
  // An absolute image path is used as is.
  test::writeFile(dir.file("abs.yaml"), "image: " + dir.file("maps/img/f.pgm") +
                                            "\nresolution: 0.5\norigin: [0, 0, 0]\n");
  auto a = loadMap(dir.file("abs.yaml"));
  ASSERT_TRUE(a.ok()) << a.error().message;
  EXPECT_EQ(a->grid.at(1, 0), 0);
}

TEST(MapLoader, FileErrorsNameTheFiles) {
  test::TempDir dir;
  auto none = loadMap(dir.file("none.yaml"));
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().message, dir.file("none.yaml") + ": cannot open: no such file");

  test::writeFile(dir.file("m.yaml"),
                  std::string("resolution: 0.5\nimage: gone.pgm\norigin: [0, 0, 0]\n"));
  auto missing = loadMap(dir.file("m.yaml"));
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message, dir.file("m.yaml") + ":2: key 'image': " +
                                         dir.file("gone.pgm") + ": cannot open: no such file");

  test::writeFile(dir.file("d.yaml"), std::string("image: .\nresolution: 1\norigin: [0, 0, 0]\n"));
  auto folder = loadMap(dir.file("d.yaml"));
  ASSERT_FALSE(folder.ok());
  EXPECT_NE(folder.error().message.find("cannot open: it is a directory, expected a regular file"),
            std::string::npos)
      << folder.error().message;

  test::writeFile(dir.file("junk.pgm"), std::string("not an image"));
  test::writeFile(dir.file("j.yaml"),
                  std::string("image: junk.pgm\nresolution: 1\norigin: [0,0,0]\n"));
  auto junk = loadMap(dir.file("j.yaml"));
  ASSERT_FALSE(junk.ok());
  EXPECT_EQ(junk.error().message.rfind(dir.file("junk.pgm") + ": unrecognised image format", 0), 0u)
      << junk.error().message;

  test::writeFile(dir.file("bad.yaml"), std::string("image: junk.pgm\nresolution: fine\n"));
  auto bad = loadMap(dir.file("bad.yaml"));
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message,
            dir.file("bad.yaml") + ":2: key 'resolution': expected a finite number, got 'fine'");
}

// Issue 14: devices and FIFOs named by a map YAML (or as the YAML) are
// refused without reading (/dev/zero grew the process to 1.8 GB).
TEST(MapLoader, DevicesAndFifosAreRefused) {
  test_support::expectDevicesAndFifosRefused([](const std::string& p) { return loadMap(p); });
  test::TempDir dir;
  test::writeFile(dir.file("z.yaml"),
                  std::string("image: /dev/zero\nresolution: 1\norigin: [0, 0, 0]\n"));
  auto img = loadMap(dir.file("z.yaml"));
  ASSERT_FALSE(img.ok());
  EXPECT_EQ(img.error().message, dir.file("z.yaml") +
                                     ":1: key 'image': /dev/zero: cannot open: it is a character "
                                     "device, expected a regular file");
  dir.fifo("p.pgm");
  test::writeFile(dir.file("p.yaml"),
                  std::string("image: p.pgm\nresolution: 1\norigin: [0, 0, 0]\n"));
  auto fifo = loadMap(dir.file("p.yaml"));  // returns: a blocking open would wait forever
  ASSERT_FALSE(fifo.ok());
  EXPECT_NE(fifo.error().message.find("it is a FIFO (named pipe), expected a regular file"),
            std::string::npos)
      << fifo.error().message;
}

// A large file whose header is bad is refused on its first bytes, and the
// message shows none of its content (any readable file can be named).
TEST(MapLoader, LargeImageWithABadHeaderIsRefusedOnItsHeader) {
  test::TempDir dir;
  std::string secret = "root:$6$secret-hash:19000:0:99999:7:::\n";
  while (secret.size() < 200000) secret += secret;
  test::writeFile(dir.file("shadow"), secret);
  test::writeFile(dir.file("s.yaml"),
                  std::string("image: shadow\nresolution: 1\norigin: [0, 0, 0]\n"));
  auto s = loadMap(dir.file("s.yaml"));
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message, dir.file("shadow") +
                                   ": unrecognised image format (expected PGM/PPM with magic P2, "
                                   "P3, P5, P6, or PNG), the file starts with neither");
  // A header claiming more pixels than the limits, on a large body.
  test::writeFile(dir.file("huge.pgm"), "P5 40000 40000 255\n" + std::string(200000, 'x'));
  test::writeFile(dir.file("h.yaml"),
                  std::string("image: huge.pgm\nresolution: 1\norigin: [0, 0, 0]\n"));
  auto h = loadMap(dir.file("h.yaml"));
  ASSERT_FALSE(h.ok());
  EXPECT_NE(h.error().message.find("header: image of 40000 x 40000 pixels exceeds the limit"),
            std::string::npos)
      << h.error().message;
  // checkMapImageHeader sees only the prefix: it must not call a good header bad.
  const std::string good = "P5 4 4 255\n";
  EXPECT_TRUE(checkMapImageHeader(test::bytes(good), "g").ok());
}

}  // namespace
}  // namespace pecman::mapping
