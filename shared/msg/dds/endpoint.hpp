// Typed DDS writers and readers over the idlc descriptors (shared/msg/types.hpp).
//
//   auto pp = dds::Participant::create();
//   auto w = dds::Writer<msg::idl::Path>::create(*pp, "/robot1/plan", dds::qos::plan());
//   auto s = msg::toPathMsg(points, header);            // Sample<idl::Path>
//   auto st = w->write(*s);                             // kWritten or kTimedOut
//   auto r = dds::Reader<msg::idl::Path>::create(*pp, "/robot1/plan", dds::qos::plan());
//   r->take([&](const msg::idl::Path& m, const dds::SampleInfo&) { auto p = msg::fromDds(m); });
//
// ROS topic names become DDS names with "rt" prepended (topic_names.hpp); the
// DDS type name is the descriptor's ("nav_msgs::msg::dds_::Path_"). QoS
// always includes XCDR1 (qos.hpp). Each endpoint owns its own topic entity.
// Thread safety: Cyclone calls are thread-safe, so one Writer/Reader may be
// used from several threads; moving or destroying it must not race with use.
// Every failure is a Result error naming the DDS topic and the call.
#pragma once

#include <dds/dds.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "shared/msg/dds/participant.hpp"
#include "shared/msg/dds/qos.hpp"
#include "shared/msg/dds/sample_drop.hpp"
#include "shared/msg/dds/topic_names.hpp"
#include "shared/msg/sample.hpp"

namespace pecman::dds {

/// Outcome of a write that did not fail. kTimedOut: a reliable writer's
/// history stayed full for max_blocking_time (a reader is not acknowledging);
/// the sample was not written. Callers usually drop it and carry on.
enum class WriteStatus { kWritten, kTimedOut };

struct EndpointStatus {
  std::uint32_t matched = 0;                   ///< remote endpoints matched now
  std::uint32_t incompatible_qos = 0;          ///< incompatible-QoS events so far
  std::uint32_t last_incompatible_policy = 0;  ///< DDS_*_QOS_POLICY_ID of the last one
};

struct SampleInfo {
  std::int64_t source_timestamp_ns = 0;        ///< writer's clock (not header.stamp)
  dds_instance_handle_t publication_handle = 0;  ///< which remote writer
};

/// "DATA_REPRESENTATION", "RELIABILITY", ... for a DDS_*_QOS_POLICY_ID.
const char* qosPolicyName(std::uint32_t policy_id);

/// Untyped endpoint: owns a topic and a writer or reader entity.
class Endpoint {
 public:
  static Result<Endpoint> create(EndpointKind kind, const Participant& participant, std::string dds_topic,
                                 const dds_topic_descriptor_t& descriptor, const QosProfile& profile);
  Endpoint(Endpoint&& o) noexcept;
  Endpoint& operator=(Endpoint&& o) noexcept;
  Endpoint(const Endpoint&) = delete;
  Endpoint& operator=(const Endpoint&) = delete;
  ~Endpoint();

  const std::string& topicName() const { return topic_name_; }  ///< DDS name, "rt/robot1/scan"
  const std::string& typeName() const { return type_name_; }    ///< "sensor_msgs::msg::dds_::LaserScan_"
  dds_entity_t handle() const { return entity_; }
  EndpointKind kind() const { return kind_; }

  Result<EndpointStatus> status() const;
  /// Blocks (on a waitset, no polling) until at least `count` remote readers
  /// (for a writer) or writers (for a reader) match. Error on timeout, with
  /// the incompatible-QoS count and last policy to explain a non-match.
  /// Reading the status resets Cyclone's "changed" flags: use one waiter
  /// (waitForMatched or status()) per endpoint at a time.
  Result<void> waitForMatched(std::uint32_t count, std::chrono::nanoseconds timeout) const;
  /// Readers: true once an unread sample is available, false on timeout.
  Result<bool> waitForData(std::chrono::nanoseconds timeout) const;
  /// Writers: dds_write of a sample of this endpoint's type.
  Result<WriteStatus> writeRaw(const void* sample) const;

 private:
  Endpoint() = default;
  void release() noexcept;
  EndpointKind kind_ = EndpointKind::kWriter;
  dds_entity_t topic_ = 0;
  dds_entity_t entity_ = 0;
  std::string topic_name_;
  std::string type_name_;
};

template <class T>
class Writer {
 public:
  /// ros_topic is fully qualified ("/robot1/plan" -> DDS "rt/robot1/plan").
  static Result<Writer> create(const Participant& pp, std::string_view ros_topic, const QosProfile& qos) {
    auto name = ddsTopicName(ros_topic);
    if (!name) return name.error();
    return createWithDdsName(pp, std::move(*name), qos);
  }
  /// Literal DDS topic name (e.g. "ros_discovery_info"), no "rt/" added.
  static Result<Writer> createWithDdsName(const Participant& pp, std::string dds_topic, const QosProfile& qos) {
    auto ep = Endpoint::create(EndpointKind::kWriter, pp, std::move(dds_topic), msg::MsgTraits<T>::descriptor(), qos);
    if (!ep) return ep.error();
    return Writer(std::move(*ep));
  }

