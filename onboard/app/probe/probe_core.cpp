#include "onboard/app/probe/probe_core.hpp"

#include <poll.h>

#include <chrono>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "onboard/app/convert.hpp"
#include "onboard/drivers/can/can_rx_loop.hpp"
#include "shared/msg/convert_fleet.hpp"
#include "shared/msg/convert_nav.hpp"
#include "shared/msg/convert_sensor.hpp"
#include "shared/msg/dds/qos.hpp"

namespace pecman::onboard::probe {
namespace {

constexpr double kTick = 0.01;  // [s] publishing tick

template <class T>
core::Result<void> writer(std::optional<dds::Writer<T>>& out, const dds::Participant& pp,
                          const std::string& topic, const dds::QosProfile& q) {
  auto w = dds::Writer<T>::create(pp, topic, q);
  if (!w) return w.error();
  out.emplace(std::move(*w));
  return {};
}
template <class T>
core::Result<void> reader(std::optional<dds::Reader<T>>& out, const dds::Participant& pp,
                          const std::string& topic, const dds::QosProfile& q) {
  auto r = dds::Reader<T>::create(pp, topic, q);
  if (!r) return r.error();
  out.emplace(std::move(*r));
  return {};
}

msg::Header header(const std::string& frame) { return msg::Header{app::realtimeStamp(), frame}; }

}  // namespace

Probe::Probe(const ProbeOptions& o, ProbeReport& r)
    : opt(o), cfg(o.cfg), report(r), world(o.cfg), room_walls(room.walls()) {}

Probe::~Probe() {
  rx_stop_.store(true);
  if (rx_thread_.joinable()) rx_thread_.join();
  if (log_) std::fclose(log_);
}

void Probe::rxLoop() {
  while (!rx_stop_.load()) {
    pollfd p{bus_->fd(), POLLIN, 0};
    if (::poll(&p, 1, 50) <= 0) continue;
    const double t = now();
    can::CanFrame f;
    bool any = false, down = false;
    {
      std::lock_guard<std::mutex> lock(rx_mutex_);
      can_driver::RecvStatus st;
      while ((st = bus_->receive(f)) == can_driver::RecvStatus::kFrame) {
        rx_queue_.push_back(Rx{t, f});
        any = true;
      }
      down = st == can_driver::RecvStatus::kBusDown || st == can_driver::RecvStatus::kError;
    }
    if (any) rx_cv_.notify_one();
    // An interface that is down keeps the fd readable (ENETDOWN): do not spin.
    if (down) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

double Probe::now() const { return can_driver::monotonicSeconds(); }

core::Result<void> Probe::init() {
  auto bus = can_driver::openCanBus(cfg.can_bus);
  if (!bus) return bus.error();
  bus_ = std::move(*bus);
  if (!opt.log_file.empty()) {
    log_ = std::fopen(opt.log_file.c_str(), "w");
    if (!log_) return core::makeError(opt.log_file + ": cannot write the frame log");
  }
  dds::ParticipantOptions po;
  po.domain_id = opt.domain_id ? opt.domain_id : cfg.domain_id;
  po.config = cfg.dds_config;
  auto sec = dds::securityOptionsFrom(cfg.dds_security);  // dds.security of the probe's config
  if (!sec) return sec.error();
  po.security = *sec;
  auto pp = dds::Participant::create(po);
  if (!pp) return pp.error();
  pp_.emplace(std::move(*pp));
  for (auto r : {writer(w_plan_, *pp_, cfg.topic("plan"), dds::qos::plan()),
                 writer(w_pose_, *pp_, cfg.topic("tracked_pose"), dds::qos::defaults()),
                 writer(w_hb_, *pp_, cfg.central_heartbeat_topic, dds::qos::heartbeat()),
                 writer(w_estop_, *pp_, cfg.topic("estop"), dds::qos::defaults()),
                 writer(w_coord_, *pp_, cfg.topic("coord"), dds::qos::coordCommand()),
                 writer(w_scan_, *pp_, cfg.topic("scan"), dds::qos::sensorData()),
                 writer(w_map_, *pp_, cfg.topic("map"), dds::qos::map()),
                 reader(r_estop_, *pp_, cfg.topic("estop_state"), dds::qos::estop()),
                 reader(r_obstacles_, *pp_, cfg.topic("obstacles"), dds::qos::obstacles()),
                 reader(r_hb_, *pp_, cfg.topic("heartbeat"), dds::qos::heartbeat())}) {
    if (!r) return r;
  }
  setStraightPlan(100.0);
  rx_thread_ = std::thread([this] { rxLoop(); });
  return {};
}

void Probe::setStraightPlan(double length) {
  const core::Pose2& p = world.pose();
  plan.clear();
  for (int i = 0; i <= 100; ++i) {
    const double s = length * i / 100.0;
    plan.emplace_back(p.x + s * std::cos(p.yaw), p.y + s * std::sin(p.yaw));
  }
  next_plan_ = 0.0;  // publish at once
}

void Probe::setArcPlan(double radius, double angle) {
  const core::Pose2& p = world.pose();
  plan.clear();
  const int n = 60;
  for (int i = 0; i <= n; ++i) {  // left turn: centre at radius to the left
    const double a = angle * i / n;
    const core::Vec2 local(radius * std::sin(a), radius * (1.0 - std::cos(a)));
    plan.push_back(p.apply(local));
  }
  next_plan_ = 0.0;
}

void Probe::publishEstop(bool active) { (void)w_estop_->write(msg::toBoolMsg(active)); }

void Probe::publishCoord(core::CoordMode mode, const core::Vec2& target, double max_speed) {
  msg::RobotCommand rc{cfg.robot, core::CoordCommand{mode, target, max_speed, -1}};
  auto m = msg::toCoordCommandMsg(rc, header(cfg.map_frame));
  if (m) (void)w_coord_->write(*m);
}

void Probe::publishMap() {
  auto m = msg::toOccupancyGridMsg(room.grid(), header(cfg.map_frame));
  if (m) (void)w_map_->write(*m);
}

bool Probe::runUntil(const std::function<bool()>& pred, double timeout_s) {
  const double end = now() + timeout_s;
  while (true) {
    if (pred()) return true;
    const double t = now();
    if (t >= end) return false;
    const double next = std::min({end, next_pose_, next_hb_, next_plan_, next_scan_, t + kTick});
    {
      std::unique_lock<std::mutex> lock(rx_mutex_);
      rx_cv_.wait_for(lock, std::chrono::duration<double>(std::max(0.0, next - t)),
                      [&] { return !rx_queue_.empty(); });
    }
    onFrames();
    periodic(now());
    readDds(now());
  }
}

void Probe::onFrames() {
  std::vector<Rx> batch;
  {
    std::lock_guard<std::mutex> lock(rx_mutex_);
    batch.swap(rx_queue_);
  }
  for (const Rx& rx : batch) {
    const double t = rx.t;
    const can::CanFrame& f = rx.f;
    if (log_) {
      timespec ts;
      ::clock_gettime(CLOCK_REALTIME, &ts);
      std::fprintf(log_, "(%lld.%06ld) %s %s\n", static_cast<long long>(ts.tv_sec), ts.tv_nsec / 1000,
                   opt.log_iface.c_str(), can::formatCandump(f).c_str());
    }
    const auto cmd = world.onFrame(t, f);
    if (!cmd) continue;
    commands.push_back(*cmd);
    if (cmd->forward(0.3)) {
      if (forward_since < 0.0) forward_since = t;
    } else if (cmd->estop_frame || (cmd->velocity && !cmd->forward(0.3))) {
      forward_since = -1.0;
    }
  }
}

void Probe::periodic(double t) {
  world.advance(t);
  if (send_pose && t >= next_pose_) {
    auto m = msg::toPoseStampedMsg(world.pose(), header(cfg.map_frame));
    if (m) (void)w_pose_->write(*m);
    last_pose_sent = t;
    next_pose_ = t + 0.02;
  } else if (!send_pose) {
    next_pose_ = t + kTick;
  }
  if (send_hb && t >= next_hb_) {
    msg::Heartbeat hb{"central", hb_seq_++, msg::HeartbeatState::kOk};
    auto m = msg::toHeartbeatMsg(hb, header(""));
    if (m) (void)w_hb_->write(*m);
    last_hb_sent = t;
    next_hb_ = t + 0.05;
  } else if (!send_hb) {
    next_hb_ = t + kTick;
  }
  if (send_plan && t >= next_plan_) {
    auto m = msg::toPathMsg(plan, header(cfg.map_frame));
    if (m) (void)w_plan_->write(*m);
    last_plan_sent = t;
    next_plan_ = t + 0.5;
  } else if (!send_plan) {
    next_plan_ = t + kTick;
  }
  if (send_scan && t >= next_scan_) {
    auto m = msg::toLaserScanMsg(world.scan(room_walls, discs), header(cfg.scan_frame),
                                 msg::ScanTiming{0.1 / 360.0, 0.1});
    if (m) (void)w_scan_->write(*m);
    next_scan_ = t + 0.1;
  } else if (!send_scan) {
    next_scan_ = t + kTick;
  }
}

void Probe::readDds(double t) {
  (void)r_estop_->take([&](const msg::idl::EstopState& m, const dds::SampleInfo&) {
    estop.valid = true;
    estop.active = m.active;
    estop.reasons = m.reasons;
    estop.text = msg::detail::view(m.reason);
    estop.t = t;
    if (opt.verbose) std::printf("probe: [%.3f] estop_state active=%d reasons=0x%03x %s\n", t, m.active, m.reasons, estop.text.c_str());
  });
  (void)r_obstacles_->take([&](const msg::idl::ObstacleArray& m, const dds::SampleInfo&) {
    auto o = msg::fromDds(m);
    if (!o) return;
    obstacles = o->value;
    obstacles_t = t;
  });
  (void)r_hb_->take([&](const msg::idl::Heartbeat&, const dds::SampleInfo&) { ++robot_heartbeats; });
}

bool Probe::moving(double hold) const {
  return estop.valid && !estop.active && forward_since >= 0.0 && now() - forward_since >= hold;
}

std::size_t Probe::firstZeroSince(std::size_t mark) const {
  for (std::size_t i = mark; i < commands.size(); ++i) {
    if (commands[i].zero()) return i;
  }
  return commands.size();
}

std::size_t Probe::nonZeroSince(std::size_t from) const {
  std::size_t n = 0;
  for (std::size_t i = from; i < commands.size(); ++i) {
    if (commands[i].velocity && commands[i].own != 0.0) ++n;
  }
  return n;
}

void Probe::fail(const std::string& what) {
  report.ok = false;
  report.failures.push_back(what);
  std::printf("probe: FAIL %s\n", what.c_str());
  std::fflush(stdout);
}

void Probe::note(const std::string& what) {
  report.notes.push_back(what);
  std::printf("probe: %s\n", what.c_str());
  std::fflush(stdout);
}

void Probe::metric(const std::string& name, double v) { report.metrics.emplace_back(name, v); }

}  // namespace pecman::onboard::probe
