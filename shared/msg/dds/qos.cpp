#include "shared/msg/dds/qos.hpp"

#include <string>

namespace pecman::dds {

namespace qos {
namespace {
QosProfile make(Reliability r, Durability d, std::int32_t depth) {
  QosProfile p;
  p.reliability = r;
  p.durability = d;
  p.depth = depth;
  return p;
}
constexpr auto kR = Reliability::kReliable;
constexpr auto kBE = Reliability::kBestEffort;
constexpr auto kV = Durability::kVolatile;
constexpr auto kTL = Durability::kTransientLocal;
}  // namespace

QosProfile sensorData() { return make(kBE, kV, 5); }
QosProfile defaults() { return make(kR, kV, 10); }
QosProfile map() {
  QosProfile p = make(kR, kTL, 1);
  p.max_blocking_time = std::chrono::seconds(2);  // one large sample may fill the writer history
  return p;
}
QosProfile plan() { return make(kR, kV, 1); }
QosProfile markers() { return make(kR, kV, 10); }
QosProfile markersLatched() { return make(kR, kTL, 1); }
QosProfile tf() { return make(kR, kV, 100); }
QosProfile tfStatic() { return make(kR, kTL, 1); }
QosProfile tfStaticListener() { return make(kR, kTL, 100); }
QosProfile heartbeat() { return make(kBE, kV, 1); }
QosProfile estop() { return make(kR, kTL, 1); }
QosProfile coordCommand() { return make(kR, kV, 1); }
QosProfile obstacles() { return make(kR, kV, 5); }
QosProfile mapDelta() { return make(kR, kTL, 256); }
QosProfile discoveryInfo() { return make(kR, kTL, 1); }
}  // namespace qos

Result<QosPtr> makeQos(const QosProfile& p, EndpointKind kind) {
  if (p.depth < 0) return core::makeError("QoS: depth " + std::to_string(p.depth) + " (must be >= 0, 0 = KEEP_ALL)");
  if (p.max_blocking_time.count() < 0) return core::makeError("QoS: max_blocking_time is negative");
  QosPtr q(dds_create_qos());
  if (!q) return core::makeError("QoS: dds_create_qos failed");
  const bool reliable = p.reliability == Reliability::kReliable;
  dds_qset_reliability(q.get(), reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
                       reliable ? static_cast<dds_duration_t>(p.max_blocking_time.count()) : 0);
  const bool tl = p.durability == Durability::kTransientLocal;
  dds_qset_durability(q.get(), tl ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  const dds_history_kind_t hist = p.depth == 0 ? DDS_HISTORY_KEEP_ALL : DDS_HISTORY_KEEP_LAST;
  const std::int32_t depth = p.depth == 0 ? 1 : p.depth;
  dds_qset_history(q.get(), hist, depth);
  dds_qset_liveliness(q.get(), DDS_LIVELINESS_AUTOMATIC, DDS_INFINITY);
  const dds_data_representation_id_t xcdr1[1] = {DDS_DATA_REPRESENTATION_XCDR1};
  dds_qset_data_representation(q.get(), 1, xcdr1);
  if (kind == EndpointKind::kWriter) {
    dds_qset_writer_data_lifecycle(q.get(), false);
    if (tl) {
      dds_qset_durability_service(q.get(), 0, hist, depth, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED,
                                  DDS_LENGTH_UNLIMITED);
    }
  } else if (p.ignore_local_participant) {
    dds_qset_ignorelocal(q.get(), DDS_IGNORELOCAL_PARTICIPANT);
  }
  return q;
}

}  // namespace pecman::dds
