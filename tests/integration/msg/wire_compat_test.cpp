// Wire compatibility with ROS 2 Humble + rmw_cyclonedds_cpp, checked with the
// plain Cyclone C API the way a ROS process would see our traffic:
// - topic and type names spelled as literal ROS strings ("rt/robot1/plan",
//   "nav_msgs::msg::dds_::Path_"), and a descriptor WITHOUT XTypes type
//   information, like rmw_cyclonedds's sertype, so Cyclone matches on the
//   type-name string exactly as it does against a real ROS node;
// - reader QoS set by hand as rmw_cyclonedds sets it;
// - raw CDR taken with dds_takecdr and decoded by hand as XCDR1 (plain CDR,
//   alignment = size up to 8, from the byte after the 4-byte header).
// What the "server" sends goes through pecman::dds::Writer, as in the fleet.
#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "shared/msg/convert_fleet.hpp"
#include "shared/msg/convert_nav.hpp"
#include "shared/msg/dds/testing/test_domain.hpp"
#include "tests/integration/msg/message_cases.hpp"

namespace pecman::msgtest {
namespace {

using namespace std::chrono_literals;

/// The generated ops (layout) under a literal ROS type name, without type
/// information (rmw_cyclonedds Humble sends none).
dds_topic_descriptor_t rosDescriptor(const dds_topic_descriptor_t& gen, const char* ros_type_name) {
  return dds_topic_descriptor_t{gen.m_size, gen.m_align, gen.m_flagset & ~DDS_TOPIC_XTYPES_METADATA, 0u,
                                ros_type_name, nullptr, gen.m_nops, gen.m_ops, "", {nullptr, 0}, {nullptr, 0}, 0};
}

/// Reader QoS exactly as rmw_cyclonedds create_readwrite_qos builds it.
dds_qos_t* rosReaderQos(bool reliable, bool transient_local, int32_t depth,
                        dds_data_representation_id_t repr = DDS_DATA_REPRESENTATION_XCDR1) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
                       reliable ? DDS_INFINITY : 0);
  dds_qset_durability(q, transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, depth);
  dds_qset_liveliness(q, DDS_LIVELINESS_AUTOMATIC, DDS_INFINITY);
  dds_qset_data_representation(q, 1, &repr);
  return q;
}

/// A raw C-API participant that looks like a ROS context, plus one endpoint.
struct RawRos {
  dds_entity_t pp = 0;
  dds_entity_t topic = 0;
  dds_entity_t endpoint = 0;
  std::optional<dds_topic_descriptor_t> desc;  // kept alive with the topic
  ~RawRos() {
    if (pp > 0) dds_delete(pp);
  }
};

void openRaw(RawRos& raw, const dds_topic_descriptor_t& gen, const char* type, const char* topic, dds_qos_t* qos,
             bool writer) {
  auto id = dds::testing::testDomainId();
  ASSERT_TRUE(id.ok());
  dds_qos_t* pq = dds_create_qos();
  dds_qset_userdata(pq, "enclave=/;", 10);
  raw.pp = dds_create_participant(*id, pq, nullptr);
  dds_delete_qos(pq);
  ASSERT_GT(raw.pp, 0) << dds_strretcode(raw.pp);
  raw.desc.emplace(rosDescriptor(gen, type));
  raw.topic = dds_create_topic(raw.pp, &*raw.desc, topic, nullptr, nullptr);
  ASSERT_GT(raw.topic, 0) << dds_strretcode(raw.topic);
  raw.endpoint = writer ? dds_create_writer(raw.pp, raw.topic, qos, nullptr)
                        : dds_create_reader(raw.pp, raw.topic, qos, nullptr);
  dds_delete_qos(qos);
  ASSERT_GT(raw.endpoint, 0) << dds_strretcode(raw.endpoint);
}

/// Blocks on a waitset until pred() holds after a status change of `e`.
template <class Pred>
bool waitStatus(dds_entity_t e, uint32_t mask, Pred pred, std::chrono::seconds timeout) {
  EXPECT_EQ(dds_set_status_mask(e, mask), DDS_RETCODE_OK);
  const dds_entity_t ws = dds_create_waitset(dds_get_participant(e));
  EXPECT_EQ(dds_waitset_attach(ws, e, 0), DDS_RETCODE_OK);
  const dds_time_t deadline = dds_time() + std::chrono::nanoseconds(timeout).count();
  bool ok = pred();
  while (!ok && dds_time() < deadline) {
    dds_attach_t xs[1];
    dds_waitset_wait_until(ws, xs, 1, deadline);
    ok = pred();
  }
  dds_delete(ws);
  return ok;
}

