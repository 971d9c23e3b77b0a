// Participant: one DDS domain participant that looks like a ROS 2 context to
// rmw_cyclonedds peers (USER_DATA "enclave=/;").
//
// Domain id: ParticipantOptions::domain_id, else the ROS_DOMAIN_ID environment
// variable (Cyclone itself ignores it), else 0.
// Cyclone config: ParticipantOptions::config (XML text or "file:///abs.xml"),
// else CYCLONEDDS_URI / Cyclone's defaults. A config is applied with
// dds_create_domain, which is once per domain id per process: this class
// keeps a process-wide reference-counted registry, so several participants
// may share one configured domain, and asking for the same domain with a
// different config is an error (not silently ignored).
//
// Thread safety: create() and destruction may run on any threads; a single
// Participant object must not be used while it is moved or destroyed.
// Endpoints created from a participant must be destroyed before it (deleting
// a participant also deletes its endpoints in Cyclone; the C++ objects then
// hold dead handles and their destructors are harmless no-ops).
#pragma once

#include <dds/dds.h>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "shared/core/result.hpp"
#include "shared/msg/dds/security.hpp"

namespace pecman::dds {

using core::Result;

/// Largest domain id whose ports the RTPS mapping can express (ROS: 232).
/// On Linux prefer 0..101, below the ephemeral port range.
inline constexpr std::uint32_t kMaxDomainId = 232;

struct ParticipantOptions {
  std::optional<std::uint32_t> domain_id;   ///< nullopt: ROS_DOMAIN_ID, else 0
  std::string config;                       ///< Cyclone XML or URI list; "" = CYCLONEDDS_URI
  std::optional<SecurityOptions> security;  ///< dds.sec.* properties (security.hpp)
  std::string enclave = "/";                ///< USER_DATA "enclave=<enclave>;"
};

/// Parses a domain id ("7"), error naming `source` for text that is not a
/// decimal in 0..kMaxDomainId.
Result<std::uint32_t> parseDomainId(std::string_view text, std::string_view source);

/// The id create() will use: options.domain_id, else ROS_DOMAIN_ID (an empty
/// or unset variable means 0, as in rcl), validated.
Result<std::uint32_t> resolveDomainId(const ParticipantOptions& options);

class Participant {
 public:
  static Result<Participant> create(const ParticipantOptions& options = {});

  Participant(Participant&& o) noexcept;
  Participant& operator=(Participant&& o) noexcept;
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;
  ~Participant();

  dds_entity_t handle() const { return participant_; }
  std::uint32_t domainId() const { return domain_id_; }
  /// The 16-byte DDS GUID (what ROS puts, padded to 24, into gids).
  Result<std::array<std::uint8_t, 16>> guid() const;

  struct Domain;  // a dds_create_domain handle shared by participants

 private:
  Participant(std::shared_ptr<Domain> domain, dds_entity_t handle, std::uint32_t id)
      : domain_(std::move(domain)), participant_(handle), domain_id_(id) {}
  void release() noexcept;

  std::shared_ptr<Domain> domain_;  // destroyed after participant_ is deleted
  dds_entity_t participant_ = 0;
  std::uint32_t domain_id_ = 0;
};

}  // namespace pecman::dds
