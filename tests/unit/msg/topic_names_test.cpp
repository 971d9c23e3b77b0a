#include "shared/msg/dds/topic_names.hpp"

#include <gtest/gtest.h>

namespace pecman::dds {
namespace {

TEST(TopicNames, RosToDds) {
  EXPECT_EQ(*ddsTopicName("/robot1/scan"), "rt/robot1/scan");
  EXPECT_EQ(*ddsTopicName("/map"), "rt/map");
  EXPECT_EQ(*ddsTopicName("/tf_static"), "rt/tf_static");
}

TEST(TopicNames, RejectsInvalidRosNames) {
  const char* bad[] = {"", "scan", "/", "/robot1/", "/robot1//scan", "/robot-1/scan", "/1robot/scan",
                       "/robot1/9scan", "~/scan", "/{ns}/scan", "/a b"};
  for (const char* b : bad) {
    auto r = ddsTopicName(b);
    EXPECT_FALSE(r.ok()) << "'" << b << "' accepted";
    if (!r.ok()) {
      EXPECT_NE(r.error().message.find("ROS topic"), std::string::npos);
    }
  }
  EXPECT_FALSE(ddsTopicName("/" + std::string(kMaxRosTopicLength, 'a')).ok());
  EXPECT_TRUE(ddsTopicName("/" + std::string(kMaxRosTopicLength - 1, 'a')).ok());
}

TEST(TopicNames, RosTopicJoinsNamespace) {
  EXPECT_EQ(*rosTopic("robot1", "scan"), "/robot1/scan");
  EXPECT_EQ(*rosTopic("/robot1", "scan"), "/robot1/scan");
  EXPECT_EQ(*rosTopic("/robot1/", "map/updates"), "/robot1/map/updates");
  EXPECT_EQ(*rosTopic("", "map"), "/map");
  EXPECT_EQ(*rosTopic("/", "map"), "/map");
  EXPECT_FALSE(rosTopic("robot1", "/scan").ok());
  EXPECT_FALSE(rosTopic("robot1", "").ok());
  EXPECT_FALSE(rosTopic("robot 1", "scan").ok());
}

TEST(TopicNames, DdsToRos) {
  EXPECT_EQ(rosTopicFromDds("rt/robot1/scan"), std::optional<std::string>("/robot1/scan"));
  EXPECT_EQ(rosTopicFromDds("ros_discovery_info"), std::nullopt);
  EXPECT_EQ(rosTopicFromDds("rq/x/getRequest"), std::nullopt);
  EXPECT_EQ(rosTypeFromDds("nav_msgs::msg::dds_::OccupancyGrid_"),
            std::optional<std::string>("nav_msgs/msg/OccupancyGrid"));
  EXPECT_EQ(rosTypeFromDds("pecman_msgs::msg::dds_::MapDelta_"), std::optional<std::string>("pecman_msgs/msg/MapDelta"));
  EXPECT_EQ(rosTypeFromDds("nav_msgs::srv::dds_::GetMap_Request_"),
            std::optional<std::string>("nav_msgs/srv/GetMap_Request"));
  EXPECT_EQ(rosTypeFromDds("nav_msgs::msg::OccupancyGrid"), std::nullopt);
  EXPECT_EQ(rosTypeFromDds("Plain"), std::nullopt);
  EXPECT_EQ(rosTypeFromDds("nav_msgs::msg::dds_::Path"), std::nullopt);
}

}  // namespace
}  // namespace pecman::dds
