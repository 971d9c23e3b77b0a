#include "shared/msg/markers.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace pecman::msg {
namespace {

const Header kHeader{RosTime{5, 0}, "map"};

TEST(Markers, WallsAreOneLineListWithTwoPointsPerWall) {
  const std::vector<core::Segment> walls = {{core::Vec2(0, 0), core::Vec2(4, 0)}, {core::Vec2(4, 0), core::Vec2(4, 3)}};
  auto s = wallMarkers(walls, kHeader);
  ASSERT_TRUE(s.ok()) << s.error().message;
  ASSERT_EQ((*s)->markers._length, 1u);
  const idl::Marker& m = (*s)->markers._buffer[0];
  EXPECT_EQ(m.type, visualization_msgs_msg_dds__Marker_Constants_LINE_LIST);
  EXPECT_EQ(m.action, visualization_msgs_msg_dds__Marker_Constants_ADD);
  EXPECT_STREQ(m.ns, "walls");
  EXPECT_STREQ(m.header.frame_id, "map");
  EXPECT_DOUBLE_EQ(m.pose.orientation.w, 1.0);
  EXPECT_GT(m.scale.x, 0.0);
  EXPECT_GT(m.color.a, 0.0f);
  ASSERT_EQ(m.points._length, 4u);
  EXPECT_DOUBLE_EQ(m.points._buffer[3].x, 4.0);
  EXPECT_DOUBLE_EQ(m.points._buffer[3].y, 3.0);
  EXPECT_EQ(m.lifetime.sec, 0);  // forever
}

TEST(Markers, PathTreeKingUseDistinctNamespacesAndTypes) {
  const std::vector<core::Vec2> path = {{0, 0}, {1, 1}, {2, 1}};
  auto p = pathMarkers(path, 2, kHeader);
  ASSERT_TRUE(p.ok());
  EXPECT_STREQ((*p)->markers._buffer[0].ns, "robot2/path");
  EXPECT_EQ((*p)->markers._buffer[0].type, visualization_msgs_msg_dds__Marker_Constants_LINE_STRIP);
  EXPECT_EQ((*p)->markers._buffer[0].points._length, 3u);
  const std::vector<core::Segment> edges = {{core::Vec2(0, 0), core::Vec2(1, 0)}};
  auto t = treeMarkers(edges, 2, kHeader);
  ASSERT_TRUE(t.ok());
  EXPECT_STREQ((*t)->markers._buffer[0].ns, "robot2/tree");
  EXPECT_LT((*t)->markers._buffer[0].color.a, 1.0f);
  auto k = kingMarkers(path, kHeader);
  ASSERT_TRUE(k.ok());
  EXPECT_EQ((*k)->markers._buffer[0].type, visualization_msgs_msg_dds__Marker_Constants_SPHERE_LIST);
  EXPECT_NE(robotColor(0).r, robotColor(1).r);
}

TEST(Markers, BuilderDeleteAllGoesFirstAndTextUsesPose) {
  MarkerArrayBuilder b(kHeader);
  b.text({"labels", 4, {}, 0.3, 1.0}, core::Vec2(2, 3), "KING");
  b.deleteAll();
  auto s = b.build();
  ASSERT_TRUE(s.ok()) << s.error().message;
  ASSERT_EQ((*s)->markers._length, 2u);
  EXPECT_EQ((*s)->markers._buffer[0].action, visualization_msgs_msg_dds__Marker_Constants_DELETEALL);
  const idl::Marker& text = (*s)->markers._buffer[1];
  EXPECT_EQ(text.type, visualization_msgs_msg_dds__Marker_Constants_TEXT_VIEW_FACING);
  EXPECT_STREQ(text.text, "KING");
  EXPECT_DOUBLE_EQ(text.pose.position.x, 2.0);
  EXPECT_DOUBLE_EQ(text.pose.position.z, 1.0);
  EXPECT_EQ(text.points._length, 0u);
  EXPECT_EQ(text.id, 4);
}

TEST(Markers, Errors) {
  const std::vector<core::Vec2> bad = {{0, 0}, {std::nan(""), 1}};
  auto r = MarkerArrayBuilder(kHeader).lineStrip({"p", 1, {}, 0.1, 0.0}, bad).build();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "MarkerArray: markers[0] (ns 'p', id 1) point 1 is not finite");
  const std::vector<core::Vec2> ok = {{0, 0}};
  r = MarkerArrayBuilder(kHeader).spheres({"k", 0, {}, 0.0, 0.0}, ok).build();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("width = 0"), std::string::npos);
  r = MarkerArrayBuilder(kHeader).spheres({"k", 0, {1.5f, 0, 0, 1}, 0.1, 0.0}, ok).build();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("outside 0..1"), std::string::npos);
  r = MarkerArrayBuilder(Header{RosTime{}, "/map"}).spheres({"k", 0, {}, 0.1, 0.0}, ok).build();
  EXPECT_FALSE(r.ok());
}

}  // namespace
}  // namespace pecman::msg
