// pecman-hil-dds: Cyclone DDS participant discovery between processes, for
// the HIL VM (DDS on the guest's loopback) and hosts.
//
// Creates one participant and waits (waitset on a read condition of the
// built-in DCPSParticipant topic, no polling) until it has seen --peers
// other participants, i.e. other processes running this program. With
// CYCLONEDDS_URI pointing at a loopback-only config this checks that
// discovery works with multicast off on 127.0.0.1.
//
// usage: pecman-hil-dds [--peers N] [--timeout-ms MS] [--domain D] [--linger-ms MS]
// --linger-ms keeps the participant alive after success so slower peers
// still see it. Prints "pecman-hil-dds OK" and "HIL-METRIC
// dds_discovery_ms=..." (measured, not asserted). Exit: 0 ok, 2 usage or
// DDS error, 3 timeout.
#include <dds/dds.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

namespace {

struct Options {
  int peers = 1;
  int timeout_ms = 20000;
  int linger_ms = 1000;
  int domain = 0;
};

bool parseInt(const char* text, int lo, int hi, int* out) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < lo || v > hi) return false;
  *out = static_cast<int>(v);
  return true;
}

bool parseArgs(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : "";
    bool ok = false;
    if (a == "--peers") ok = parseInt(v, 1, 100, &o->peers);
    if (a == "--timeout-ms") ok = parseInt(v, 1, 600000, &o->timeout_ms);
    if (a == "--linger-ms") ok = parseInt(v, 0, 600000, &o->linger_ms);
    if (a == "--domain") ok = parseInt(v, 0, 232, &o->domain);
    if (!ok) {
      std::fprintf(stderr,
                   "usage: %s [--peers 1..100] [--timeout-ms MS] [--domain 0..232] "
                   "[--linger-ms MS] (bad or missing value for '%s')\n",
                   argv[0], a.c_str());
      return false;
    }
    ++i;
  }
  return true;
}

double nowMs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

bool sameGuid(const dds_guid_t& a, const dds_guid_t& b) {
  return std::memcmp(a.v, b.v, sizeof a.v) == 0;
}

// Takes what the reader has; adds unseen participant GUIDs other than `self`.
void collect(dds_entity_t reader, const dds_guid_t& self, std::vector<dds_guid_t>* seen) {
  constexpr int kMax = 16;
  void* samples[kMax] = {nullptr};
  dds_sample_info_t infos[kMax];
  const dds_return_t n = dds_take(reader, samples, infos, kMax, kMax);
  for (dds_return_t i = 0; i < n; ++i) {
    if (!infos[i].valid_data) continue;
    const auto* p = static_cast<const dds_builtintopic_participant_t*>(samples[i]);
    if (sameGuid(p->key, self)) continue;
    bool known = false;
    for (const auto& g : *seen) known = known || sameGuid(g, p->key);
    if (!known) seen->push_back(p->key);
  }
  if (n > 0) dds_return_loan(reader, samples, n);
}

int run(const Options& o) {
  const double t0 = nowMs();
  const dds_entity_t pp = dds_create_participant(static_cast<dds_domainid_t>(o.domain), nullptr,
                                                 nullptr);
  if (pp < 0) {
    std::fprintf(stderr, "dds_create_participant: %s\n", dds_strretcode(pp));
    return 2;
  }
  dds_guid_t self{};
  const dds_entity_t reader = dds_create_reader(pp, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr,
                                                nullptr);
  const dds_entity_t ws = dds_create_waitset(pp);
  const dds_entity_t cond = reader < 0 ? reader : dds_create_readcondition(reader, DDS_ANY_STATE);
  if (dds_get_guid(pp, &self) != DDS_RETCODE_OK || reader < 0 || ws < 0 || cond < 0 ||
      dds_waitset_attach(ws, cond, 0) != DDS_RETCODE_OK) {
    std::fprintf(stderr, "DDS set-up failed (reader %d, waitset %d, condition %d)\n", reader, ws,
                 cond);
    dds_delete(pp);
    return 2;
  }
  std::vector<dds_guid_t> seen;
  const double deadline = t0 + o.timeout_ms;
  while (static_cast<int>(seen.size()) < o.peers && nowMs() < deadline) {
    const auto left = static_cast<dds_duration_t>((deadline - nowMs()) * 1e6);
    if (dds_waitset_wait(ws, nullptr, 0, left > 0 ? left : 0) < 0) break;
    collect(reader, self, &seen);
  }
  const double t1 = nowMs();
  const int rc = static_cast<int>(seen.size()) >= o.peers ? 0 : 3;
  if (rc == 0) {
    std::printf("pecman-hil-dds OK: %zu peer participant(s) discovered\n", seen.size());
    std::printf("HIL-METRIC dds_discovery_ms=%.1f\n", t1 - t0);
    dds_sleepfor(DDS_MSECS(o.linger_ms));  // stay visible for slower peers
  } else {
    std::fprintf(stderr, "pecman-hil-dds: saw %zu of %d peers within %d ms\n", seen.size(),
                 o.peers, o.timeout_ms);
  }
  dds_delete(pp);  // cascades to reader, condition, waitset
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parseArgs(argc, argv, &o)) return 2;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  return run(o);
}
