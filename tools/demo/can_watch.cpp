#include "tools/demo/can_watch.hpp"

#include <pthread.h>
#include <sys/epoll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "shared/can/native_protocol.hpp"
#include "tools/demo/child_process.hpp"

namespace pecman::demo {

core::Result<std::unique_ptr<CanWatch>> CanWatch::open(const std::vector<std::string>& buses) {
  std::unique_ptr<CanWatch> w(new CanWatch());
  w->epoll_ = ::epoll_create1(EPOLL_CLOEXEC);
  w->stop_fd_ = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (w->epoll_ < 0 || w->stop_fd_ < 0) return core::makeError(std::string("can watch: ") + std::strerror(errno));
  epoll_event ev{};
  ev.events = EPOLLIN;
  ev.data.u64 = UINT64_MAX;
  ::epoll_ctl(w->epoll_, EPOLL_CTL_ADD, w->stop_fd_, &ev);
  for (std::size_t i = 0; i < buses.size(); ++i) {
    auto b = can_driver::openCanBus(buses[i]);
    if (!b) return core::makeError("can watch: " + buses[i] + ": " + b.error().message);
    ev.data.u64 = i;
    if (::epoll_ctl(w->epoll_, EPOLL_CTL_ADD, (*b)->fd(), &ev) != 0) {
      return core::makeError("can watch: epoll_ctl: " + std::string(std::strerror(errno)));
    }
    w->buses_.push_back(std::move(*b));
  }
  w->motor_hb_.assign(buses.size(), -1.0);
  w->last_estop_.assign(buses.size(), -1.0);
  w->last_estop_active_.assign(buses.size(), false);
  w->last_reasons_.assign(buses.size(), 0);
  w->onsets_.resize(buses.size());
  w->thread_ = std::thread([p = w.get()] { p->run(); });
  return w;
}

CanWatch::~CanWatch() {
  stop();
  if (epoll_ >= 0) ::close(epoll_);
  if (stop_fd_ >= 0) ::close(stop_fd_);
}

void CanWatch::stop() {
  if (!thread_.joinable()) return;
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t n = ::write(stop_fd_, &one, sizeof one);
  thread_.join();
}

void CanWatch::run() {
  pthread_setname_np(pthread_self(), "demo-canwatch");
  for (;;) {
    epoll_event evs[16];
    const int n = ::epoll_wait(epoll_, evs, 16, -1);
    if (n < 0) {
      if (errno == EINTR) continue;
      return;
    }
    for (int e = 0; e < n; ++e) {
      if (evs[e].data.u64 == UINT64_MAX) return;
      const std::size_t i = evs[e].data.u64;
      can::CanFrame f;
      while (buses_[i]->receive(f) == can_driver::RecvStatus::kFrame) {
        const double t = monoNow();
        std::lock_guard l(mu_);
        ++frames_;
        if (f.id > can::native::kIdHeartbeat && f.id <= can::native::kIdHeartbeat + 15) {
          motor_hb_[i] = t;
        } else if (auto es = can::native::decodeEStop(f)) {
          // An onset also when an active e-stop gains a reason (a motor lost
          // while already latched for something else).
          const bool new_reason = es->active && (es->reasons & ~last_reasons_[i]) != 0;
          if (es->active && (!last_estop_active_[i] || t - last_estop_[i] > 0.1 || new_reason)) {
            onsets_[i].push_back(EstopOnset{t, es->reasons});
          }
          last_reasons_[i] = es->active ? es->reasons : 0;
          last_estop_active_[i] = es->active;
          last_estop_[i] = t;
        }
      }
    }
  }
}

double CanWatch::lastMotorHeartbeat(std::size_t robot) const {
  std::lock_guard l(mu_);
  return motor_hb_[robot];
}

std::vector<EstopOnset> CanWatch::onsets(std::size_t robot) const {
  std::lock_guard l(mu_);
  return onsets_[robot];
}

std::uint64_t CanWatch::frames() const {
  std::lock_guard l(mu_);
  return frames_;
}

}  // namespace pecman::demo
