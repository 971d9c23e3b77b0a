#include <gtest/gtest.h>

#include <cstdlib>

#include "shared/msg/dds/participant.hpp"

namespace pecman::dds {
namespace {

TEST(DomainId, Parse) {
  EXPECT_EQ(*parseDomainId("0", "x"), 0u);
  EXPECT_EQ(*parseDomainId("42", "x"), 42u);
  EXPECT_EQ(*parseDomainId("232", "x"), 232u);
  for (const char* bad : {"", "-1", "233", "4x", " 4", "0x10", "99999999999"}) {
    auto r = parseDomainId(bad, "ROS_DOMAIN_ID");
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.error().message.rfind("ROS_DOMAIN_ID: domain id", 0), 0u) << r.error().message;
  }
}

// Environment-dependent cases; each gtest case runs in its own ctest process.
TEST(DomainId, ExplicitOptionWinsOverEnvironment) {
  ::setenv("ROS_DOMAIN_ID", "17", 1);
  ParticipantOptions o;
  EXPECT_EQ(*resolveDomainId(o), 17u);
  o.domain_id = 3;
  EXPECT_EQ(*resolveDomainId(o), 3u);
  o.domain_id = 500;
  EXPECT_FALSE(resolveDomainId(o).ok());
  ::setenv("ROS_DOMAIN_ID", "", 1);
  EXPECT_EQ(*resolveDomainId(ParticipantOptions{}), 0u);
  ::setenv("ROS_DOMAIN_ID", "abc", 1);
  auto r = resolveDomainId(ParticipantOptions{});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("ROS_DOMAIN_ID"), std::string::npos);
  ::unsetenv("ROS_DOMAIN_ID");
  EXPECT_EQ(*resolveDomainId(ParticipantOptions{}), 0u);
}

}  // namespace
}  // namespace pecman::dds
