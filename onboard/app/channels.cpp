#include "onboard/app/channels.hpp"

#include <sys/eventfd.h>
#include <unistd.h>

namespace pecman::onboard::app {

WakeFd::WakeFd() : fd_(::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK)) {}
WakeFd::~WakeFd() {
  if (fd_ >= 0) ::close(fd_);
}
void WakeFd::notify() const {
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t n = ::write(fd_, &one, sizeof one);
}
void WakeFd::drain() const {
  std::uint64_t v;
  [[maybe_unused]] const ssize_t n = ::read(fd_, &v, sizeof v);
}

Channels::Channels(const OnboardConfig& c) {
  const std::size_t path = c.control.follower.path_capacity;
  const std::size_t ranges = c.max_scan_ranges;
  const std::size_t tracks = c.tracker.max_tracks;
  plan.initSlots([&](PlanSlot& s) { s.points.reserve(path); });
  scan.initSlots([&](ScanSlot& s) { s.scan.ranges.reserve(ranges); });
  obstacles.initSlots([&](ObstacleSlot& s) { s.obstacles.reserve(tracks); });
}

}  // namespace pecman::onboard::app
