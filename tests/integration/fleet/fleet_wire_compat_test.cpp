// What the running pecman-central sends, seen the way a ROS 2 Humble node
// with rmw_cyclonedds sees it: a raw Cyclone C-API participant subscribes
// with the literal ROS topic and type names, a descriptor without XTypes
// type information (rmw sends none, so Cyclone matches on the type-name
// string), rmw's reader QoS, takes the serialised sample (dds_takecdr) and
// decodes XCDR1 by hand. Covers /robot1/plan (nav_msgs/Path, in the robot's
// SLAM frame) and /fleet/markers (visualization_msgs/MarkerArray, Humble
// Marker layout). Same approach as tests/integration/msg/wire_compat_test.cpp.
#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "shared/core/walls_io.hpp"
#include "shared/msg/dds/testing/test_domain.hpp"
#include "shared/msg/types.hpp"
#include "tests/integration/fleet/central_process.hpp"
#include "tests/integration/fleet/fake_world.hpp"

namespace pecman::fleet_testing {
namespace {

using namespace std::chrono_literals;

/// A raw "ROS" reader: literal names, no type information, rmw's QoS.
struct RosReader {
  dds_entity_t pp = 0, topic = 0, reader = 0;
  std::optional<dds_topic_descriptor_t> desc;  // kept alive with the topic
  RosReader(std::uint32_t domain, const dds_topic_descriptor_t& gen, const char* type, const char* name, int depth) {
    dds_qos_t* pq = dds_create_qos();
    dds_qset_userdata(pq, "enclave=/;", 10);
    pp = dds_create_participant(domain, pq, nullptr);
    dds_delete_qos(pq);
    desc.emplace(dds_topic_descriptor_t{gen.m_size, gen.m_align, gen.m_flagset & ~DDS_TOPIC_XTYPES_METADATA, 0u, type,
                                  nullptr, gen.m_nops, gen.m_ops, "", {nullptr, 0}, {nullptr, 0}, 0});
    topic = dds_create_topic(pp, &*desc, name, nullptr, nullptr);
    dds_qos_t* q = dds_create_qos();
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_INFINITY);
    dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, depth);
    dds_qset_liveliness(q, DDS_LIVELINESS_AUTOMATIC, DDS_INFINITY);
    dds_data_representation_id_t repr = DDS_DATA_REPRESENTATION_XCDR1;
    dds_qset_data_representation(q, 1, &repr);
    reader = dds_create_reader(pp, topic, q, nullptr);
    dds_delete_qos(q);
  }
  ~RosReader() {
    if (pp > 0) dds_delete(pp);
  }
  /// Next serialised sample (header included) within `timeout`, empty if none.
  std::vector<std::uint8_t> take(std::chrono::nanoseconds timeout) const {
    const dds_entity_t cond = dds_create_readcondition(reader, DDS_ANY_STATE);
    const dds_entity_t ws = dds_create_waitset(pp);
    dds_waitset_attach(ws, cond, 0);
    dds_attach_t xs[1];
    const dds_return_t n = dds_waitset_wait(ws, xs, 1, timeout.count());
    dds_delete(ws);
    dds_delete(cond);
    if (n <= 0) return {};
    ddsi_serdata* sd = nullptr;
    dds_sample_info_t info;
    if (dds_takecdr(reader, &sd, 1, &info, DDS_ANY_STATE) != 1) return {};
    std::vector<std::uint8_t> bytes(ddsi_serdata_size(sd));
    ddsi_serdata_to_ser(sd, 0, bytes.size(), bytes.data());
    ddsi_serdata_unref(sd);
    return bytes;
  }
};

/// XCDR1 little-endian reader: primitives aligned to their size (max 8)
/// counted from the byte after the 4-byte encapsulation header.
class Cdr {
 public:
  explicit Cdr(const std::vector<std::uint8_t>& b) : b_(b) {}
  template <class T>
  T get() {
    pos_ = 4 + (pos_ - 4 + sizeof(T) - 1) / sizeof(T) * sizeof(T);
    T v{};
    if (pos_ + sizeof(T) <= b_.size()) std::memcpy(&v, &b_[pos_], sizeof(T));
    ok_ = ok_ && pos_ + sizeof(T) <= b_.size();
    pos_ += sizeof(T);
    return v;
  }
  std::string str() {
    const auto n = get<std::uint32_t>();
    if (n == 0 || pos_ + n > b_.size() || b_[pos_ + n - 1] != 0) {
      ok_ = false;
      return "<bad string>";
    }
    std::string s(reinterpret_cast<const char*>(&b_[pos_]), n - 1);
    pos_ += n;
    return s;
  }
  void skipBytes(std::size_t n) { pos_ += n; }
  bool ok() const { return ok_; }
  bool atEnd() const { return b_.size() - pos_ < 4; }

