#include "shared/core/geometry.hpp"

#include <gtest/gtest.h>

namespace pecman::core {
namespace {

Segment seg(double ax, double ay, double bx, double by) { return {Vec2(ax, ay), Vec2(bx, by)}; }

TEST(PointSegment, InteriorEndpointsAndDegenerate) {
  EXPECT_DOUBLE_EQ(pointSegmentDistance(Vec2(1, 1), seg(0, 0, 2, 0)), 1.0);
  EXPECT_DOUBLE_EQ(pointSegmentDistance(Vec2(1, 0), seg(0, 0, 2, 0)), 0.0);
  EXPECT_DOUBLE_EQ(pointSegmentDistance(Vec2(5, 4), seg(0, 0, 2, 0)), 5.0);   // past b
  EXPECT_DOUBLE_EQ(pointSegmentDistance(Vec2(-3, 4), seg(0, 0, 2, 0)), 5.0);  // before a
  EXPECT_DOUBLE_EQ(pointSegmentDistance(Vec2(3, 4), seg(0, 0, 0, 0)), 5.0);   // point segment
  EXPECT_DOUBLE_EQ(closestParam(seg(1, 1, 1, 1), Vec2(7, 7)), 0.0);
}

TEST(SegmentsIntersect, ProperCrossingAndTouching) {
  EXPECT_TRUE(segmentsIntersect(seg(0, 0, 2, 2), seg(0, 2, 2, 0)));   // X
  EXPECT_TRUE(segmentsIntersect(seg(0, 0, 2, 0), seg(1, 0, 1, 5)));   // T touch
  EXPECT_TRUE(segmentsIntersect(seg(0, 0, 2, 0), seg(2, 0, 3, 1)));   // shared endpoint
  EXPECT_FALSE(segmentsIntersect(seg(0, 0, 2, 0), seg(1, 0.1, 1, 5)));  // gap 0.1
}

TEST(SegmentsIntersect, ParallelAndCollinear) {
  EXPECT_FALSE(segmentsIntersect(seg(0, 0, 2, 0), seg(0, 1, 2, 1)));  // parallel apart
  EXPECT_TRUE(segmentsIntersect(seg(0, 0, 2, 0), seg(1, 0, 3, 0)));   // collinear overlap
  EXPECT_TRUE(segmentsIntersect(seg(0, 0, 4, 0), seg(1, 0, 2, 0)));   // contained
  EXPECT_FALSE(segmentsIntersect(seg(0, 0, 1, 0), seg(2, 0, 3, 0)));  // collinear gap
}

TEST(SegmentsIntersect, DegeneratePoints) {
  EXPECT_TRUE(segmentsIntersect(seg(1, 0, 1, 0), seg(0, 0, 2, 0)));   // point on segment
  EXPECT_FALSE(segmentsIntersect(seg(1, 1, 1, 1), seg(0, 0, 2, 0)));  // point off
  EXPECT_TRUE(segmentsIntersect(seg(1, 1, 1, 1), seg(1, 1, 1, 1)));   // same point
  EXPECT_FALSE(segmentsIntersect(seg(1, 1, 1, 1), seg(2, 2, 2, 2)));
}

TEST(SegmentIntersection, Points) {
  auto p = segmentIntersection(seg(0, 0, 2, 2), seg(0, 2, 2, 0));
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 1.0, 1e-12);
  EXPECT_NEAR(p->y(), 1.0, 1e-12);
  // Collinear overlap: the overlap point nearest s.a.
  p = segmentIntersection(seg(0, 0, 4, 0), seg(3, 0, 1, 0));
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 1.0, 1e-12);
  p = segmentIntersection(seg(2, 0, 4, 0), seg(0, 0, 3, 0));
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 2.0, 1e-12);
  EXPECT_FALSE(segmentIntersection(seg(0, 0, 1, 0), seg(0, 1, 1, 1)));
}