  Result<WriteStatus> write(const T& sample) const { return ep_.writeRaw(&sample); }
  Result<WriteStatus> write(const msg::Sample<T>& sample) const { return ep_.writeRaw(&sample.get()); }
  Result<void> waitForReaders(std::uint32_t count, std::chrono::nanoseconds timeout) const {
    return ep_.waitForMatched(count, timeout);
  }
  const Endpoint& endpoint() const { return ep_; }

 private:
  explicit Writer(Endpoint ep) : ep_(std::move(ep)) {}
  Endpoint ep_;
};

template <class T>
class Reader {
 public:
  static Result<Reader> create(const Participant& pp, std::string_view ros_topic, const QosProfile& qos) {
    auto name = ddsTopicName(ros_topic);
    if (!name) return name.error();
    return createWithDdsName(pp, std::move(*name), qos);
  }
  static Result<Reader> createWithDdsName(const Participant& pp, std::string dds_topic, const QosProfile& qos) {
    auto ep = Endpoint::create(EndpointKind::kReader, pp, std::move(dds_topic), msg::MsgTraits<T>::descriptor(), qos);
    if (!ep) return ep.error();
    return Reader(std::move(*ep));
  }

  /// Takes up to `max` samples (zero-copy loans, returned before this
  /// returns) and calls on_sample(const T&, const SampleInfo&) for each valid
  /// one, oldest first. Returns how many were delivered. The reference is only
  /// valid inside the callback: convert or copy what you keep.
  template <class F>
  Result<std::size_t> take(F&& on_sample, std::size_t max = SIZE_MAX) const;

  /// Takes the next valid sample into an owned Sample<T>, nullopt if none.
  Result<std::optional<msg::Sample<T>>> takeOne() const;

  Result<bool> waitForData(std::chrono::nanoseconds timeout) const { return ep_.waitForData(timeout); }
  Result<void> waitForWriters(std::uint32_t count, std::chrono::nanoseconds timeout) const {
    return ep_.waitForMatched(count, timeout);
  }
  const Endpoint& endpoint() const { return ep_; }

 private:
  explicit Reader(Endpoint ep) : ep_(std::move(ep)) {}
  Endpoint ep_;
};

namespace detail {
core::Error takeError(const Endpoint& ep, dds_return_t rc);
/// Returns a loan on scope exit (also when a callback throws).
struct LoanGuard {
  dds_entity_t reader;
  void** ptrs;
  std::int32_t n;
  ~LoanGuard() {
    if (n > 0) dds_return_loan(reader, ptrs, n);
  }
};
}  // namespace detail

template <class T>
template <class F>
Result<std::size_t> Reader<T>::take(F&& on_sample, std::size_t max) const {
  constexpr std::size_t kBatch = 16;
  std::size_t delivered = 0;
  while (delivered < max) {
    void* ptrs[kBatch] = {};
    dds_sample_info_t infos[kBatch];
    const std::size_t want = std::min(kBatch, max - delivered);
    const dds_return_t n = dds_take(ep_.handle(), ptrs, infos, want, static_cast<std::uint32_t>(want));
    if (n < 0) return detail::takeError(ep_, n);
    detail::LoanGuard guard{ep_.handle(), ptrs, n};
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      if (detail::dropReceivedSample(ep_.topicName())) continue;  // fault injection, off by default
      on_sample(*static_cast<const T*>(ptrs[i]), SampleInfo{infos[i].source_timestamp, infos[i].publication_handle});
      ++delivered;
    }
    if (static_cast<std::size_t>(n) < want) break;
  }
  return delivered;
}

template <class T>
Result<std::optional<msg::Sample<T>>> Reader<T>::takeOne() const {
  for (;;) {
    msg::Sample<T> s;
    void* ptr = &s.get();
    dds_sample_info_t info;
    const dds_return_t n = dds_take(ep_.handle(), &ptr, &info, 1, 1);
    if (n < 0) return detail::takeError(ep_, n);
    if (n == 0) return std::optional<msg::Sample<T>>();
    if (info.valid_data && !detail::dropReceivedSample(ep_.topicName())) {
      return std::optional<msg::Sample<T>>(std::move(s));
    }
  }
}

}  // namespace pecman::dds
