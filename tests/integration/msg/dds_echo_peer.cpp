// Echo peer for the two-process test: for every catalog type, takes samples
// from /in/<name> and writes them unchanged to /out/<name>, until a sample
// arrives on /ctl/stop. Usage: dds_echo_peer --domain N (config from
// CYCLONEDDS_URI). Exit code 0 on a clean stop, 1 on any error.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "shared/msg/dds/waitset.hpp"
#include "tests/integration/msg/message_catalog.hpp"

namespace {

using namespace pecman;

int fail(const std::string& what) {
  std::fprintf(stderr, "dds_echo_peer: %s\n", what.c_str());
  return 1;
}

/// One reader/writer pair; owns both (the waitset callback refers to them).
struct EchoBase {
  virtual ~EchoBase() = default;
  virtual std::string pump() = 0;  // "" or an error
};

template <class T>
struct Echo final : EchoBase {
  Echo(dds::Reader<T> r, dds::Writer<T> w) : reader(std::move(r)), writer(std::move(w)) {}
  std::string pump() override {
    std::string err;
    auto n = reader.take([&](const T& sample, const dds::SampleInfo&) {
      // Our writer may not have discovered the test's reader yet.
      if (auto m = writer.waitForReaders(1, std::chrono::seconds(15)); !m) err = m.error().message;
      else if (auto st = writer.write(sample); !st) err = st.error().message;
    });
    if (!n) return n.error().message;
    return err;
  }
  dds::Reader<T> reader;
  dds::Writer<T> writer;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 || std::string(argv[1]) != "--domain") return fail("usage: dds_echo_peer --domain N");
  auto id = dds::parseDomainId(argv[2], "--domain");
  if (!id) return fail(id.error().message);
  dds::ParticipantOptions opts;
  opts.domain_id = *id;
  auto pp = dds::Participant::create(opts);
  if (!pp) return fail(pp.error().message);
  auto ws = dds::WaitSet::create(*pp);
  if (!ws) return fail(ws.error().message);

  std::vector<std::unique_ptr<EchoBase>> echoes;
  std::string error;
  msgtest::forEachMessageType([&]<class T>(const char* name, const dds::QosProfile& q) {
    if (!error.empty()) return;
    auto r = dds::Reader<T>::create(*pp, std::string("/in/") + name, q);
    auto w = dds::Writer<T>::create(*pp, std::string("/out/") + name, q);
    if (!r || !w) {
      error = !r ? r.error().message : w.error().message;
      return;
    }
    echoes.push_back(std::make_unique<Echo<T>>(std::move(*r), std::move(*w)));
    EchoBase* e = echoes.back().get();
    auto a = ws->attach(static_cast<Echo<T>*>(e)->reader, [e, &error, &ws] {
      if (std::string err = e->pump(); !err.empty()) {
        error = err;
        ws->requestStop();
      }
    });
    if (!a) error = a.error().message;
  });
  if (!error.empty()) return fail(error);

  auto stop = dds::Reader<msg::idl::Bool>::create(*pp, "/ctl/stop", dds::qos::defaults());
  if (!stop) return fail(stop.error().message);
  const dds::StopToken token = ws->stopToken();
  auto a = ws->attach(*stop, [&] {
    (void)stop->take([&](const msg::idl::Bool&, const dds::SampleInfo&) { token.requestStop(); });
  });
  if (!a) return fail(a.error().message);
  auto run = ws->run();
  if (!run) return fail(run.error().message);
  if (!error.empty()) return fail(error);
  return 0;
}
