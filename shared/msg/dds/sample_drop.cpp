#include "shared/msg/dds/sample_drop.hpp"

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mutex>

namespace pecman::dds {
namespace {

// Written once (environment, under call_once) or by setSampleDrop() before
// readers take; g_enabled is stored with release after the config, and
// loaded with acquire before the config is read.
std::once_flag g_env_once;
std::mutex g_mu;
SampleDropConfig g_config;
std::uint64_t g_threshold = 0;  // drop iff hash < threshold (p < 1)
bool g_always = false;          // p == 1
std::atomic<bool> g_enabled{false};
std::atomic<std::uint64_t> g_decisions{0};
std::atomic<std::uint64_t> g_dropped{0};

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

void apply(const SampleDropConfig& c) {
  std::lock_guard l(g_mu);
  g_enabled.store(false, std::memory_order_release);
  g_config = c;
  g_always = c.probability >= 1.0;
  g_threshold = static_cast<std::uint64_t>(std::ldexp(c.probability, 64));
  if (c.probability > 0.0) g_enabled.store(true, std::memory_order_release);
}

void initFromEnvironment() {
  std::call_once(g_env_once, [] {
    auto c = parseSampleDrop(std::getenv("PECMAN_DDS_DROP"), std::getenv("PECMAN_DDS_DROP_SEED"),
                             std::getenv("PECMAN_DDS_DROP_TOPICS"));
    if (!c) {
      std::fprintf(stderr, "pecman::dds: %s; sample dropping stays off\n", c.error().message.c_str());
      return;
    }
    if (c->probability > 0.0) {
      std::fprintf(stderr, "pecman::dds: dropping received samples with probability %.3f (seed %llu%s)\n",
                   c->probability, static_cast<unsigned long long>(c->seed),
                   c->topics.empty() ? ", every topic" : ", some topics");
    }
    apply(*c);
  });
}

}  // namespace

core::Result<SampleDropConfig> parseSampleDrop(const char* probability, const char* seed, const char* topics) {
  SampleDropConfig c;
  if (probability && *probability) {
    char* end = nullptr;
    errno = 0;
    const double p = std::strtod(probability, &end);
    if (errno != 0 || end == probability || *end != '\0' || !std::isfinite(p) || p < 0.0 || p > 1.0) {
      return core::makeError(std::string("PECMAN_DDS_DROP: expected a probability in [0, 1], got '") + probability + "'");
    }
    c.probability = p;
  }
  if (seed && *seed) {
    char* end = nullptr;
    errno = 0;
    const unsigned long long s = std::strtoull(seed, &end, 10);
    if (errno != 0 || end == seed || *end != '\0' || *seed == '-') {
      return core::makeError(std::string("PECMAN_DDS_DROP_SEED: expected an unsigned integer, got '") + seed + "'");
    }
    c.seed = s;
  }
  if (topics && *topics) {
    std::string_view rest(topics);
    while (!rest.empty()) {
      const std::size_t comma = rest.find(',');
      const std::string_view item = rest.substr(0, comma);
      if (item.empty()) {
        return core::makeError(std::string("PECMAN_DDS_DROP_TOPICS: empty entry in '") + topics +
                               "' (expected comma-separated topic substrings)");
      }
      c.topics.emplace_back(item);
      if (comma == std::string_view::npos) break;
      rest.remove_prefix(comma + 1);
    }
  }
  return c;
}

void setSampleDrop(const SampleDropConfig& config) {
  std::call_once(g_env_once, [] {});  // the environment is no longer consulted
  apply(config);
}

SampleDropConfig sampleDrop() {
  initFromEnvironment();
  std::lock_guard l(g_mu);
  return g_config;
}

std::uint64_t droppedSamples() { return g_dropped.load(std::memory_order_relaxed); }

namespace detail {

bool dropReceivedSample(std::string_view dds_topic) {
  initFromEnvironment();
  if (!g_enabled.load(std::memory_order_acquire)) return false;
  if (!g_config.topics.empty()) {
    bool match = false;
    for (const std::string& t : g_config.topics) match = match || dds_topic.find(t) != std::string_view::npos;
    if (!match) return false;
  }
  const std::uint64_t k = g_decisions.fetch_add(1, std::memory_order_relaxed);
  const bool drop = g_always || splitmix64(g_config.seed + k) < g_threshold;
  if (drop) g_dropped.fetch_add(1, std::memory_order_relaxed);
  return drop;
}

}  // namespace detail
}  // namespace pecman::dds
