#include "shared/msg/dds/waitset.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "shared/msg/dds/error.hpp"

namespace pecman::dds {

namespace {
constexpr dds_attach_t kGuardArg = 0;  // attach argument of the guard; readers use 1..n
}

struct WaitSet::State {
  dds_entity_t ws = 0;
  dds_entity_t guard = 0;
  struct Attached {
    dds_entity_t condition;
    std::string topic;
    std::function<void()> on_data;
  };
  std::vector<Attached> attached;
  std::vector<dds_attach_t> triggered;  // sized once per attach, reused by dispatch
  ~State() {
    for (const Attached& a : attached) dds_delete(a.condition);
    if (ws > 0) dds_delete(ws);
    if (guard > 0) dds_delete(guard);
  }
};

WaitSet::WaitSet(std::unique_ptr<State> s) : s_(std::move(s)) {}
WaitSet::WaitSet(WaitSet&&) noexcept = default;
WaitSet& WaitSet::operator=(WaitSet&&) noexcept = default;
WaitSet::~WaitSet() = default;

Result<WaitSet> WaitSet::create(const Participant& participant) {
  auto s = std::make_unique<State>();
  s->ws = dds_create_waitset(participant.handle());
  if (s->ws < 0) {
    const dds_return_t rc = s->ws;
    s->ws = 0;
    return ddsError("dds_create_waitset", rc);
  }
  s->guard = dds_create_guardcondition(participant.handle());
  if (s->guard < 0) {
    const dds_return_t rc = s->guard;
    s->guard = 0;
    return ddsError("dds_create_guardcondition", rc);
  }
  if (const dds_return_t rc = dds_waitset_attach(s->ws, s->guard, kGuardArg); rc < 0) {
    return ddsError("dds_waitset_attach(guard condition)", rc);
  }
  s->triggered.resize(1);
  return WaitSet(std::move(s));
}

Result<void> WaitSet::attach(const Endpoint& reader, std::function<void()> on_data) {
  if (reader.kind() != EndpointKind::kReader) return core::makeError(reader.topicName() + ": attach of a writer");
  if (!on_data) return core::makeError(reader.topicName() + ": attach with an empty callback");
  const dds_entity_t cond = dds_create_readcondition(
      reader.handle(), DDS_NOT_READ_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_ANY_INSTANCE_STATE);
  if (cond < 0) return ddsError("dds_create_readcondition(" + reader.topicName() + ")", cond);
  const auto arg = static_cast<dds_attach_t>(s_->attached.size() + 1);
  if (const dds_return_t rc = dds_waitset_attach(s_->ws, cond, arg); rc < 0) {
    dds_delete(cond);
    return ddsError("dds_waitset_attach(" + reader.topicName() + ")", rc);
  }
  s_->attached.push_back(State::Attached{cond, reader.topicName(), std::move(on_data)});
  s_->triggered.resize(s_->attached.size() + 1);
  return {};
}

Result<std::size_t> WaitSet::dispatch(std::chrono::nanoseconds timeout) {
  dds_duration_t rel = 0;
  if (timeout.count() > 0) {
    rel = timeout >= std::chrono::hours(24 * 365) ? DDS_INFINITY : static_cast<dds_duration_t>(timeout.count());
  }
  const dds_return_t n = dds_waitset_wait(s_->ws, s_->triggered.data(), s_->triggered.size(), rel);
  if (n < 0) return ddsError("dds_waitset_wait", n);
  const auto count = std::min(static_cast<std::size_t>(n), s_->triggered.size());
  for (std::size_t i = 0; i < count; ++i) {
    if (s_->triggered[i] == kGuardArg) return std::size_t{0};  // stopped: run nothing
  }
  for (std::size_t i = 0; i < count; ++i) {
    s_->attached[static_cast<std::size_t>(s_->triggered[i]) - 1].on_data();
  }
  return count;
}

Result<void> WaitSet::run() {
  while (!stopRequested()) {
    auto r = dispatch(std::chrono::nanoseconds::max());
    if (!r) return r.error();
  }
  return {};
}

void WaitSet::requestStop() const noexcept {
  if (s_) dds_set_guardcondition(s_->guard, true);
}

bool WaitSet::stopRequested() const {
  bool triggered = false;
  if (s_) dds_read_guardcondition(s_->guard, &triggered);
  return triggered;
}

Result<void> WaitSet::clearStop() {
  if (const dds_return_t rc = dds_set_guardcondition(s_->guard, false); rc < 0) {
    return ddsError("dds_set_guardcondition(false)", rc);
  }
  return {};
}

StopToken WaitSet::stopToken() const { return StopToken(s_ ? s_->guard : 0); }

}  // namespace pecman::dds
