#include "onboard/drivers/can/can_rx_loop.hpp"

#include <sys/epoll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>

namespace pecman::can_driver {

double monotonicSeconds() {
  timespec ts;
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

core::Result<std::unique_ptr<CanRxLoop>> CanRxLoop::create(CanBus& bus, RxRing& ring,
                                                         RxWake wake) {
  const int epfd = ::epoll_create1(EPOLL_CLOEXEC);
  if (epfd < 0) return core::makeError(std::string("CanRxLoop: epoll_create1: ") + std::strerror(errno));
  const int evfd = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (evfd < 0) {
    const int e = errno;
    ::close(epfd);
    return core::makeError(std::string("CanRxLoop: eventfd: ") + std::strerror(e));
  }
  for (int fd : {bus.fd(), evfd}) {
    epoll_event ev{};
    ev.events = EPOLLIN;
    ev.data.fd = fd;
    if (::epoll_ctl(epfd, EPOLL_CTL_ADD, fd, &ev) < 0) {
      const int e = errno;
      ::close(epfd);
      ::close(evfd);
      return core::makeError(std::string("CanRxLoop: epoll_ctl (") + bus.spec() + "): " + std::strerror(e));
    }
  }
  return std::unique_ptr<CanRxLoop>(new CanRxLoop(bus, ring, wake, epfd, evfd));
}

CanRxLoop::CanRxLoop(CanBus& bus, RxRing& ring, RxWake wake, int epfd, int evfd)
    : bus_(bus), ring_(ring), wake_(wake), epfd_(epfd), evfd_(evfd) {}

CanRxLoop::~CanRxLoop() {
  ::close(epfd_);
  ::close(evfd_);
}

void CanRxLoop::stop() {
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t n = ::write(evfd_, &one, sizeof one);
}

bool CanRxLoop::run() {
  while (true) {
    epoll_event evs[2];
    const int n = ::epoll_wait(epfd_, evs, 2, -1);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    for (int i = 0; i < n; ++i) {
      if (evs[i].data.fd == evfd_) {
        std::uint64_t v;
        [[maybe_unused]] const ssize_t r = ::read(evfd_, &v, sizeof v);
        return true;
      }
      drainBus();
    }
  }
}

void CanRxLoop::drainBus() {
  const bool can_wake = wake_.fd >= 0 && wake_.urgent != nullptr;
  bool urgent = false;
  TimedFrame tf;
  while (bus_.receive(tf.frame) == RecvStatus::kFrame) {
    tf.t = monotonicSeconds();
    received_.fetch_add(1, std::memory_order_relaxed);
    if (!ring_.tryPush(tf)) dropped_.fetch_add(1, std::memory_order_relaxed);
    if (can_wake && !urgent) urgent = wake_.urgent(tf.frame);
  }
  if (urgent) {  // after the push: the consumer finds the frame when it wakes
    const std::uint64_t one = 1;
    [[maybe_unused]] const ssize_t n = ::write(wake_.fd, &one, sizeof one);
    wakeups_.fetch_add(1, std::memory_order_relaxed);
  }
}

}  // namespace pecman::can_driver