 private:
  const std::vector<std::uint8_t>& b_;
  std::size_t pos_ = 4;
  bool ok_ = true;
};

struct Header {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
  std::string frame;
};
Header header(Cdr& c) {
  Header h;
  h.sec = c.get<std::int32_t>();
  h.nanosec = c.get<std::uint32_t>();
  h.frame = c.str();
  return h;
}

struct Marker {
  Header h;
  std::string ns;
  std::int32_t id = 0, type = 0, action = 0;
  std::vector<core::Vec2> points;
};

/// The Humble visualization_msgs/Marker layout, field by field.
Marker marker(Cdr& c) {
  Marker m;
  m.h = header(c);
  m.ns = c.str();
  m.id = c.get<std::int32_t>();
  m.type = c.get<std::int32_t>();
  m.action = c.get<std::int32_t>();
  for (int i = 0; i < 7 + 3; ++i) (void)c.get<double>();  // pose, scale
  for (int i = 0; i < 4; ++i) (void)c.get<float>();       // color
  (void)c.get<std::int32_t>();                             // lifetime
  (void)c.get<std::uint32_t>();
  (void)c.get<std::uint8_t>();  // frame_locked
  const auto np = c.get<std::uint32_t>();
  for (std::uint32_t i = 0; i < np && c.ok(); ++i) {
    const double x = c.get<double>(), y = c.get<double>();
    (void)c.get<double>();
    m.points.emplace_back(x, y);
  }
  const auto nc = c.get<std::uint32_t>();
  for (std::uint32_t i = 0; i < 4 * nc && c.ok(); ++i) (void)c.get<float>();
  (void)c.str();                          // texture_resource
  (void)header(c);                        // texture.header
  (void)c.str();                          // texture.format
  c.skipBytes(c.get<std::uint32_t>());    // texture.data
  const auto nuv = c.get<std::uint32_t>();
  for (std::uint32_t i = 0; i < 2 * nuv && c.ok(); ++i) (void)c.get<float>();
  (void)c.str();                          // text
  (void)c.str();                          // mesh_resource
  (void)c.str();                          // mesh_file.filename
  c.skipBytes(c.get<std::uint32_t>());    // mesh_file.data
  (void)c.get<std::uint8_t>();            // mesh_use_embedded_materials
  return m;
}

class FleetWireCompat : public ::testing::Test {
 protected:
  void SetUp() override {
    auto truth = core::loadWallsFile(std::string(PECMAN_SOURCE_DIR) + "/tests/integration/fleet/data/fake_world.walls");
    ASSERT_TRUE(truth.ok());
    auto domain = dds::testing::testDomainId();
    ASSERT_TRUE(domain.ok());
    domain_ = *domain;
    auto opts = dds::testing::testParticipantOptions();
    ASSERT_TRUE(opts.ok());
    auto pp = dds::Participant::create(*opts);
    ASSERT_TRUE(pp.ok());
    pp_.emplace(std::move(*pp));
    FakeWorldOptions wo;
    wo.speed = 0.0;  // stands still: the plan stays from the start pose to the goal
    auto w = FakeWorld::create(*pp_, *truth, {{"robot1", kT, kStart}}, wo);
    ASSERT_TRUE(w.ok());
    world_ = std::move(*w);
    std::ostringstream y;
    y.precision(17);
    y << "dds: {domain_id: " << domain_ << "}\nplanning: {bounds: [0, 0, 20, 20], planner: {iterations: 2000}}\n"
      << "rates: {markers_hz: 5}\nrobots:\n  - {name: robot1, transform: {x: " << kT.x << ", y: " << kT.y
      << ", yaw: " << kT.yaw << "}, goal: [" << kGoal.x() << ", " << kGoal.y() << "]}\n";
    yaml_ = y.str();
  }
  static constexpr core::Pose2 kT{2.0, 1.0, 0.5};
  inline static const core::Vec2 kStart{3.0, 3.0};
  inline static const core::Vec2 kGoal{7.0, 16.0};
  std::uint32_t domain_ = 0;
  std::optional<dds::Participant> pp_;
  std::unique_ptr<FakeWorld> world_;
  std::string yaml_;
};

