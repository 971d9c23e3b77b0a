// Test helpers: a DDS domain id per test process, and the loopback config.
//
// ctest runs gtest cases as separate processes in parallel; two of them on one
// domain would see each other's topics. testDomainId() gives each process a
// domain id no other live process holds through this helper: it takes an
// exclusive flock on /tmp/pecman-dds-domains/<id>.lock and keeps it until the
// process exits (the kernel drops it even after a crash). Ids are in
// [kFirstTestDomain, kLastTestDomain]: not 0 (ROS default) and low enough that
// all ports stay below Linux's ephemeral range with MaxAutoParticipantIndex 32.
// Child processes of a test should get the parent's id passed explicitly.
#pragma once

#include <cstdint>
#include <string>

#include "shared/msg/dds/participant.hpp"

namespace pecman::dds::testing {

inline constexpr std::uint32_t kFirstTestDomain = 20;
inline constexpr std::uint32_t kLastTestDomain = 101;

/// This process's test domain id (same value on every call; thread-safe).
/// Error if every id in the range is held or /tmp is not writable.
Result<std::uint32_t> testDomainId();

/// "file://<repo>/config/dds/cyclonedds-loopback.xml".
std::string loopbackConfigUri();

/// Options for a test participant on testDomainId(). If CYCLONEDDS_URI is
/// unset (test run by hand, not through ctest) the loopback config is set
/// explicitly, so tests never use a real network interface.
Result<ParticipantOptions> testParticipantOptions();

}  // namespace pecman::dds::testing
