#include "cross/sd_notify.hpp"

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <string>

namespace pecman::cross {
namespace {

// Strict decimal parse of a positive integer; false on anything else.
bool parsePositive(const char* text, unsigned long long* out) {
  if (text == nullptr || *text < '0' || *text > '9') return false;
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text, &end, 10);
  if (errno != 0 || *end != '\0' || v == 0) return false;
  *out = v;
  return true;
}

}  // namespace

core::Result<void> sdNotifyTo(std::string_view address, std::string_view state) {
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  if (address.size() < 2 || (address[0] != '/' && address[0] != '@')) {
    return core::makeError("NOTIFY_SOCKET: expected an absolute path or @abstract name, got '" +
                           std::string(address) + "'");
  }
  if (address.size() >= sizeof addr.sun_path) {
    return core::makeError("NOTIFY_SOCKET: address longer than " +
                           std::to_string(sizeof addr.sun_path - 1) + " bytes");
  }
  std::memcpy(addr.sun_path, address.data(), address.size());
  if (address[0] == '@') addr.sun_path[0] = '\0';  // abstract namespace
  // Abstract names are not NUL-terminated: the length says where they end.
  const auto len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + address.size() +
                                          (address[0] == '/' ? 1 : 0));
  const int fd = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    return core::makeError(std::string("NOTIFY_SOCKET: socket(AF_UNIX): ") + std::strerror(errno));
  }
  const ssize_t sent = sendto(fd, state.data(), state.size(), MSG_NOSIGNAL,
                              reinterpret_cast<const sockaddr*>(&addr), len);
  const int err = errno;
  close(fd);
  if (sent < 0 || static_cast<size_t>(sent) != state.size()) {
    return core::makeError("NOTIFY_SOCKET: sending to '" + std::string(address) +
                           "': " + (sent < 0 ? std::strerror(err) : "short write"));
  }
  return {};
}

core::Result<bool> sdNotify(std::string_view state) {
  const char* address = std::getenv("NOTIFY_SOCKET");
  if (address == nullptr || *address == '\0') return false;
  auto r = sdNotifyTo(address, state);
  if (!r) return r.error();
  return true;
}

core::Result<std::optional<std::chrono::microseconds>> parseWatchdog(const char* usec,
                                                                    const char* pid,
                                                                    long self_pid) {
  using Interval = std::optional<std::chrono::microseconds>;
  if (usec == nullptr || *usec == '\0') return Interval{};
  unsigned long long us = 0;
  if (!parsePositive(usec, &us) || us > 1000000ULL * 3600 * 24 * 365) {
    return core::makeError(std::string("WATCHDOG_USEC: expected a positive integer "
                                       "(microseconds), got '") + usec + "'");
  }
  if (pid != nullptr && *pid != '\0') {
    unsigned long long p = 0;
    if (!parsePositive(pid, &p)) {
      return core::makeError(std::string("WATCHDOG_PID: expected a positive integer, got '") +
                             pid + "'");
    }
    if (p != static_cast<unsigned long long>(self_pid)) return Interval{};
  }
  return Interval{std::chrono::microseconds(static_cast<long long>(us))};
}

core::Result<std::optional<std::chrono::microseconds>> watchdogInterval() {
  return parseWatchdog(std::getenv("WATCHDOG_USEC"), std::getenv("WATCHDOG_PID"),
                       static_cast<long>(getpid()));
}

}  // namespace pecman::cross
