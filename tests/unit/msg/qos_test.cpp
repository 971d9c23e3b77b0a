#include "shared/msg/dds/qos.hpp"

#include <gtest/gtest.h>

namespace pecman::dds {
namespace {

struct Seen {
  dds_reliability_kind_t rel;
  dds_duration_t blocking;
  dds_durability_kind_t dur;
  dds_history_kind_t hist;
  int32_t depth;
};

Seen inspect(const dds_qos_t* q) {
  Seen s{};
  EXPECT_TRUE(dds_qget_reliability(q, &s.rel, &s.blocking));
  EXPECT_TRUE(dds_qget_durability(q, &s.dur));
  EXPECT_TRUE(dds_qget_history(q, &s.hist, &s.depth));
  return s;
}

TEST(Qos, EveryEndpointIsXcdr1Only) {
  for (auto kind : {EndpointKind::kWriter, EndpointKind::kReader}) {
    auto q = makeQos(qos::map(), kind);
    ASSERT_TRUE(q.ok());
    uint32_t n = 0;
    dds_data_representation_id_t* ids = nullptr;
    ASSERT_TRUE(dds_qget_data_representation(q->get(), &n, &ids));
    ASSERT_EQ(n, 1u);
    EXPECT_EQ(ids[0], DDS_DATA_REPRESENTATION_XCDR1);
    dds_free(ids);
    dds_liveliness_kind_t lk;
    dds_duration_t lease;
    ASSERT_TRUE(dds_qget_liveliness(q->get(), &lk, &lease));
    EXPECT_EQ(lk, DDS_LIVELINESS_AUTOMATIC);
    EXPECT_EQ(lease, DDS_INFINITY);
  }
}

TEST(Qos, PresetsMatchTheRosProfiles) {
  struct Case {
    const char* name;
    QosProfile p;
    dds_reliability_kind_t rel;
    dds_durability_kind_t dur;
    int32_t depth;
  };
  const Case cases[] = {
      {"sensorData", qos::sensorData(), DDS_RELIABILITY_BEST_EFFORT, DDS_DURABILITY_VOLATILE, 5},
      {"defaults", qos::defaults(), DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_VOLATILE, 10},
      {"map", qos::map(), DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_TRANSIENT_LOCAL, 1},
      {"plan", qos::plan(), DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_VOLATILE, 1},
      {"markers", qos::markers(), DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_VOLATILE, 10},
      {"markersLatched", qos::markersLatched(), DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_TRANSIENT_LOCAL, 1},
      {"tf", qos::tf(), DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_VOLATILE, 100},
      {"tfStatic", qos::tfStatic(), DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_TRANSIENT_LOCAL, 1},
      {"tfStaticListener", qos::tfStaticListener(), DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_TRANSIENT_LOCAL, 100},
      {"heartbeat", qos::heartbeat(), DDS_RELIABILITY_BEST_EFFORT, DDS_DURABILITY_VOLATILE, 1},
      {"estop", qos::estop(), DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_TRANSIENT_LOCAL, 1},
      {"coordCommand", qos::coordCommand(), DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_VOLATILE, 1},
      {"obstacles", qos::obstacles(), DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_VOLATILE, 5},
      {"mapDelta", qos::mapDelta(), DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_TRANSIENT_LOCAL, 256},
      {"discoveryInfo", qos::discoveryInfo(), DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_TRANSIENT_LOCAL, 1},
  };
  for (const Case& c : cases) {
    auto q = makeQos(c.p, EndpointKind::kWriter);
    ASSERT_TRUE(q.ok()) << c.name;
    const Seen s = inspect(q->get());
    EXPECT_EQ(s.rel, c.rel) << c.name;
    EXPECT_EQ(s.dur, c.dur) << c.name;
    EXPECT_EQ(s.hist, DDS_HISTORY_KEEP_LAST) << c.name;
    EXPECT_EQ(s.depth, c.depth) << c.name;
    if (c.rel == DDS_RELIABILITY_RELIABLE) {
      EXPECT_GT(s.blocking, 0) << c.name << ": reliable writers need a finite, non-zero blocking time";
      EXPECT_NE(s.blocking, DDS_INFINITY) << c.name;
    } else {
      EXPECT_EQ(s.blocking, 0) << c.name;
    }
  }
}

TEST(Qos, TransientLocalWriterGetsDurabilityServiceWithSameHistory) {
  auto q = makeQos(qos::mapDelta(), EndpointKind::kWriter);
  ASSERT_TRUE(q.ok());
  dds_duration_t cleanup;
  dds_history_kind_t hk;
  int32_t depth, ms, mi, mspi;
  ASSERT_TRUE(dds_qget_durability_service(q->get(), &cleanup, &hk, &depth, &ms, &mi, &mspi));
  EXPECT_EQ(hk, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(depth, 256);
  EXPECT_EQ(ms, DDS_LENGTH_UNLIMITED);
  bool autodispose = true;
  ASSERT_TRUE(dds_qget_writer_data_lifecycle(q->get(), &autodispose));
  EXPECT_FALSE(autodispose);
  auto vol = makeQos(qos::plan(), EndpointKind::kWriter);
  EXPECT_FALSE(dds_qget_durability_service(vol->get(), &cleanup, &hk, &depth, &ms, &mi, &mspi));
}

TEST(Qos, KeepAllAndIgnoreLocal) {
  QosProfile p = qos::defaults();
  p.depth = 0;
  p.ignore_local_participant = true;
  auto q = makeQos(p, EndpointKind::kReader);
  ASSERT_TRUE(q.ok());
  EXPECT_EQ(inspect(q->get()).hist, DDS_HISTORY_KEEP_ALL);
  dds_ignorelocal_kind_t ig;
  ASSERT_TRUE(dds_qget_ignorelocal(q->get(), &ig));
  EXPECT_EQ(ig, DDS_IGNORELOCAL_PARTICIPANT);
}

TEST(Qos, RejectsBadProfiles) {
  QosProfile p = qos::defaults();
  p.depth = -1;
  EXPECT_FALSE(makeQos(p, EndpointKind::kWriter).ok());
  p = qos::defaults();
  p.max_blocking_time = std::chrono::nanoseconds(-1);
  EXPECT_FALSE(makeQos(p, EndpointKind::kWriter).ok());
}

}  // namespace
}  // namespace pecman::dds
