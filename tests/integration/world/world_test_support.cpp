#include "tests/integration/world/world_test_support.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <stdlib.h>
#include <sys/timerfd.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "shared/msg/dds/testing/test_domain.hpp"
#include "tests/integration/support/process.hpp"

extern char** environ;

namespace pecman::worldtest {

Child::Child(const std::vector<std::string>& argv, const std::string& log_path) : log_path_(log_path) {
  pid_ = test_support::spawnLogged(argv, log_path);
  if (pid_ > 0) pidfd_ = test_support::pidfdOpen(pid_);
}

Child::~Child() {
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    int st = 0;
    ::waitpid(pid_, &st, 0);
  }
  if (pidfd_ >= 0) ::close(pidfd_);
}

void Child::signal(int sig) const {
  if (pid_ > 0) ::kill(pid_, sig);
}

std::optional<int> Child::waitExit(std::chrono::milliseconds timeout) {
  if (pid_ <= 0) return std::nullopt;
  pollfd p{pidfd_, POLLIN, 0};
  if (pidfd_ < 0 || ::poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return std::nullopt;
  int st = 0;
  if (::waitpid(pid_, &st, 0) != pid_) return std::nullopt;
  pid_ = -1;
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

bool Child::running() {
  if (pid_ <= 0) return false;
  pollfd p{pidfd_, POLLIN, 0};
  return ::poll(&p, 1, 0) == 0;
}

std::string Child::log() const { return readFile(log_path_); }

Ticker::Ticker(std::chrono::nanoseconds period) {
  fd_ = ::timerfd_create(CLOCK_MONOTONIC, TFD_CLOEXEC);
  const auto ns = period.count();
  const itimerspec its{{ns / 1'000'000'000, ns % 1'000'000'000}, {ns / 1'000'000'000, ns % 1'000'000'000}};
  if (fd_ < 0 || ::timerfd_settime(fd_, 0, &its, nullptr) < 0) throw std::runtime_error("timerfd");
}

Ticker::~Ticker() { ::close(fd_); }

void Ticker::wait() {
  std::uint64_t n = 0;
  [[maybe_unused]] const ssize_t r = ::read(fd_, &n, sizeof n);
}

std::string makeTempDir(const std::string& tag) {
  std::string tmpl = "/tmp/pw-" + tag + "-XXXXXX";
  if (::mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("mkdtemp " + tmpl);
  return tmpl;
}

void writeFile(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string childDomain() {
  auto opts = dds::testing::testParticipantOptions();
  if (!opts) throw std::runtime_error(opts.error().message);
  if (!opts->config.empty()) ::setenv("CYCLONEDDS_URI", opts->config.c_str(), 1);
  return std::to_string(*opts->domain_id);
}

}  // namespace pecman::worldtest
