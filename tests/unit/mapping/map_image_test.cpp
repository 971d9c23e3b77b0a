#include "central/mapping/map_image.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "tests/unit/mapping/test_util.hpp"

namespace pecman::mapping {
namespace {

using test::bytes;

std::vector<std::uint8_t> png(const cv::Mat& m) {
  std::vector<std::uint8_t> out;
  EXPECT_TRUE(cv::imencode(".png", m, out));
  return out;
}

std::string errorOf(const std::vector<std::uint8_t>& b, const ImageLimits& lim = {}) {
  auto r = decodeMapImage(b, "img", lim);
  EXPECT_FALSE(r.ok());
  return r.ok() ? std::string() : r.error().message;
}

TEST(MapImage, BinaryPgmWithGimpComment) {
  const std::vector<int> px = {0, 10, 205, 254, 255, 128};
  auto r =
      decodeMapImage(test::pgmP5(3, 2, 255, px, "# CREATOR: GIMP PNM Filter Version 1.1"), "a");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->width, 3u);
  EXPECT_EQ(r->height, 2u);
  EXPECT_EQ(r->channels, 1u);
  EXPECT_EQ(r->maxval, 255u);
  for (std::size_t i = 0; i < px.size(); ++i) EXPECT_EQ(r->samples[i], px[i]);
  EXPECT_EQ(r->sample(2, 1, 0), 128);  // row 1 from the top, x 2
}

TEST(MapImage, SixteenBitPgmIsBigEndian) {
  auto r = decodeMapImage(test::pgmP5(2, 1, 65535, {0x1234, 65535}), "a");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->maxval, 65535u);
  EXPECT_EQ(r->samples[0], 0x1234);
  EXPECT_EQ(r->samples[1], 65535);
}

TEST(MapImage, PlainPgmAndPpm) {
  std::vector<int> px;
  for (int i = 0; i < 20; ++i) px.push_back(i * 13 % 101);
  auto r = decodeMapImage(bytes(test::pgmP2(5, 4, 100, px, 3)), "a");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->maxval, 100u);
  for (std::size_t i = 0; i < px.size(); ++i) EXPECT_EQ(r->samples[i], px[i]);
  auto c = decodeMapImage(bytes("P3 2 1 255\n255 0 0  0 0 255\n"), "c");
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->channels, 3u);
  EXPECT_EQ(c->sample(1, 0, 2), 255);
  auto p6 = decodeMapImage(bytes(std::string("P6\n1 1\n255\n") + "\x01\x02\x03"), "p6");
  ASSERT_TRUE(p6.ok()) << p6.error().message;
  EXPECT_EQ(p6->sample(0, 0, 1), 2);
}

TEST(MapImage, PngGreyColourAlphaAndSixteenBit) {
  cv::Mat grey(2, 3, CV_8UC1);
  for (int i = 0; i < 6; ++i) grey.data[i] = static_cast<std::uint8_t>(i * 40);
  auto g = decodeMapImage(png(grey), "g.png");
  ASSERT_TRUE(g.ok()) << g.error().message;
  EXPECT_EQ(g->channels, 1u);
  EXPECT_EQ(g->sample(2, 1, 0), 200);

  cv::Mat colour(1, 2, CV_8UC3, cv::Scalar(10, 20, 30));
  auto c = decodeMapImage(png(colour), "c.png");
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->channels, 3u);
  EXPECT_EQ(c->sample(1, 0, 0) + c->sample(1, 0, 1) + c->sample(1, 0, 2), 60);

  cv::Mat rgba(1, 1, CV_8UC4, cv::Scalar(10, 20, 30, 7));
  auto a = decodeMapImage(png(rgba), "a.png");
  ASSERT_TRUE(a.ok()) << a.error().message;
  EXPECT_TRUE(a->hasAlpha());
  EXPECT_EQ(a->sample(0, 0, a->channels - 1), 7);

  cv::Mat deep(1, 2, CV_16UC1);
  deep.at<std::uint16_t>(0, 0) = 1000;
  deep.at<std::uint16_t>(0, 1) = 65535;
  auto d = decodeMapImage(png(deep), "d.png");
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_EQ(d->maxval, 65535u);
  EXPECT_EQ(d->samples[0], 1000);
}

TEST(MapImage, FormatErrors) {
  EXPECT_EQ(errorOf({}),
            "img: unrecognised image format (expected PGM/PPM with magic P2, P3, P5, "
            "P6, or PNG), got an empty file");
  EXPECT_EQ(errorOf(bytes("GIF89a")),
            "img: unrecognised image format (expected PGM/PPM with magic "
            "P2, P3, P5, P6, or PNG), the file starts with neither");
  EXPECT_EQ(errorOf(bytes("P4\n1 1\n\x01")),
            "img: PBM bitmaps (P1/P4) are not supported; expected "
            "PGM (P2/P5), PPM (P3/P6) or PNG");
  EXPECT_EQ(errorOf(bytes("P7\nWIDTH 1\n")),
            "img: unsupported Netpbm variant; expected the magic 'P2', 'P3', 'P5' or 'P6'");
}