TEST(SegmentDistance, AllCases) {
  EXPECT_DOUBLE_EQ(segmentSegmentDistance(seg(0, 0, 2, 2), seg(0, 2, 2, 0)), 0.0);
  EXPECT_DOUBLE_EQ(segmentSegmentDistance(seg(0, 0, 2, 0), seg(0, 1.5, 2, 1.5)), 1.5);
  EXPECT_DOUBLE_EQ(segmentSegmentDistance(seg(0, 0, 1, 0), seg(3, 0, 4, 0)), 2.0);
  EXPECT_DOUBLE_EQ(segmentSegmentDistance(seg(0, 0, 1, 0), seg(0.5, 0, 3, 0)), 0.0);
  EXPECT_DOUBLE_EQ(segmentSegmentDistance(seg(0, 0, 0, 0), seg(3, 4, 3, 4)), 5.0);
  EXPECT_DOUBLE_EQ(segmentSegmentDistance(seg(0, 0, 2, 0), seg(1, 1, 1, 3)), 1.0);  // T gap
  // Symmetric.
  EXPECT_DOUBLE_EQ(segmentSegmentDistance(seg(1, 1, 1, 3), seg(0, 0, 2, 0)), 1.0);
}

TEST(SegmentDistance, NearlyParallelIsStable) {
  const Segment a = seg(0, 0, 100, 0);
  const Segment b = seg(0, 1e-3, 100, 1.0001e-3);
  const double d = segmentSegmentDistance(a, b);
  EXPECT_NEAR(d, 1e-3, 1e-9);
}

TEST(Ray, SegmentHitsMissesAndCollinear) {
  auto t = raySegment(Vec2(0, 0), Vec2(1, 0), seg(3, -1, 3, 1));
  ASSERT_TRUE(t);
  EXPECT_DOUBLE_EQ(*t, 3.0);
  EXPECT_FALSE(raySegment(Vec2(0, 0), Vec2(-1, 0), seg(3, -1, 3, 1)));  // behind
  EXPECT_FALSE(raySegment(Vec2(0, 0), Vec2(1, 0), seg(3, 0.5, 3, 1)));  // beside
  t = raySegment(Vec2(0, 0), Vec2(1, 0), seg(5, 0, 2, 0));              // collinear ahead
  ASSERT_TRUE(t);
  EXPECT_DOUBLE_EQ(*t, 2.0);
  t = raySegment(Vec2(3, 0), Vec2(1, 0), seg(2, 0, 5, 0));  // origin on collinear segment
  ASSERT_TRUE(t);
  EXPECT_DOUBLE_EQ(*t, 0.0);
  EXPECT_FALSE(raySegment(Vec2(0, 0), Vec2(1, 0), seg(0, 1, 5, 1)));  // parallel apart
  t = raySegment(Vec2(0, 0), Vec2(0, 2), seg(-1, 4, 1, 4));  // non-unit direction
  ASSERT_TRUE(t);
  EXPECT_DOUBLE_EQ(*t, 2.0);
}

TEST(Ray, Circle) {
  auto t = rayCircle(Vec2(0, 0), Vec2(1, 0), Circle{Vec2(5, 0), 1});
  ASSERT_TRUE(t);
  EXPECT_DOUBLE_EQ(*t, 4.0);
  EXPECT_FALSE(rayCircle(Vec2(0, 0), Vec2(-1, 0), Circle{Vec2(5, 0), 1}));
  EXPECT_FALSE(rayCircle(Vec2(0, 0), Vec2(1, 0), Circle{Vec2(5, 2), 1}));
  t = rayCircle(Vec2(5, 0), Vec2(1, 0), Circle{Vec2(5, 0), 1});  // inside
  ASSERT_TRUE(t);
  EXPECT_DOUBLE_EQ(*t, 0.0);
}

TEST(Clip, LiangBarsky) {
  const Box box{Vec2(0, 0), Vec2(10, 10)};
  auto c = clipToBox(seg(-5, 5, 15, 5), box);
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(c->a.x(), 0.0);
  EXPECT_DOUBLE_EQ(c->b.x(), 10.0);
  EXPECT_FALSE(clipToBox(seg(-5, -5, -1, 20), box));
  c = clipToBox(seg(2, 2, 3, 3), box);
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(c->a.x(), 2.0);
  c = clipToBox(seg(11, 5, 11, 5), box);  // point outside
  EXPECT_FALSE(c);
}

TEST(Circle, SegmentHit) {
  EXPECT_TRUE(segmentHitsCircle(seg(0, 0, 10, 0), Circle{Vec2(5, 0.5), 1.0}));
  EXPECT_FALSE(segmentHitsCircle(seg(0, 0, 10, 0), Circle{Vec2(5, 2), 1.0}));
  EXPECT_TRUE(segmentHitsCircle(seg(0, 0, 10, 0), Circle{Vec2(5, 2), 1.0}, 1.5));
}

}  // namespace
}  // namespace pecman::core
