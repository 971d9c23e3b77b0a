// Fault injection: reader-side loss of received samples (off by default).
//
// When enabled, Reader<T>::take() and takeOne() discard a received sample
// with probability `probability` instead of handing it to the caller, as if
// the network had lost it after the reliability protocol was done with it
// (so a RELIABLE topic loses it too: nothing is re-sent). Used by the
// full-system fault tests (tests/integration/demo, docs/DEMO.md).
//
// Configuration, process-wide:
//   PECMAN_DDS_DROP=P           probability in [0, 1] (unset, "" or 0: off)
//   PECMAN_DDS_DROP_SEED=S      decision-stream seed (default 1)
//   PECMAN_DDS_DROP_TOPICS=a,b  only DDS topics containing one of these
//                               substrings ("rt/robot1/", "heartbeat");
//                               default: every topic
// read once, at the first received sample; or setSampleDrop() (tests).
// A malformed variable is reported once on stderr and leaves dropping off.
//
// Decisions: the k-th decision of the process (k from a global atomic
// counter) is drop iff splitmix64(seed + k) / 2^64 < P, so a run is
// reproducible up to the order in which threads take samples.
// Thread safety: everything here may be called from any thread. Cost when
// off: one relaxed atomic load per sample.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "shared/core/result.hpp"

namespace pecman::dds {

struct SampleDropConfig {
  double probability = 0.0;          ///< [0, 1]; 0 = off
  std::uint64_t seed = 1;
  std::vector<std::string> topics;   ///< DDS-name substrings; empty = every topic
};

/// Parses the three variables' values (nullptr = unset). Errors name the
/// variable and what was expected.
core::Result<SampleDropConfig> parseSampleDrop(const char* probability, const char* seed, const char* topics);

/// Replaces the process-wide setting (and stops the environment from being
/// read later). Not meant to be changed while readers are taking.
void setSampleDrop(const SampleDropConfig& config);

/// The setting in force (reads the environment on first use).
SampleDropConfig sampleDrop();

/// Samples discarded so far in this process.
std::uint64_t droppedSamples();

namespace detail {
/// True if the sample just taken from `dds_topic` is to be discarded.
bool dropReceivedSample(std::string_view dds_topic);
}  // namespace detail

}  // namespace pecman::dds