TEST(MapImage, PnmHeaderErrorsNameTheLine) {
  EXPECT_EQ(errorOf(bytes("P5\n# c\nx 2\n255\n")),
            "img:3: header: expected the image width (a positive integer), got 'x'");
  EXPECT_EQ(errorOf(bytes("P5\n0 2\n255\n")),
            "img:2: header: expected the image width (a positive integer), got '0'");
  EXPECT_EQ(
      errorOf(bytes("P5\n2\n")),
      "img:3: header: expected the image height (a positive integer), got the end of the file");
  EXPECT_EQ(errorOf(bytes("P5 2 2 0\n")),
            "img:1: header: expected maxval (an integer in 1..65535), got '0'");
  EXPECT_EQ(errorOf(bytes("P5 2 2 65536\n")),
            "img:1: header: expected maxval (an integer in 1..65535), got '65536'");
  EXPECT_EQ(errorOf(bytes("P5 2 2 99999999999\n")),
            "img:1: header: expected maxval (an integer in 1..65535), got '99999999999'");
  EXPECT_EQ(errorOf(bytes("P5 2 -2 255\n")),
            "img:1: header: expected the image height (a positive integer), got '-2'");
  EXPECT_EQ(errorOf(bytes("P5 2 2 255")),
            "img:1: header: expected one whitespace byte after maxval, got the end of the file");
}

TEST(MapImage, PixelDataErrors) {
  EXPECT_EQ(errorOf(bytes("P5 3 2 255\nabc")),
            "img:1: pixel data truncated: expected 6 bytes for 3 x 2 pixels, got 3");
  EXPECT_EQ(errorOf(bytes("P2 2 2 255\n1 2 3\n")),
            "img:3: expected sample value 4 of 4 (an integer in 0..255), got the end of the file");
  EXPECT_EQ(errorOf(bytes("P2 2 1 255\n1 x2\n")),
            "img:2: expected sample value 2 of 2 (an integer in 0..255), got 'x2'");
  EXPECT_EQ(errorOf(bytes("P2 2 1 100\n1 101\n")),
            "img:2: sample value 101 at pixel (x 1, row 0) exceeds maxval 100");
  EXPECT_EQ(errorOf(test::pgmP5(2, 2, 200, {0, 0, 0, 201})),
            "img:4: sample value 201 at pixel (x 1, row 1) exceeds maxval 200");
  EXPECT_EQ(errorOf(bytes("P2 100000 100000 255\n1 2\n")),
            "img:1: header: image of 100000 x 100000 pixels exceeds the limit (sides <= 32768, "
            "pixels <= 67108864)");
  ImageLimits small{100, 50};
  EXPECT_EQ(errorOf(test::pgmP5(10, 6, 255, std::vector<int>(60, 0)), small),
            "img:4: header: image of 10 x 6 pixels exceeds the limit (sides <= 100, pixels <= 50)");
  EXPECT_EQ(errorOf(bytes("P2 1000 1000 255\n1 2\n")),
            "img:1: pixel data truncated: expected 1000000 sample values, the file is too short to "
            "hold them");
}

TEST(MapImage, PngErrors) {
  cv::Mat grey(4, 4, CV_8UC1, cv::Scalar(9));
  auto good = png(grey);
  EXPECT_EQ(errorOf({good.begin(), good.begin() + 20}),
            "img: PNG truncated or corrupt: expected the IHDR chunk first");
  auto huge = good;  // claim 40000 x 40000 in IHDR (CRC not checked before the limit)
  for (int i : {16, 20}) {
    huge[static_cast<std::size_t>(i)] = 0;
    huge[static_cast<std::size_t>(i) + 1] = 0;
    huge[static_cast<std::size_t>(i) + 2] = 0x9c;
    huge[static_cast<std::size_t>(i) + 3] = 0x40;
  }
  EXPECT_EQ(errorOf(huge),
            "img: PNG header: image of 40000 x 40000 pixels exceeds the limit (sides "
            "<= 32768, pixels <= 67108864)");
  auto zero = good;
  for (int i = 16; i < 20; ++i) zero[static_cast<std::size_t>(i)] = 0;
  EXPECT_EQ(errorOf(zero), "img: PNG header: width and height must be > 0");
  auto corrupt = good;
  for (std::size_t i = 33; i < corrupt.size(); ++i) corrupt[i] = static_cast<std::uint8_t>(i * 7);
  EXPECT_EQ(errorOf(corrupt), "img: PNG could not be decoded (corrupt or truncated)");
}

TEST(MapImage, MutatedFilesNeverCrash) {
  std::vector<int> px(64);
  for (int i = 0; i < 64; ++i) px[static_cast<std::size_t>(i)] = i * 4;
  cv::Mat grey(8, 8, CV_8UC1, cv::Scalar(100));
  const std::vector<std::vector<std::uint8_t>> seeds = {
      test::pgmP5(8, 8, 255, px), bytes(test::pgmP2(8, 8, 255, px)), png(grey)};
  unsigned x = 12345;
  int decoded = 0;
  for (const auto& seed : seeds) {
    for (int round = 0; round < 300; ++round) {
      auto b = seed;
      for (int k = 0; k < 3; ++k) {
        x = x * 1103515245u + 12345u;
        b[(x >> 8) % b.size()] = static_cast<std::uint8_t>(x >> 20);
      }
      x = x * 1103515245u + 12345u;
      if (round % 3 == 0) b.resize((x >> 8) % (b.size() + 1));
      auto r = decodeMapImage(b, "fuzz");
      if (r.ok()) {
        ++decoded;
        EXPECT_EQ(r->samples.size(), std::size_t{r->width} * r->height * r->channels);
      }
    }
  }
  EXPECT_GT(decoded, 0);  // some mutations only touch pixel values
}

}  // namespace
}  // namespace pecman::mapping
