// pecman::dds reader-side sample drop (shared/msg/dds/sample_drop.hpp): the
// parser, the decision rate, the topic filter, and a real reader losing
// samples on a private domain.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "shared/msg/convert_nav.hpp"
#include "shared/msg/dds/endpoint.hpp"
#include "shared/msg/dds/sample_drop.hpp"
#include "shared/msg/dds/testing/test_domain.hpp"

namespace {

using namespace pecman;

struct DropOff {
  ~DropOff() { dds::setSampleDrop({}); }
};

TEST(SampleDrop, ParsesTheVariablesAndNamesBadOnes) {
  auto off = dds::parseSampleDrop(nullptr, nullptr, nullptr);
  ASSERT_TRUE(off);
  EXPECT_EQ(off->probability, 0.0);
  auto on = dds::parseSampleDrop("0.2", "7", "rt/robot1/,heartbeat");
  ASSERT_TRUE(on);
  EXPECT_DOUBLE_EQ(on->probability, 0.2);
  EXPECT_EQ(on->seed, 7u);
  ASSERT_EQ(on->topics.size(), 2u);
  EXPECT_EQ(on->topics[1], "heartbeat");
  for (const char* bad : {"1.5", "-0.1", "abc", "0.2x", "nan"}) {
    auto e = dds::parseSampleDrop(bad, nullptr, nullptr);
    ASSERT_FALSE(e) << bad;
    EXPECT_NE(e.error().message.find("PECMAN_DDS_DROP"), std::string::npos);
  }
  EXPECT_FALSE(dds::parseSampleDrop("0.1", "-3", nullptr));
  EXPECT_FALSE(dds::parseSampleDrop("0.1", nullptr, "a,,b"));
}

TEST(SampleDrop, DropsAboutTheConfiguredFractionOnlyOnMatchingTopics) {
  DropOff guard;
  dds::setSampleDrop({0.2, 1, {"rt/robot1/"}});
  const std::uint64_t before = dds::droppedSamples();
  int dropped = 0;
  constexpr int kN = 20000;
  for (int k = 0; k < kN; ++k) dropped += dds::detail::dropReceivedSample("rt/robot1/plan") ? 1 : 0;
  EXPECT_NEAR(dropped, 0.2 * kN, 0.2 * kN * 0.08);  // binomial sd is ~57; 320 is > 5 sd
  EXPECT_EQ(dds::droppedSamples() - before, static_cast<std::uint64_t>(dropped));
  for (int k = 0; k < 1000; ++k) EXPECT_FALSE(dds::detail::dropReceivedSample("rt/robot2/plan"));
  dds::setSampleDrop({});
  for (int k = 0; k < 1000; ++k) EXPECT_FALSE(dds::detail::dropReceivedSample("rt/robot1/plan"));
  dds::setSampleDrop({1.0, 1, {}});
  for (int k = 0; k < 100; ++k) EXPECT_TRUE(dds::detail::dropReceivedSample("rt/anything"));
}

TEST(SampleDrop, AReaderLosesSamplesOnAReliableTopic) {
  DropOff guard;
  auto po = dds::testing::testParticipantOptions();
  ASSERT_TRUE(po) << po.error().message;
  auto pp = dds::Participant::create(*po);
  ASSERT_TRUE(pp) << pp.error().message;
  auto w = dds::Writer<msg::idl::Bool>::create(*pp, "/drop_test/flag", dds::qos::defaults());
  auto r = dds::Reader<msg::idl::Bool>::create(*pp, "/drop_test/flag", dds::qos::defaults());
  ASSERT_TRUE(w && r);
  ASSERT_TRUE(w->waitForReaders(1, std::chrono::seconds(5)));
  dds::setSampleDrop({0.5, 3, {"drop_test"}});
  int received = 0;
  constexpr int kN = 400;
  for (int k = 0; k < kN; ++k) {
    ASSERT_TRUE(w->write(msg::toBoolMsg(k % 2 == 0)));
    if (k % 8 == 7) {  // KEEP_LAST 10: take before the history overflows
      auto n = r->take([&](const msg::idl::Bool&, const dds::SampleInfo&) { ++received; });
      ASSERT_TRUE(n);
    }
  }
  auto n = r->take([&](const msg::idl::Bool&, const dds::SampleInfo&) { ++received; });
  ASSERT_TRUE(n);
  EXPECT_GT(received, kN / 4);
  EXPECT_LT(received, 3 * kN / 4);
}

}  // namespace
