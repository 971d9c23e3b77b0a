#include "onboard/app/dds_node.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "shared/msg/convert_fleet.hpp"
#include "shared/msg/convert_nav.hpp"
#include "shared/msg/dds/qos.hpp"

namespace pecman::onboard::app {
namespace {

using can_driver::monotonicSeconds;

std::chrono::nanoseconds toNs(double s) {
  return std::chrono::nanoseconds(static_cast<std::int64_t>(std::max(0.0, s) * 1e9));
}

template <class T>
core::Result<void> makeReader(std::optional<dds::Reader<T>>& out, const dds::Participant& pp,
                              const std::string& topic, const dds::QosProfile& q) {
  auto r = dds::Reader<T>::create(pp, topic, q);
  if (!r) return r.error();
  out.emplace(std::move(*r));
  return {};
}

template <class T>
core::Result<void> makeWriter(std::optional<dds::Writer<T>>& out, const dds::Participant& pp,
                              const std::string& topic, const dds::QosProfile& q) {
  auto w = dds::Writer<T>::create(pp, topic, q);
  if (!w) return w.error();
  out.emplace(std::move(*w));
  return {};
}

std::uint8_t heartbeatState(const EStopState& s) {
  if (!s.active && s.stopping == 0) return 0;  // STATE_OK
  if (s.latched) return 2;                     // STATE_ESTOP
  return 1;  // STATE_DEGRADED: waiting for inputs, or a non-latching stop
}

bool estopChanged(const EStopState& e, const EStopState& p) {
  return e.active != p.active || e.latched != p.latched || e.reasons != p.reasons ||
         e.stopping != p.stopping;
}

}  // namespace

DdsNode::DdsNode(const OnboardConfig& c, Channels& ch, const Logger& log, dds::WaitSet ws)
    : c_(c), ch_(ch), log_(log), ws_(std::move(ws)), hb_msg_(c.robot), estop_msg_("") {}

core::Result<std::unique_ptr<DdsNode>> DdsNode::create(const OnboardConfig& c,
                                                       const dds::Participant& pp, Channels& ch,
                                                       const Logger& log) {
  auto ws = dds::WaitSet::create(pp);
  if (!ws) return ws.error();
  std::unique_ptr<DdsNode> n(new DdsNode(c, ch, log, std::move(*ws)));
  for (auto r : {makeReader(n->plan_, pp, c.topic("plan"), dds::qos::plan()),
                 makeReader(n->pose_, pp, c.topic("tracked_pose"), dds::qos::defaults()),
                 makeReader(n->coord_, pp, c.topic("coord"), dds::qos::coordCommand()),
                 makeReader(n->central_, pp, c.central_heartbeat_topic, dds::qos::heartbeat()),
                 makeReader(n->estop_, pp, c.topic("estop"), dds::qos::defaults()),
                 makeWriter(n->estop_state_, pp, c.topic("estop_state"), dds::qos::estop()),
                 makeWriter(n->heartbeat_, pp, c.topic("heartbeat"), dds::qos::heartbeat())}) {
    if (!r) return r.error();
  }
  if (auto a = n->attach(); !a) return a.error();
  return n;
}

core::Result<void> DdsNode::attach() {
  for (auto r : {ws_.attach(*plan_, [this] { onPlan(); }), ws_.attach(*pose_, [this] { onPose(); }),
                 ws_.attach(*coord_, [this] { onCoord(); }),
                 ws_.attach(*central_, [this] { onCentral(); }),
                 ws_.attach(*estop_, [this] { onEstop(); })}) {
    if (!r) return r;
  }
  return {};
}

void DdsNode::onPlan() {
  (void)plan_->take([&](const msg::idl::Path& m, const dds::SampleInfo&) {
    PlanSlot& s = ch_.plan.back();
    if (auto r = planFromDds(m, c_.map_frame, s.points); !r) {
      if (bad_plan_.shouldLog(monotonicSeconds())) log_.warn("%s rejected (%llu so far): %s", c_.topic("plan").c_str(), static_cast<unsigned long long>(bad_plan_.count()), r.error().message.c_str());
      return;
    }
    s.t = monotonicSeconds();
    ch_.plan.publish();
  });
}

void DdsNode::onPose() {
  (void)pose_->take([&](const msg::idl::PoseStamped& m, const dds::SampleInfo&) {
    auto p = poseFromDds(m, c_.map_frame);
    if (!p) {
      if (bad_pose_.shouldLog(monotonicSeconds())) log_.warn("%s rejected (%llu so far): %s", c_.topic("tracked_pose").c_str(), static_cast<unsigned long long>(bad_pose_.count()), p.error().message.c_str());
      return;
    }
    const double t = monotonicSeconds();
    ch_.pose.back() = PoseSlot{t, *p};
    ch_.pose.publish();
    ch_.perception_pose.back() = PoseSlot{t, *p};
    ch_.perception_pose.publish();
  });
}

void DdsNode::onCoord() {
  (void)coord_->take([&](const msg::idl::CoordCommand& m, const dds::SampleInfo&) {
    auto cmd = coordFromDds(m, c_.robot, c_.map_frame);
    if (!cmd) {
      if (bad_coord_.shouldLog(monotonicSeconds())) log_.warn("%s rejected (%llu so far): %s", c_.topic("coord").c_str(), static_cast<unsigned long long>(bad_coord_.count()), cmd.error().message.c_str());
      return;
    }
    ch_.coord.back() = CoordSlot{monotonicSeconds(), *cmd};
    ch_.coord.publish();
  });
}

void DdsNode::onCentral() {
  (void)central_->take([&](const msg::idl::Heartbeat& m, const dds::SampleInfo&) {
    // OK (0) and, if allowed, DEGRADED (1) keep the robot alive; ESTOP and
    // SHUTTING_DOWN beats do not (they age out like a lost heartbeat).
    if (m.state == 0 || (m.state == 1 && c_.central_degraded_ok)) {
      ch_.central_t.store(monotonicSeconds(), std::memory_order_release);
    } else if (bad_central_.shouldLog(monotonicSeconds())) {
      log_.warn("%s: central reports state %u: not counted as alive (%llu such beats so far)", c_.central_heartbeat_topic.c_str(), m.state, static_cast<unsigned long long>(bad_central_.count()));
    }
  });
}

void DdsNode::onEstop() {
  (void)estop_->take([&](const msg::idl::Bool& m, const dds::SampleInfo&) {
    const bool active = msg::fromDds(m);
    if (!ch_.external.tryPush(ExternalEvent{monotonicSeconds(), active})) {
      ch_.external_dropped.fetch_add(1, std::memory_order_relaxed);
    }
    ch_.wake.notify();
    log_.info("%s: %s", c_.topic("estop").c_str(), active ? "external e-stop" : "release / reset request");
  });
}

core::Result<void> DdsNode::run() {
  next_hb_ = monotonicSeconds();
  while (!ws_.stopRequested()) {
    const double now = monotonicSeconds();
    const double wait = std::min(c_.publish_period, next_hb_ - now);
    auto r = ws_.dispatch(toNs(wait));
    if (!r) return r.error();
    publish(monotonicSeconds(), false);
  }
  publish(monotonicSeconds(), true);
  return {};
}

void DdsNode::publish(double now, bool final_beat) {
  const bool fresh = ch_.status.refresh();
  const StatusSnapshot& s = ch_.status.front();
  const EStopState& e = s.estop;
  if (fresh || !published_once_) {
    const EStopState& p = last_.estop;
    if (!published_once_ || estopChanged(e, p)) {
      if (auto w = estop_state_->write(estop_msg_.fill(e, realtimeStamp())); !w) {
        log_.warn("%s: %s", c_.topic("estop_state").c_str(), w.error().message.c_str());
      }
      published_once_ = true;
    }
    logStatus(s);
    last_ = s;
  }
  if (final_beat || !(now < next_hb_)) {
    const std::uint8_t state = final_beat ? 3 : heartbeatState(e);  // 3: SHUTTING_DOWN
    (void)heartbeat_->write(hb_msg_.fill(hb_seq_++, state, realtimeStamp()));
    next_hb_ = std::max(next_hb_ + c_.heartbeat_period, now);
  }
}

// At most one line per kMalformedLogPeriod, with the count since the last.
void DdsNode::logMalformedEStop(const StatusSnapshot& s) {
  constexpr double kMalformedLogPeriod = 1.0;  // [s]
  if (s.can_estop_malformed <= malformed_estop_logged_) return;
  if (s.t - malformed_estop_log_t_ < kMalformedLogPeriod) return;
  const can::CanFrame& f = s.last_malformed_estop;
  log_.warn("CAN %s: %llu malformed EStop frame(s) (id 0x001 needs dlc 4 and flags 0x00/0x01), "
            "treated as e-stop ASSERT; last: %s (%s)",
            c_.can_bus.c_str(),
            static_cast<unsigned long long>(s.can_estop_malformed - malformed_estop_logged_),
            can::formatCandump(f).c_str(), toString(classifyEStopFrame(f)));
  malformed_estop_logged_ = s.can_estop_malformed;
  malformed_estop_log_t_ = s.t;
}

void DdsNode::logStatus(const StatusSnapshot& s) {
  const EStopState& e = s.estop;
  const EStopState& p = last_.estop;
  if (estopChanged(e, p)) {
    if (e.latched) {
      log_.warn("E-STOP: %s; zero-velocity frames went out %.3f ms after the trigger",
                e.text.data(), s.last_estop_latency * 1e3);
    } else {
      log_.info("e-stop state: %s", e.text.data());
    }
  }
  logMalformedEStop(s);
  if (s.reset != last_.reset || s.reset_requests != last_.reset_requests) {
    switch (s.reset) {
      case ResetResult::kDone: log_.info("e-stop reset: done, driving again"); break;
      case ResetResult::kExpired:
        log_.warn("e-stop reset: request expired after %.2f s, sources not clear (0x%03x: %s)",
                  c_.reset_window, s.reset_blocking, reasonName(s.reset_blocking));
        break;
      case ResetResult::kNotLatched: log_.info("e-stop reset: nothing latched"); break;
      case ResetResult::kPending:
        log_.info("e-stop reset: pending until every source is clear for %.2f s (now 0x%03x)",
                  c_.reset_clear_time, s.reset_blocking);
        break;
      case ResetResult::kNone: break;
    }
  }
}

}  // namespace pecman::onboard::app