TEST_F(FleetWireCompat, PlanDecodesAsRosWouldInTheRobotFrame) {
  RosReader ros(domain_, nav_msgs_msg_dds__Path__desc, "nav_msgs::msg::dds_::Path_", "rt/robot1/plan", 1);
  ASSERT_GT(ros.reader, 0) << dds_strretcode(ros.reader);
  CentralProcess central(yaml_, "warn");
  world_->start();
  std::vector<std::uint8_t> b;
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (std::chrono::steady_clock::now() < deadline) {  // the first plans may be older than our reader
    b = ros.take(2s);
    if (b.size() > 100) break;
  }
  ASSERT_GT(b.size(), 100u) << "no non-empty plan from pecman-central";
  EXPECT_EQ(b[0], 0x00);
  EXPECT_EQ(b[1], 0x01) << "not CDR_LE (XCDR1)";
  Cdr c(b);
  const Header h = header(c);
  EXPECT_EQ(h.frame, "robot1/map");
  EXPECT_GT(h.sec, 1'600'000'000) << "stamp is not CLOCK_REALTIME";
  EXPECT_LT(h.nanosec, 1'000'000'000u);
  const auto n = c.get<std::uint32_t>();
  ASSERT_GE(n, 2u);
  std::vector<core::Vec2> pts;
  for (std::uint32_t i = 0; i < n; ++i) {
    const Header ph = header(c);
    EXPECT_EQ(ph.frame, "robot1/map");
    const double x = c.get<double>(), y = c.get<double>(), z = c.get<double>();
    const double qx = c.get<double>(), qy = c.get<double>(), qz = c.get<double>(), qw = c.get<double>();
    EXPECT_EQ(z, 0.0);
    EXPECT_EQ(qx, 0.0);
    EXPECT_EQ(qy, 0.0);
    EXPECT_NEAR(qz * qz + qw * qw, 1.0, 1e-9);
    pts.emplace_back(x, y);
  }
  ASSERT_TRUE(c.ok());
  EXPECT_TRUE(c.atEnd());
  // First point: the robot, last: the goal, both in "robot1/map" = T^-1 * map.
  const core::Pose2 inv = kT.inverse();
  EXPECT_LT(core::dist(pts.front(), inv.apply(kStart)), 1e-6);
  EXPECT_LT(core::dist(pts.back(), inv.apply(kGoal)), 1e-6);
}

TEST_F(FleetWireCompat, MarkersDecodeAsRosWould) {
  RosReader ros(domain_, visualization_msgs_msg_dds__MarkerArray__desc, "visualization_msgs::msg::dds_::MarkerArray_",
                "rt/fleet/markers", 5);  // RViz's default QoS(5)
  ASSERT_GT(ros.reader, 0) << dds_strretcode(ros.reader);
  CentralProcess central(yaml_, "warn");
  world_->start();
  std::map<std::string, Marker> seen;
  const auto deadline = std::chrono::steady_clock::now() + 40s;
  auto complete = [&] {
    return seen.count("walls") && !seen["walls"].points.empty() && seen.count("robot1/path") &&
           seen.count("robot1/tree") && seen.count("king");
  };
  while (!complete() && std::chrono::steady_clock::now() < deadline) {
    const std::vector<std::uint8_t> b = ros.take(2s);
    if (b.empty()) continue;
    ASSERT_EQ(b[1], 0x01) << "not CDR_LE (XCDR1)";
    Cdr c(b);
    const auto n = c.get<std::uint32_t>();
    for (std::uint32_t i = 0; i < n; ++i) {
      Marker m = marker(c);
      ASSERT_TRUE(c.ok()) << "MarkerArray truncated in marker " << i << " (layout differs from Humble)";
      seen[m.ns] = std::move(m);
    }
    EXPECT_TRUE(c.atEnd()) << "bytes left after the last marker: layout differs";
  }
  ASSERT_TRUE(complete()) << "walls/path/tree/king markers not all seen";
  const Marker& walls = seen["walls"];
  EXPECT_EQ(walls.h.frame, "map");
  EXPECT_EQ(walls.type, 5);  // LINE_LIST
  EXPECT_EQ(walls.action, 0);
  EXPECT_EQ(walls.points.size() % 2, 0u);
  const Marker& path = seen["robot1/path"];
  EXPECT_EQ(path.type, 4);  // LINE_STRIP
  ASSERT_GE(path.points.size(), 2u);
  EXPECT_LT(core::dist(path.points.front(), kStart), 1e-6);  // markers are in the planning frame
  EXPECT_LT(core::dist(path.points.back(), kGoal), 1e-6);
  EXPECT_EQ(seen["robot1/tree"].type, 5);
  EXPECT_EQ(seen["king"].type, 7);  // SPHERE_LIST
}

}  // namespace
}  // namespace pecman::fleet_testing
