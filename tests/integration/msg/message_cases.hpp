// One deterministic sample per wire type (makeSample) and a field-by-field
// comparison (expectSame, gtest EXPECTs), plus roundTrip(): write a sample on
// one topic and check what arrives on another (the same topic in-process, the
// echo peer's output topic across processes).
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "shared/msg/dds/endpoint.hpp"
#include "tests/integration/msg/message_catalog.hpp"

namespace pecman::msgtest {

template <class T>
struct Tag {};

#define PECMAN_CASE(T)                  \
  msg::Sample<T> makeSample(Tag<T>);    \
  void expectSame(const T& got, const T& want)
PECMAN_CASE(idl::OccupancyGrid);
PECMAN_CASE(idl::LaserScan);
PECMAN_CASE(idl::PoseStamped);
PECMAN_CASE(idl::PoseWithCovarianceStamped);
PECMAN_CASE(idl::Path);
PECMAN_CASE(idl::Twist);
PECMAN_CASE(idl::TwistStamped);
PECMAN_CASE(idl::Odometry);
PECMAN_CASE(idl::TFMessage);
PECMAN_CASE(idl::TransformStamped);
PECMAN_CASE(idl::Bool);
PECMAN_CASE(idl::Marker);
PECMAN_CASE(idl::MarkerArray);
PECMAN_CASE(idl::ObstacleArray);
PECMAN_CASE(idl::CoordCommand);
PECMAN_CASE(idl::Heartbeat);
PECMAN_CASE(idl::EstopState);
PECMAN_CASE(idl::MapDelta);
PECMAN_CASE(idl::ParticipantEntitiesInfo);
#undef PECMAN_CASE

inline constexpr std::chrono::seconds kMatchTimeout{15};
inline constexpr std::chrono::seconds kDataTimeout{5};
inline constexpr std::chrono::milliseconds kBestEffortRetry{250};

/// Writes makeSample<T>() on `in_topic` from `tx` and expects an equal sample
/// on `out_topic` at `rx`. Waits on matched status (both ends) before writing.
/// Best-effort types are re-sent (every 250 ms, up to 40 times): matching is
/// asymmetric, so the remote reader may not know our writer yet when our
/// writer already knows the reader, and it then drops best-effort data
/// (measured: the first sample was lost in about half of the two-process runs).
template <class T>
void roundTrip(const dds::Participant& tx, const dds::Participant& rx, const std::string& in_topic,
               const std::string& out_topic, const dds::QosProfile& qos) {
  auto w = dds::Writer<T>::create(tx, in_topic, qos);
  ASSERT_TRUE(w.ok()) << w.error().message;
  auto r = dds::Reader<T>::create(rx, out_topic, qos);
  ASSERT_TRUE(r.ok()) << r.error().message;
  auto wm = w->waitForReaders(1, kMatchTimeout);
  ASSERT_TRUE(wm.ok()) << wm.error().message;
  auto rm = r->waitForWriters(1, kMatchTimeout);
  ASSERT_TRUE(rm.ok()) << rm.error().message;
  const msg::Sample<T> sent = makeSample(Tag<T>{});
  const bool reliable = qos.reliability == dds::Reliability::kReliable;
  const int attempts = reliable ? 1 : 40;
  const std::chrono::nanoseconds wait = reliable ? std::chrono::nanoseconds(kDataTimeout) : kBestEffortRetry;
  std::size_t received = 0;
  for (int a = 0; a < attempts && received == 0; ++a) {
    auto st = w->write(sent);
    ASSERT_TRUE(st.ok()) << st.error().message;
    ASSERT_EQ(*st, dds::WriteStatus::kWritten);
    auto has = r->waitForData(wait);
    ASSERT_TRUE(has.ok()) << has.error().message;
    if (!*has) continue;
    auto n = r->take([&](const T& got, const dds::SampleInfo& info) {
      EXPECT_NE(info.source_timestamp_ns, 0);
      expectSame(got, *sent);
    });
    ASSERT_TRUE(n.ok()) << n.error().message;
    received += *n;
  }
  if (reliable) {
    EXPECT_EQ(received, 1u) << in_topic << " -> " << out_topic;
  } else {
    EXPECT_GE(received, 1u) << in_topic << " -> " << out_topic;  // a late copy of a re-sent sample may also arrive
  }
}

}  // namespace pecman::msgtest