uint32_t readerMatched(dds_entity_t rd) {
  dds_subscription_matched_status_t s;
  EXPECT_EQ(dds_get_subscription_matched_status(rd, &s), DDS_RETCODE_OK);
  return s.current_count;
}

/// Waits for one sample and returns its serialised form, header included.
std::vector<uint8_t> takeCdr(dds_entity_t rd, std::chrono::nanoseconds timeout = kDataTimeout) {
  const dds_entity_t cond = dds_create_readcondition(rd, DDS_ANY_STATE);
  const dds_entity_t ws = dds_create_waitset(dds_get_participant(rd));
  dds_waitset_attach(ws, cond, 0);
  dds_attach_t xs[1];
  const dds_return_t n = dds_waitset_wait(ws, xs, 1, timeout.count());
  dds_delete(ws);
  dds_delete(cond);
  if (n <= 0) return {};
  struct ddsi_serdata* sd = nullptr;
  dds_sample_info_t info;
  if (dds_takecdr(rd, &sd, 1, &info, DDS_ANY_STATE) != 1) return {};
  std::vector<uint8_t> bytes(ddsi_serdata_size(sd));
  ddsi_serdata_to_ser(sd, 0, bytes.size(), bytes.data());
  ddsi_serdata_unref(sd);
  return bytes;
}

