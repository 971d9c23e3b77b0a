// Helpers for the pecman-world integration tests: child processes (spawn,
// signal, timed reap through a pidfd), a timerfd ticker for fixed-rate
// sending, temporary directories and "newest sample" reads. No sleeping:
// every wait blocks on a file descriptor or a DDS waitset with a timeout.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "shared/msg/dds/endpoint.hpp"

namespace pecman::worldtest {

using namespace std::chrono_literals;

/// A child process with stdout+stderr in `log_path`; killed (SIGKILL) and
/// reaped on destruction unless waitExit() already reaped it.
class Child {
 public:
  Child(const std::vector<std::string>& argv, const std::string& log_path);
  ~Child();
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  bool started() const { return pid_ > 0; }
  void signal(int sig) const;
  /// Waits up to `timeout` for the exit; returns the exit status, -1 if it
  /// was killed by a signal, nullopt on a time-out (the child is left running).
  std::optional<int> waitExit(std::chrono::milliseconds timeout);
  /// Whether it is still running (non-blocking).
  bool running();
  std::string log() const;

 private:
  pid_t pid_ = -1;
  int pidfd_ = -1;
  std::string log_path_;
};

/// Blocks in read() on a periodic timerfd.
class Ticker {
 public:
  explicit Ticker(std::chrono::nanoseconds period);
  ~Ticker();
  void wait();

 private:
  int fd_ = -1;
};

/// A fresh directory under /tmp (short: unix socket paths are limited to 107 bytes).
std::string makeTempDir(const std::string& tag);
void writeFile(const std::string& path, const std::string& text);
std::string readFile(const std::string& path);

/// Takes everything `reader` has and returns a copy of the newest sample;
/// waits up to `timeout` if nothing is there yet.
template <class T, class Copy>
auto newest(const dds::Reader<T>& reader, std::chrono::nanoseconds timeout, Copy copy)
    -> std::optional<decltype(copy(std::declval<const T&>()))> {
  using R = decltype(copy(std::declval<const T&>()));
  std::optional<R> out;
  const auto end = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    auto n = reader.take([&](const T& m, const dds::SampleInfo&) { out = copy(m); });
    if (out || !n) return out;
    const auto left = end - std::chrono::steady_clock::now();
    if (left <= 0ns) return out;
    auto w = reader.waitForData(std::chrono::duration_cast<std::chrono::nanoseconds>(left));
    if (!w || !*w) return out;
  }
}

/// True if some other process already writes the reader's topic on this
/// test domain (someone using a test domain id by hand, without
/// pecman::dds_testing's lock): waits up to `wait` for a writer.
template <class T>
bool foreignWriter(const dds::Reader<T>& reader, std::chrono::milliseconds wait = 500ms) {
  return reader.waitForWriters(1, wait).ok();
}

/// The ctest/test domain and environment for a child world process: sets
/// CYCLONEDDS_URI (loopback) if unset and returns the domain id text.
std::string childDomain();

}  // namespace pecman::worldtest
