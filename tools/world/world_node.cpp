#include "tools/world/world_node_impl.hpp"

#include <sys/epoll.h>
#include <sys/signalfd.h>
#include <sys/timerfd.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>

#include "shared/msg/convert_nav.hpp"

namespace pecman::world::detail {

core::Result<void> Node::openBuses() {
  for (auto& r : robots_) {
    if (r->p.drive != DriveMode::kCan) continue;
    auto bus = can_driver::openCanBus(r->p.can.bus);
    if (!bus) return core::makeError(r->p.name + ": can.bus: " + bus.error().message);
    r->bus = std::move(*bus);
    r->odo = std::make_unique<WheelOdometry>(r->p.can);
  }
  return {};
}

core::Result<void> Node::startDds() {
  dds::ParticipantOptions po;
  po.domain_id = o_.domain_id ? o_.domain_id : c_.dds.domain_id;
  po.config = c_.dds.config;
  auto sec = dds::securityOptionsFrom(c_.dds.security);
  if (!sec) return sec.error();
  po.security = *sec;
  auto pp = dds::Participant::create(po);
  if (!pp) return pp.error();
  pp_.emplace(std::move(*pp));
  std::vector<std::string> names;
  for (const auto& r : robots_) names.push_back(r->p.name);
  auto pub = Publisher::create(*pp_, names, 1.0 / c_.lidar.rate, outbox_);
  if (!pub) return pub.error();
  publisher_ = std::move(*pub);
  cmd_readers_.reserve(robots_.size());
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    if (robots_[i]->p.drive != DriveMode::kCmdVel) continue;
    auto rd = dds::Reader<msg::idl::Twist>::create(*pp_, robots_[i]->topics.cmd_vel, dds::qos::defaults());
    if (!rd) return rd.error();
    cmd_readers_.push_back(std::move(*rd));
    cmd_robot_.push_back(i);
  }
  if (!cmd_readers_.empty()) {
    auto ws = dds::WaitSet::create(*pp_);
    if (!ws) return ws.error();
    ws_.emplace(std::move(*ws));
    for (std::size_t k = 0; k < cmd_readers_.size(); ++k) {
      const std::size_t i = cmd_robot_[k];
      const dds::Reader<msg::idl::Twist>* rd = &cmd_readers_[k];
      auto ok = ws_->attach(*rd, [this, rd, i] {
        [[maybe_unused]] auto n = rd->take([&](const msg::idl::Twist& m, const dds::SampleInfo&) {
          const auto t = msg::fromDds(m);
          if (t) {
            inbox_.set(i, *t, monoNow());
          } else {
            inbox_.reject(i);
          }
        });
      });
      if (!ok) return ok.error();
    }
    rx_thread_ = std::thread([this] {
      if (auto r = ws_->run(); !r) std::fprintf(stderr, "pecman-world: cmd_vel waitset: %s\n", r.error().message.c_str());
    });
  }
  pub_thread_ = std::thread([this] { publisher_->run(); });
  return {};
}

core::Result<void> Node::setupFds() {
  sigset_t mask;
  sigemptyset(&mask);
  sigaddset(&mask, SIGINT);
  sigaddset(&mask, SIGTERM);
  sfd_ = ::signalfd(-1, &mask, SFD_CLOEXEC | SFD_NONBLOCK);
  tfd_ = ::timerfd_create(CLOCK_MONOTONIC, TFD_CLOEXEC | TFD_NONBLOCK);
  ep_ = ::epoll_create1(EPOLL_CLOEXEC);
  const auto ns = static_cast<long>(std::llround(c_.time.dt * 1e9));
  const itimerspec its{{ns / 1'000'000'000, ns % 1'000'000'000}, {ns / 1'000'000'000, ns % 1'000'000'000}};
  if (sfd_ < 0 || tfd_ < 0 || ep_ < 0 || ::timerfd_settime(tfd_, 0, &its, nullptr) < 0) {
    return core::makeError(std::string("event loop set-up: ") + std::strerror(errno));
  }
  const auto add = [&](int fd, std::uint64_t tag) {
    epoll_event ev{};
    ev.events = EPOLLIN;
    ev.data.u64 = tag;
    return ::epoll_ctl(ep_, EPOLL_CTL_ADD, fd, &ev) == 0;
  };
  bool ok = add(tfd_, 1000) && add(sfd_, 1001);
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    if (robots_[i]->bus) ok = ok && add(robots_[i]->bus->fd(), i);
  }
  if (!ok) return core::makeError(std::string("epoll_ctl: ") + std::strerror(errno));
  return {};
}

core::Result<void> Node::start() {
  if (auto r = openBuses(); !r) return r;
  if (!o_.record_dir.empty()) {
    auto rec = Recorder::open(o_.record_dir, world_);
    if (!rec) return rec.error();
    recorder_ = std::move(*rec);
  }
  if (auto r = setupFds(); !r) return r;
  return startDds();
}

void Node::stopThreads() {
  outbox_.stop();
  if (ws_) ws_->requestStop();
  if (pub_thread_.joinable()) pub_thread_.join();
  if (rx_thread_.joinable()) rx_thread_.join();
  for (int fd : {ep_, tfd_, sfd_}) {
    if (fd >= 0) ::close(fd);
  }
  ep_ = tfd_ = sfd_ = -1;
}

}  // namespace pecman::world::detail
