#include "central/mapping/polyline.hpp"

#include <gtest/gtest.h>

namespace pecman::mapping {
namespace {

using core::Vec2;

// The border cells of a w x h rectangle of cells, clockwise from (0, 0), with
// the corner cells left out when `cut` (what a hole contour looks like).
std::vector<Vec2> rectContour(int w, int h, bool cut) {
  std::vector<Vec2> p;
  for (int x = cut ? 1 : 0; x < w - (cut ? 1 : 0); ++x) p.emplace_back(x, 0);
  for (int y = 1; y < h - (cut ? 1 : 0); ++y) p.emplace_back(w - 1, y);
  for (int x = w - (cut ? 2 : 1); x >= (cut ? 1 : 0); --x) p.emplace_back(x, h - 1);
  for (int y = h - 2; y >= 1; --y) p.emplace_back(0, y);
  return p;
}

TEST(Polyline, RdpKeepsTheCornersOfARectangle) {
  const auto pts = rectContour(20, 10, false);
  const auto idx = rdpClosed(pts, 1.0);
  ASSERT_EQ(idx.size(), 4u);
  for (const auto k : idx) {
    const Vec2& p = pts[k];
    EXPECT_TRUE((p.x() == 0 || p.x() == 19) && (p.y() == 0 || p.y() == 9)) << p.transpose();
  }
}

TEST(Polyline, RefitPutsCutCornersBack) {
  const auto pts = rectContour(20, 10, true);
  const auto plain = simplifyClosed(pts, 1.5, false);
  const auto fitted = simplifyClosed(pts, 1.5, true);
  ASSERT_EQ(fitted.size(), 4u);
  // Fitted corners are the missing corner cells (0,0), (19,0), (19,9), (0,9).
  for (const Vec2& v : fitted) {
    EXPECT_NEAR(std::min(std::abs(v.x()), std::abs(v.x() - 19)), 0.0, 1e-9) << v.transpose();
    EXPECT_NEAR(std::min(std::abs(v.y()), std::abs(v.y() - 9)), 0.0, 1e-9) << v.transpose();
  }
  // Plain RDP vertices are contour cells, off the true corners.
  double worst = 0.0;
  for (const Vec2& v : plain) {
    worst = std::max(worst, std::min(std::abs(v.x()), std::abs(v.x() - 19)) +
                                std::min(std::abs(v.y()), std::abs(v.y() - 9)));
  }
  EXPECT_GE(worst, 1.0);
}

TEST(Polyline, ThereAndBackIsOneSegment) {
  std::vector<Vec2> pts;
  for (int x = 0; x <= 10; ++x) pts.emplace_back(x, 0.5 * (x % 2));  // a wobbly line
  for (int x = 9; x >= 1; --x) pts.emplace_back(x, 0.5 * (x % 2));
  const auto v = simplifyClosed(pts, 1.0, true);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_NEAR(std::abs(v[0].x() - v[1].x()), 10.0, 0.1);
  EXPECT_NEAR(v[0].y(), 0.25, 0.05);  // on the fitted centre line
  EXPECT_NEAR(v[1].y(), 0.25, 0.05);
}

TEST(Polyline, DegenerateContours) {
  EXPECT_TRUE(rdpClosed(std::vector<Vec2>{}, 1.0).empty());
  const std::vector<Vec2> one = {Vec2(3, 4)};
  EXPECT_EQ(simplifyClosed(one, 1.0, true), one);
  const std::vector<Vec2> same = {Vec2(3, 4), Vec2(3, 4), Vec2(3, 4)};
  EXPECT_EQ(simplifyClosed(same, 1.0, true).size(), 1u);
}

TEST(Polyline, VerticesStayWithinEpsOfTheContour) {
  // A noisy circle: refitted vertices may move, but never further than eps
  // from their RDP vertex (a contour point).
  std::vector<Vec2> pts;
  for (int i = 0; i < 400; ++i) {
    const double a = 2 * M_PI * i / 400;
    const double r = 30 + 0.5 * ((i * 7919) % 3 - 1);
    pts.emplace_back(std::round(r * std::cos(a)), std::round(r * std::sin(a)));
  }
  const double eps = 1.5;
  const auto idx = rdpClosed(pts, eps);
  const auto v = simplifyClosed(pts, eps, true);
  ASSERT_EQ(idx.size(), v.size());
  for (std::size_t k = 0; k < v.size(); ++k) EXPECT_LE(core::dist(v[k], pts[idx[k]]), eps + 1e-9);
  EXPECT_GT(v.size(), 8u);
  EXPECT_LT(v.size(), 80u);
}

}  // namespace
}  // namespace pecman::mapping