/// Hand-written XCDR1 little-endian decoder (what ROS's CDR deserializer does).
class Cdr {
 public:
  explicit Cdr(const std::vector<uint8_t>& b) : b_(b) {}
  std::size_t offset() const { return pos_ - 4; }  ///< payload offset (after the header)
  template <class T>
  T get() {
    align(sizeof(T));
    T v{};
    if (need(sizeof(T))) std::memcpy(&v, &b_[pos_], sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string str() {
    const auto n = get<uint32_t>();  // length including the NUL
    if (n == 0 || !need(n)) return "<bad string>";
    std::string s(reinterpret_cast<const char*>(&b_[pos_]), n - 1);
    EXPECT_EQ(b_[pos_ + n - 1], 0) << "string not NUL-terminated";
    pos_ += n;
    return s;
  }
  void align(std::size_t a) { pos_ = 4 + (offset() + a - 1) / a * a; }
  bool atEnd() const { return pos_ >= b_.size() || b_.size() - pos_ < 4; }

 private:
  bool need(std::size_t n) {
    const bool ok = pos_ + n <= b_.size();
    EXPECT_TRUE(ok) << "CDR truncated at " << pos_;
    return ok;
  }
  const std::vector<uint8_t>& b_;
  std::size_t pos_ = 4;
};

/// Encapsulation CDR_LE = 00 01. The two option bytes are 00 00 except that
/// Cyclone 0.10 stores the count of trailing padding bytes (payload rounded up
/// to 4) in their low 2 bits (XTypes 1.3 7.6.3.1.2); rmw_cyclonedds's
/// deserializer ignores the options [src serdes.cpp], and its own writer
/// sends 00 00. So: 00 01 00 00 for payloads that are a multiple of 4.
void expectXcdr1Header(const std::vector<uint8_t>& b, uint8_t padding = 0) {
  ASSERT_GE(b.size(), 4u);
  EXPECT_EQ(b[0], 0x00);
  EXPECT_EQ(b[1], 0x01) << "not CDR_LE (XCDR1)";
  EXPECT_EQ(b[2], 0x00);
  EXPECT_EQ(b[3], padding);
}

dds::Participant server() {
  auto o = dds::testing::testParticipantOptions();
  EXPECT_TRUE(o.ok());
  auto p = dds::Participant::create(*o);
  EXPECT_TRUE(p.ok()) << p.error().message;
  return std::move(p).value();
}

TEST(WireCompat, PathFromServerDecodesAsRosWould) {
  const dds::Participant srv = server();
  auto w = dds::Writer<msg::idl::Path>::create(srv, "/robot1/plan", dds::qos::plan());
  ASSERT_TRUE(w.ok()) << w.error().message;
  RawRos ros;
  ASSERT_NO_FATAL_FAILURE(openRaw(ros, nav_msgs_msg_dds__Path__desc, "nav_msgs::msg::dds_::Path_", "rt/robot1/plan",
          rosReaderQos(true, false, 1), false));
  ASSERT_TRUE(waitStatus(ros.endpoint, DDS_SUBSCRIPTION_MATCHED_STATUS, [&] { return readerMatched(ros.endpoint) == 1; },
                         kMatchTimeout))
      << "ROS-style reader never matched (type name or QoS differ)";
  ASSERT_TRUE(w->waitForReaders(1, kMatchTimeout).ok());

  const std::vector<core::Vec2> pts = {{1.5, -2.0}, {3.0, -2.0}, {3.0, 4.25}};
  auto s = msg::toPathMsg(pts, msg::Header{msg::RosTime{1'700'000'001, 999}, "map"});
  ASSERT_TRUE(s.ok());
  ASSERT_TRUE(w->write(*s).ok());
  const std::vector<uint8_t> b = takeCdr(ros.endpoint);
  ASSERT_FALSE(b.empty()) << "no sample";
  expectXcdr1Header(b);
  Cdr c(b);
  EXPECT_EQ(c.get<int32_t>(), 1'700'000'001);
  EXPECT_EQ(c.get<uint32_t>(), 999u);
  EXPECT_EQ(c.str(), "map");
  ASSERT_EQ(c.get<uint32_t>(), 3u);  // poses
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(c.get<int32_t>(), 1'700'000'001);
    EXPECT_EQ(c.get<uint32_t>(), 999u);
    EXPECT_EQ(c.str(), "map");
    c.align(8);
    if (i == 0) {
      EXPECT_EQ(c.offset(), 40u) << "position.x of pose 0 not at the XCDR1 offset";
    }
    EXPECT_EQ(c.get<double>(), pts[i].x());
    EXPECT_EQ(c.get<double>(), pts[i].y());
    EXPECT_EQ(c.get<double>(), 0.0);
    const double qx = c.get<double>(), qy = c.get<double>(), qz = c.get<double>(), qw = c.get<double>();
    EXPECT_EQ(qx, 0.0);
    EXPECT_EQ(qy, 0.0);
    EXPECT_NEAR(qz * qz + qw * qw, 1.0, 1e-12);
  }
  EXPECT_TRUE(c.atEnd());
}

TEST(WireCompat, PoseStampedDoubleLandsAtXcdr1Offset) {
  const dds::Participant srv = server();
  auto w = dds::Writer<msg::idl::PoseStamped>::create(srv, "/robot1/pose", dds::qos::defaults());
  ASSERT_TRUE(w.ok());
  RawRos ros;
  ASSERT_NO_FATAL_FAILURE(openRaw(ros, geometry_msgs_msg_dds__PoseStamped__desc, "geometry_msgs::msg::dds_::PoseStamped_", "rt/robot1/pose",
          rosReaderQos(true, false, 10), false));
  ASSERT_TRUE(waitStatus(ros.endpoint, DDS_SUBSCRIPTION_MATCHED_STATUS, [&] { return readerMatched(ros.endpoint) == 1; },
                         kMatchTimeout));
  ASSERT_TRUE(w->waitForReaders(1, kMatchTimeout).ok());
  auto s = msg::toPoseStampedMsg(core::Pose2{-7.25, 3.5, 0.0}, msg::Header{msg::RosTime{5, 6}, "base"});
  ASSERT_TRUE(s.ok());
  ASSERT_TRUE(w->write(*s).ok());
  const std::vector<uint8_t> b = takeCdr(ros.endpoint);
  ASSERT_EQ(b.size(), 4u + 24u + 7u * 8u);
  expectXcdr1Header(b);
  double x = 0.0;
  std::memcpy(&x, &b[4 + 24], 8);  // "base\0" ends at 17; XCDR1 aligns the double to 24 (XCDR2: 20)
  EXPECT_EQ(x, -7.25);
  double w_ = 0.0;
  std::memcpy(&w_, &b[4 + 24 + 6 * 8], 8);
  EXPECT_EQ(w_, 1.0);
}

TEST(WireCompat, PecmanHeartbeatLayout) {
  const dds::Participant srv = server();
  auto w = dds::Writer<msg::idl::Heartbeat>::create(srv, "/central/heartbeat", dds::qos::heartbeat());
  ASSERT_TRUE(w.ok());
  RawRos ros;
  ASSERT_NO_FATAL_FAILURE(openRaw(ros, pecman_msgs_msg_dds__Heartbeat__desc, "pecman_msgs::msg::dds_::Heartbeat_", "rt/central/heartbeat",
          rosReaderQos(false, false, 1), false));
  ASSERT_TRUE(waitStatus(ros.endpoint, DDS_SUBSCRIPTION_MATCHED_STATUS, [&] { return readerMatched(ros.endpoint) == 1; },
                         kMatchTimeout));
  ASSERT_TRUE(w->waitForReaders(1, kMatchTimeout).ok());
  auto s = msg::toHeartbeatMsg(msg::Heartbeat{"central", 0x1122334455667788ull, msg::HeartbeatState::kDegraded},
                               msg::Header{msg::RosTime{9, 10}, "map"});
  ASSERT_TRUE(s.ok());
  std::vector<uint8_t> b;
  for (int attempt = 0; attempt < 40 && b.empty(); ++attempt) {  // best effort: re-send if lost (see roundTrip)
    ASSERT_TRUE(w->write(*s).ok());
    b = takeCdr(ros.endpoint, kBestEffortRetry);
  }
  ASSERT_FALSE(b.empty());
  expectXcdr1Header(b, 3);  // 41-byte payload + 3 padding bytes
  ASSERT_EQ(b.size(), 4u + 44u);
  Cdr c(b);
  EXPECT_EQ(c.get<int32_t>(), 9);
  EXPECT_EQ(c.get<uint32_t>(), 10u);
  EXPECT_EQ(c.str(), "map");
  EXPECT_EQ(c.str(), "central");
  c.align(8);
  EXPECT_EQ(c.offset(), 32u);
  EXPECT_EQ(c.get<uint64_t>(), 0x1122334455667788ull);
  EXPECT_EQ(c.get<uint8_t>(), 1u);
}

TEST(WireCompat, Xcdr2WriterDoesNotMatchRosReader) {
  const dds::Participant srv = server();
  RawRos ros;
  ASSERT_NO_FATAL_FAILURE(openRaw(ros, geometry_msgs_msg_dds__PoseStamped__desc, "geometry_msgs::msg::dds_::PoseStamped_", "rt/robot2/pose",
          rosReaderQos(true, false, 10), false));
  // An XCDR2 writer of the same type on the same topic.
  const dds_entity_t topic = dds_create_topic(srv.handle(), &geometry_msgs_msg_dds__PoseStamped__desc, "rt/robot2/pose",
                                              nullptr, nullptr);
  ASSERT_GT(topic, 0);
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  const dds_data_representation_id_t x2 = DDS_DATA_REPRESENTATION_XCDR2;
  dds_qset_data_representation(q, 1, &x2);
  const dds_entity_t wr2 = dds_create_writer(srv.handle(), topic, q, nullptr);
  dds_delete_qos(q);
  ASSERT_GT(wr2, 0) << dds_strretcode(wr2);
  dds_requested_incompatible_qos_status_t inc{};
  ASSERT_TRUE(waitStatus(ros.endpoint, DDS_REQUESTED_INCOMPATIBLE_QOS_STATUS | DDS_SUBSCRIPTION_MATCHED_STATUS,
                         [&] {
                           dds_requested_incompatible_qos_status_t now;
                           dds_get_requested_incompatible_qos_status(ros.endpoint, &now);
                           inc.total_count += now.total_count_change;
                           if (now.total_count_change > 0) inc.last_policy_id = now.last_policy_id;
                           return inc.total_count > 0;
                         },
                         kMatchTimeout))
      << "no incompatible-QoS event for the XCDR2 writer";
  EXPECT_EQ(inc.last_policy_id, static_cast<uint32_t>(DDS_DATA_REPRESENTATION_QOS_POLICY_ID));
  EXPECT_EQ(readerMatched(ros.endpoint), 0u);
  dds_publication_matched_status_t pm;
  ASSERT_EQ(dds_get_publication_matched_status(wr2, &pm), DDS_RETCODE_OK);
  EXPECT_EQ(pm.current_count, 0u);

  // Control: our (XCDR1) writer on the same topic does match.
  auto ours = dds::Writer<msg::idl::PoseStamped>::create(srv, "/robot2/pose", dds::qos::defaults());
  ASSERT_TRUE(ours.ok());
  EXPECT_TRUE(waitStatus(ros.endpoint, DDS_SUBSCRIPTION_MATCHED_STATUS, [&] { return readerMatched(ros.endpoint) == 1; },
                         kMatchTimeout));
}

TEST(WireCompat, Xcdr2WouldBeCaughtByTheOffsetCheck) {
  // Control for the checks above: an XCDR2 pair really gives 00 07 and the
  // double at payload offset 20, so XCDR1 checks can fail.
  const dds::Participant srv = server();
  const dds_entity_t topic = dds_create_topic(srv.handle(), &geometry_msgs_msg_dds__PoseStamped__desc, "rt/x2/pose",
                                              nullptr, nullptr);
  ASSERT_GT(topic, 0);
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  const dds_data_representation_id_t x2 = DDS_DATA_REPRESENTATION_XCDR2;
  dds_qset_data_representation(q, 1, &x2);
  const dds_entity_t wr2 = dds_create_writer(srv.handle(), topic, q, nullptr);
  dds_delete_qos(q);
  ASSERT_GT(wr2, 0);
  RawRos ros;
  ASSERT_NO_FATAL_FAILURE(openRaw(ros, geometry_msgs_msg_dds__PoseStamped__desc, "geometry_msgs::msg::dds_::PoseStamped_", "rt/x2/pose",
          rosReaderQos(true, false, 10, DDS_DATA_REPRESENTATION_XCDR2), false));
  ASSERT_TRUE(waitStatus(ros.endpoint, DDS_SUBSCRIPTION_MATCHED_STATUS, [&] { return readerMatched(ros.endpoint) == 1; },
                         kMatchTimeout));
  ASSERT_TRUE(waitStatus(wr2, DDS_PUBLICATION_MATCHED_STATUS,
                         [&] {
                           dds_publication_matched_status_t pm;
                           dds_get_publication_matched_status(wr2, &pm);
                           return pm.current_count == 1;
                         },
                         kMatchTimeout));
  auto s = msg::toPoseStampedMsg(core::Pose2{-7.25, 3.5, 0.0}, msg::Header{msg::RosTime{5, 6}, "base"});
  ASSERT_EQ(dds_write(wr2, &s->get()), DDS_RETCODE_OK);
  const std::vector<uint8_t> b = takeCdr(ros.endpoint);
  ASSERT_GE(b.size(), 4u + 20u + 8u);
  EXPECT_EQ(b[1], 0x07) << "expected CDR2_LE";
  double x = 0.0;
  std::memcpy(&x, &b[4 + 20], 8);
  EXPECT_EQ(x, -7.25);
}

TEST(WireCompat, RosStyleWriterReachesOurReader) {
  // What `ros2 topic pub /robot1/estop std_msgs/msg/Bool "{data: true}"`
  // looks like on the wire (default QoS: reliable, volatile, keep last 10).
  const dds::Participant onboard = server();
  auto r = dds::Reader<msg::idl::Bool>::create(onboard, "/robot1/estop", dds::qos::defaults());
  ASSERT_TRUE(r.ok());
  dds_qos_t* q = rosReaderQos(true, false, 10);  // rmw uses the same builder for writers
  dds_qset_writer_data_lifecycle(q, false);
  RawRos ros;
  ASSERT_NO_FATAL_FAILURE(openRaw(ros, std_msgs_msg_dds__Bool__desc, "std_msgs::msg::dds_::Bool_", "rt/robot1/estop", q, true));
  ASSERT_TRUE(r->waitForWriters(1, kMatchTimeout).ok());
  ASSERT_TRUE(waitStatus(ros.endpoint, DDS_PUBLICATION_MATCHED_STATUS,
                         [&] {
                           dds_publication_matched_status_t pm;
                           dds_get_publication_matched_status(ros.endpoint, &pm);
                           return pm.current_count == 1;
                         },
                         kMatchTimeout));
  const msg::idl::Bool b{true};
  ASSERT_EQ(dds_write(ros.endpoint, &b), DDS_RETCODE_OK);
  auto has = r->waitForData(kDataTimeout);
  ASSERT_TRUE(has.ok() && *has);
  auto got = r->takeOne();
  ASSERT_TRUE(got.ok() && got->has_value());
  EXPECT_TRUE(msg::fromDds(***got));
}

}  // namespace
}  // namespace pecman::msgtest
