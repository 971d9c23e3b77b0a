#include "shared/msg/dds/endpoint.hpp"

#include <string>

#include "shared/msg/dds/error.hpp"

namespace pecman::dds {

namespace {

std::string describe(const char* call, const std::string& topic, const std::string& type) {
  return std::string(call) + "(" + topic + ", " + type + ")";
}

/// Status mask we wait on: matches and incompatible-QoS events.
std::uint32_t statusMask(EndpointKind kind) {
  return kind == EndpointKind::kWriter ? (DDS_PUBLICATION_MATCHED_STATUS | DDS_OFFERED_INCOMPATIBLE_QOS_STATUS)
                                       : (DDS_SUBSCRIPTION_MATCHED_STATUS | DDS_REQUESTED_INCOMPATIBLE_QOS_STATUS);
}

dds_duration_t toDuration(std::chrono::nanoseconds d) {
  if (d.count() <= 0) return 0;
  if (d >= std::chrono::hours(24 * 365)) return DDS_INFINITY;
  return static_cast<dds_duration_t>(d.count());
}

/// Deletes a Cyclone entity (waitset, condition) on scope exit.
struct ScopedEntity {
  dds_entity_t h = 0;
  ~ScopedEntity() {
    if (h > 0) dds_delete(h);
  }
};

}  // namespace

const char* qosPolicyName(std::uint32_t id) {
  switch (id) {
    case DDS_USERDATA_QOS_POLICY_ID: return "USER_DATA";
    case DDS_DURABILITY_QOS_POLICY_ID: return "DURABILITY";
    case DDS_PRESENTATION_QOS_POLICY_ID: return "PRESENTATION";
    case DDS_DEADLINE_QOS_POLICY_ID: return "DEADLINE";
    case DDS_LATENCYBUDGET_QOS_POLICY_ID: return "LATENCY_BUDGET";
    case DDS_OWNERSHIP_QOS_POLICY_ID: return "OWNERSHIP";
    case DDS_LIVELINESS_QOS_POLICY_ID: return "LIVELINESS";
    case DDS_PARTITION_QOS_POLICY_ID: return "PARTITION";
    case DDS_RELIABILITY_QOS_POLICY_ID: return "RELIABILITY";
    case DDS_DESTINATIONORDER_QOS_POLICY_ID: return "DESTINATION_ORDER";
    case DDS_HISTORY_QOS_POLICY_ID: return "HISTORY";
    case DDS_DURABILITYSERVICE_QOS_POLICY_ID: return "DURABILITY_SERVICE";
    case DDS_DATA_REPRESENTATION_QOS_POLICY_ID: return "DATA_REPRESENTATION";
    case DDS_TYPE_CONSISTENCY_ENFORCEMENT_QOS_POLICY_ID: return "TYPE_CONSISTENCY_ENFORCEMENT";
    default: return "UNKNOWN";
  }
}

Result<Endpoint> Endpoint::create(EndpointKind kind, const Participant& pp, std::string dds_topic,
                                  const dds_topic_descriptor_t& desc, const QosProfile& profile) {
  Endpoint ep;
  ep.kind_ = kind;
  ep.topic_name_ = std::move(dds_topic);
  ep.type_name_ = desc.m_typename;
  auto qos = makeQos(profile, kind);
  if (!qos) return core::makeError(ep.topic_name_ + ": " + qos.error().message);
  ep.topic_ = dds_create_topic(pp.handle(), &desc, ep.topic_name_.c_str(), nullptr, nullptr);
  if (ep.topic_ < 0) {
    const dds_return_t rc = ep.topic_;
    ep.topic_ = 0;
    return ddsError(describe("dds_create_topic", ep.topic_name_, ep.type_name_), rc);
  }
  const bool writer = kind == EndpointKind::kWriter;
  ep.entity_ = writer ? dds_create_writer(pp.handle(), ep.topic_, qos->get(), nullptr)
                      : dds_create_reader(pp.handle(), ep.topic_, qos->get(), nullptr);
  if (ep.entity_ < 0) {
    const dds_return_t rc = ep.entity_;
    ep.entity_ = 0;
    return ddsError(describe(writer ? "dds_create_writer" : "dds_create_reader", ep.topic_name_, ep.type_name_), rc);
  }
  const dds_return_t rc = dds_set_status_mask(ep.entity_, statusMask(kind));
  if (rc < 0) return ddsError(describe("dds_set_status_mask", ep.topic_name_, ep.type_name_), rc);
  return ep;
}

Endpoint::Endpoint(Endpoint&& o) noexcept
    : kind_(o.kind_), topic_(o.topic_), entity_(o.entity_), topic_name_(std::move(o.topic_name_)),
      type_name_(std::move(o.type_name_)) {
  o.topic_ = o.entity_ = 0;
}

Endpoint& Endpoint::operator=(Endpoint&& o) noexcept {
  if (this != &o) {
    release();
    kind_ = o.kind_;
    topic_ = o.topic_;
    entity_ = o.entity_;
    topic_name_ = std::move(o.topic_name_);
    type_name_ = std::move(o.type_name_);
    o.topic_ = o.entity_ = 0;
  }
  return *this;
}

Endpoint::~Endpoint() { release(); }

void Endpoint::release() noexcept {
  // Harmless if the participant (and with it these entities) is already gone.
  if (entity_ > 0) dds_delete(entity_);
  if (topic_ > 0) dds_delete(topic_);
  entity_ = topic_ = 0;
}

Result<EndpointStatus> Endpoint::status() const {
  EndpointStatus s;
  dds_return_t rc;
  if (kind_ == EndpointKind::kWriter) {
    dds_publication_matched_status_t m;
    dds_offered_incompatible_qos_status_t q;
    rc = dds_get_publication_matched_status(entity_, &m);
    if (rc >= 0) rc = dds_get_offered_incompatible_qos_status(entity_, &q);
    if (rc >= 0) s = EndpointStatus{m.current_count, q.total_count, q.last_policy_id};
  } else {
    dds_subscription_matched_status_t m;
    dds_requested_incompatible_qos_status_t q;
    rc = dds_get_subscription_matched_status(entity_, &m);
    if (rc >= 0) rc = dds_get_requested_incompatible_qos_status(entity_, &q);
    if (rc >= 0) s = EndpointStatus{m.current_count, q.total_count, q.last_policy_id};
  }
  if (rc < 0) return ddsError(describe("get matched status", topic_name_, type_name_), rc);
  return s;
}

Result<void> Endpoint::waitForMatched(std::uint32_t count, std::chrono::nanoseconds timeout) const {
  ScopedEntity w{dds_create_waitset(dds_get_participant(entity_))};
  if (w.h < 0) return ddsError(describe("dds_create_waitset", topic_name_, type_name_), w.h);
  if (const dds_return_t rc = dds_waitset_attach(w.h, entity_, 0); rc < 0) {
    return ddsError(describe("dds_waitset_attach", topic_name_, type_name_), rc);
  }
  const dds_time_t deadline = dds_time() + toDuration(timeout);
  for (;;) {
    auto s = status();  // also resets the status flags, so the wait below blocks
    if (!s) return s.error();
    if (s->matched >= count) return {};
    const dds_time_t now = dds_time();
    if (now >= deadline) {
      std::string m = topic_name_ + ": " + std::to_string(s->matched) + " of " + std::to_string(count) + " " +
                      (kind_ == EndpointKind::kWriter ? "readers" : "writers") + " matched after " +
                      std::to_string(std::chrono::duration<double>(timeout).count()) + " s";
      if (s->incompatible_qos > 0) {
        m += " (" + std::to_string(s->incompatible_qos) + " incompatible QoS, last " +
             qosPolicyName(s->last_incompatible_policy) + ")";
      }
      return core::makeError(std::move(m));
    }
    dds_attach_t xs[1];
    const dds_return_t rc = dds_waitset_wait(w.h, xs, 1, deadline - now);
    if (rc < 0) return ddsError(describe("dds_waitset_wait", topic_name_, type_name_), rc);
  }
}

Result<bool> Endpoint::waitForData(std::chrono::nanoseconds timeout) const {
  if (kind_ != EndpointKind::kReader) return core::makeError(topic_name_ + ": waitForData on a writer");
  ScopedEntity w{dds_create_waitset(dds_get_participant(entity_))};
  if (w.h < 0) return ddsError(describe("dds_create_waitset", topic_name_, type_name_), w.h);
  const dds_entity_t cond = dds_create_readcondition(entity_, DDS_NOT_READ_SAMPLE_STATE | DDS_ANY_VIEW_STATE |
                                                                  DDS_ANY_INSTANCE_STATE);
  if (cond < 0) return ddsError(describe("dds_create_readcondition", topic_name_, type_name_), cond);
  ScopedEntity cond_guard{cond};
  if (const dds_return_t rc = dds_waitset_attach(w.h, cond, 0); rc < 0) {
    return ddsError(describe("dds_waitset_attach", topic_name_, type_name_), rc);
  }
  dds_attach_t xs[1];
  const dds_return_t rc = dds_waitset_wait(w.h, xs, 1, toDuration(timeout));
  if (rc < 0) return ddsError(describe("dds_waitset_wait", topic_name_, type_name_), rc);
  return rc > 0;
}

Result<WriteStatus> Endpoint::writeRaw(const void* sample) const {
  if (kind_ != EndpointKind::kWriter) return core::makeError(topic_name_ + ": write on a reader");
  const dds_return_t rc = dds_write(entity_, sample);
  if (rc == DDS_RETCODE_TIMEOUT) return WriteStatus::kTimedOut;
  if (rc < 0) return ddsError(describe("dds_write", topic_name_, type_name_), rc);
  return WriteStatus::kWritten;
}

namespace detail {
core::Error takeError(const Endpoint& ep, dds_return_t rc) {
  return ddsError("dds_take(" + ep.topicName() + ", " + ep.typeName() + ")", rc);
}
}  // namespace detail

}  // namespace pecman::dds
