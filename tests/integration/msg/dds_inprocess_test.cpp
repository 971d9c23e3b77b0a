// Two participants in one process (one domain per test process, loopback
// config): every message type, late joiners, user data, the waitset, write
// time-outs and participant configuration errors.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>

#include "shared/msg/convert_nav.hpp"
#include "shared/msg/dds/testing/test_domain.hpp"
#include "shared/msg/dds/waitset.hpp"
#include "tests/integration/msg/message_cases.hpp"

namespace pecman::msgtest {
namespace {

using namespace std::chrono_literals;

dds::Participant participant() {
  auto o = dds::testing::testParticipantOptions();
  EXPECT_TRUE(o.ok()) << o.error().message;
  auto p = dds::Participant::create(*o);
  EXPECT_TRUE(p.ok()) << p.error().message;
  return std::move(p).value();
}

TEST(DdsInProcess, EveryMessageTypeBetweenTwoParticipants) {
  const dds::Participant a = participant();
  const dds::Participant b = participant();
  int types = 0;
  forEachMessageType([&]<class T>(const char* name, const dds::QosProfile& q) {
    SCOPED_TRACE(name);
    const std::string topic = std::string("/pecman_test/") + name;
    roundTrip<T>(a, b, topic, topic, q);
    ++types;
  });
  EXPECT_EQ(types, 19);
}

TEST(DdsInProcess, LargeMapReachesLateJoinerThroughTransientLocal) {
  const dds::Participant a = participant();
  const dds::Participant b = participant();
  auto w = dds::Writer<idl::OccupancyGrid>::create(a, "/map", dds::qos::map());
  ASSERT_TRUE(w.ok()) << w.error().message;
  core::OccupancyGrid g;
  g.width = 4000;
  g.height = 4000;
  g.resolution = 0.05;
  g.data.resize(std::size_t{g.width} * g.height);
  for (std::size_t i = 0; i < g.data.size(); ++i) g.data[i] = static_cast<std::int8_t>((i * 7919) % 102 - 1);
  auto s = msg::toOccupancyGridMsg(g, msg::Header{msg::RosTime{10, 0}, "map"});
  ASSERT_TRUE(s.ok());
  auto st = w->write(*s);  // no reader yet: kept for late joiners
  ASSERT_TRUE(st.ok()) << st.error().message;
  ASSERT_EQ(*st, dds::WriteStatus::kWritten);

  const auto t0 = std::chrono::steady_clock::now();
  auto r = dds::Reader<idl::OccupancyGrid>::create(b, "/map", dds::qos::map());
  ASSERT_TRUE(r.ok()) << r.error().message;
  auto has = r->waitForData(30s);
  ASSERT_TRUE(has.ok() && *has) << "late joiner got no map";
  auto got = r->takeOne();
  ASSERT_TRUE(got.ok()) << got.error().message;
  ASSERT_TRUE(got->has_value());
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[ measure ] 4000x4000 OccupancyGrid (16 MB) to a late joiner in %.3f s\n", secs);
  auto back = msg::fromDds(***got);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->value.data, g.data);
}

TEST(DdsInProcess, TransientLocalDepthIsHonouredForLateJoiners) {
  const dds::Participant a = participant();
  const dds::Participant b = participant();
  auto w = dds::Writer<idl::Heartbeat>::create(a, "/robot1/tl_log", dds::qos::mapDelta());  // TL, KEEP_LAST 256
  ASSERT_TRUE(w.ok());
  for (std::uint64_t i = 0; i < 5; ++i) {
    idl::Heartbeat h{};
    h.seq = i;
    h.sender = const_cast<char*>("robot1");
    ASSERT_TRUE(w->write(h).ok());
  }
  auto r = dds::Reader<idl::Heartbeat>::create(b, "/robot1/tl_log", dds::qos::mapDelta());
  ASSERT_TRUE(r.ok());
  std::vector<std::uint64_t> seqs;
  while (seqs.size() < 5) {
    auto has = r->waitForData(10s);
    ASSERT_TRUE(has.ok() && *has) << "got " << seqs.size() << " of 5 historical samples";
    ASSERT_TRUE(r->take([&](const idl::Heartbeat& h, const dds::SampleInfo&) { seqs.push_back(h.seq); }).ok());
  }
  EXPECT_EQ(seqs, (std::vector<std::uint64_t>{0, 1, 2, 3, 4}));
}

TEST(DdsInProcess, RemoteParticipantSeesRosUserData) {
  const dds::Participant a = participant();
  const dds::Participant b = participant();
  const dds_entity_t rd = dds_create_reader(b.handle(), DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr);
  ASSERT_GT(rd, 0);
  auto guid = a.guid();
  ASSERT_TRUE(guid.ok());
  bool found = false;
  const dds_entity_t ws = dds_create_waitset(b.handle());
  const dds_entity_t rc = dds_create_readcondition(rd, DDS_ANY_STATE);
  ASSERT_EQ(dds_waitset_attach(ws, rc, 0), DDS_RETCODE_OK);
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (!found && std::chrono::steady_clock::now() < deadline) {
    dds_attach_t xs[1];
    ASSERT_GE(dds_waitset_wait(ws, xs, 1, DDS_SECS(1)), 0);
    void* ptrs[8] = {};
    dds_sample_info_t infos[8];
    const int n = dds_take(rd, ptrs, infos, 8, 8);
    for (int i = 0; i < n; ++i) {
      const auto* p = static_cast<const dds_builtintopic_participant_t*>(ptrs[i]);
      if (!infos[i].valid_data || std::memcmp(p->key.v, guid->data(), 16) != 0) continue;
      void* ud = nullptr;
      size_t sz = 0;
      ASSERT_TRUE(dds_qget_userdata(p->qos, &ud, &sz));
      EXPECT_EQ(std::string(static_cast<const char*>(ud), sz), "enclave=/;");
      dds_free(ud);
      found = true;
    }
    if (n > 0) dds_return_loan(rd, ptrs, n);
  }
  dds_delete(ws);
  EXPECT_TRUE(found) << "participant A never discovered by B";
}

TEST(DdsInProcess, WaitSetDispatchesAndStopsFromAnotherThread) {
  const dds::Participant a = participant();
  const dds::Participant b = participant();
  auto w = dds::Writer<idl::Bool>::create(a, "/robot1/estop", dds::qos::defaults());
  auto r = dds::Reader<idl::Bool>::create(b, "/robot1/estop", dds::qos::defaults());
  ASSERT_TRUE(w.ok() && r.ok());
  ASSERT_TRUE(w->waitForReaders(1, kMatchTimeout).ok());
  ASSERT_TRUE(r->waitForWriters(1, kMatchTimeout).ok());
  auto ws = dds::WaitSet::create(b);
  ASSERT_TRUE(ws.ok()) << ws.error().message;
  int trues = 0;
  const dds::StopToken stop = ws->stopToken();
  ASSERT_TRUE(ws->attach(*r, [&] {
                  (void)r->take([&](const idl::Bool& m, const dds::SampleInfo&) { trues += m.data ? 1 : 0; });
                  if (trues == 3) stop.requestStop();
                }).ok());
  EXPECT_FALSE(ws->stopRequested());
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(w->write(*msg::toBoolMsg(true)).ok());
  auto run = ws->run();  // returns once the callback has seen 3 samples
  ASSERT_TRUE(run.ok()) << run.error().message;
  EXPECT_EQ(trues, 3);
  EXPECT_TRUE(ws->stopRequested());

  // A run() blocked with no data returns as soon as another thread stops it.
  ASSERT_TRUE(ws->clearStop().ok());
  std::thread stopper([&] { ws->requestStop(); });
  run = ws->run();
  stopper.join();
  EXPECT_TRUE(run.ok());
  auto n = ws->dispatch(10s);  // stopped: returns at once, runs nothing
  ASSERT_TRUE(n.ok());
  EXPECT_EQ(*n, 0u);
}

TEST(DdsInProcess, ReliableWriterTimesOutOnAStuckReader) {
  const dds::Participant a = participant();
  const dds::Participant b = participant();
  dds::QosProfile q = dds::qos::defaults();
  q.max_blocking_time = 50ms;
  auto w = dds::Writer<idl::OccupancyGrid>::create(a, "/robot1/stuck", q);
  ASSERT_TRUE(w.ok());
  // A reader that accepts one sample and then refuses more (KEEP_ALL, 1 sample).
  auto rq = dds::makeQos(dds::QosProfile{dds::Reliability::kReliable, dds::Durability::kVolatile, 0}, dds::EndpointKind::kReader);
  ASSERT_TRUE(rq.ok());
  dds_qset_resource_limits(rq->get(), 1, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  const dds_entity_t topic = dds_create_topic(b.handle(), &msg::MsgTraits<idl::OccupancyGrid>::descriptor(),
                                              "rt/robot1/stuck", nullptr, nullptr);
  ASSERT_GT(topic, 0);
  const dds_entity_t rd = dds_create_reader(b.handle(), topic, rq->get(), nullptr);
  ASSERT_GT(rd, 0);
  ASSERT_TRUE(w->waitForReaders(1, kMatchTimeout).ok());
  core::OccupancyGrid g;
  g.width = g.height = 512;  // 256 KiB per sample: the writer history fills quickly
  g.data.assign(std::size_t{512} * 512, 0);
  auto s = msg::toOccupancyGridMsg(g, msg::Header{msg::RosTime{}, "map"});
  ASSERT_TRUE(s.ok());
  int timeouts = 0;
  for (int i = 0; i < 100 && timeouts == 0; ++i) {
    auto st = w->write(*s);
    ASSERT_TRUE(st.ok()) << st.error().message;
    timeouts += *st == dds::WriteStatus::kTimedOut ? 1 : 0;
  }
  EXPECT_EQ(timeouts, 1) << "dds_write never reported a time-out";
}

TEST(DdsInProcess, ConfigErrorsAreReported) {
  // Bad XML for an unused domain id: dds_create_domain fails with a message.
  dds::ParticipantOptions bad;
  bad.domain_id = *dds::testing::testDomainId();
  bad.config = "<CycloneDDS><Domain><NoSuchElement>1</NoSuchElement></Domain></CycloneDDS>";
  auto p = dds::Participant::create(bad);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error().message.find("dds_create_domain(domain"), std::string::npos) << p.error().message;

  // Same domain asked for with two different configs in one process.
  dds::ParticipantOptions o1;
  o1.domain_id = *dds::testing::testDomainId();
  o1.config = dds::testing::loopbackConfigUri();
  auto first = dds::Participant::create(o1);
  ASSERT_TRUE(first.ok()) << first.error().message;
  auto same = dds::Participant::create(o1);
  EXPECT_TRUE(same.ok()) << "a second participant on the same configured domain must work";
  dds::ParticipantOptions o2 = o1;
  o2.config = "<CycloneDDS><Domain><General><AllowMulticast>false</AllowMulticast></General></Domain></CycloneDDS>";
  auto other = dds::Participant::create(o2);
  ASSERT_FALSE(other.ok());
  EXPECT_NE(other.error().message.find("different Cyclone config"), std::string::npos) << other.error().message;
}

TEST(DdsInProcess, SecurityPropertiesReachCyclone) {
  // Files that do not exist: creation must fail (and say so), proving the
  // dds.sec.* properties are applied. Real PKI tests live with the PKI work.
  auto o = dds::testing::testParticipantOptions();
  ASSERT_TRUE(o.ok());
  o->security = dds::SecurityOptions::fromKeystoreEnclave("/nonexistent/keystore/enclaves/robot1");
  auto p = dds::Participant::create(*o);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error().message.find("with DDS Security"), std::string::npos) << p.error().message;
  o->security->governance = "governance.p7s";  // not a URI: rejected before Cyclone
  p = dds::Participant::create(*o);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error().message, "security: governance 'governance.p7s' is not a file: or data:, URI");
}

TEST(DdsInProcess, EndpointErrorsNameTheTopic) {
  const dds::Participant a = participant();
  auto bad = dds::Writer<idl::Bool>::create(a, "robot1/estop", dds::qos::defaults());
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("robot1/estop"), std::string::npos);
  auto r = dds::Reader<idl::Bool>::create(a, "/robot1/estop", dds::qos::defaults());
  ASSERT_TRUE(r.ok());
  auto t = r->waitForWriters(1, 100ms);
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().message.rfind("rt/robot1/estop: 0 of 1 writers matched after", 0), 0u) << t.error().message;
  EXPECT_EQ(r->endpoint().typeName(), "std_msgs::msg::dds_::Bool_");
}

}  // namespace
}  // namespace pecman::msgtest
