#include "cross/sd_notify.hpp"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <string>

namespace pecman::cross {
namespace {

// A bound unix datagram socket standing in for systemd's notify socket.
class FakeSystemd {
 public:
  explicit FakeSystemd(const std::string& address) : address_(address) {
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::memcpy(a.sun_path, address.data(), address.size());
    socklen_t len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + address.size());
    if (address[0] == '@') {
      a.sun_path[0] = '\0';
    } else {
      unlink(address.c_str());
      len += 1;
    }
    bound_ = fd_ >= 0 && bind(fd_, reinterpret_cast<const sockaddr*>(&a), len) == 0;
    timeval tv{2, 0};
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }
  ~FakeSystemd() {
    if (fd_ >= 0) close(fd_);
    if (address_[0] == '/') unlink(address_.c_str());
  }
  FakeSystemd(const FakeSystemd&) = delete;
  FakeSystemd& operator=(const FakeSystemd&) = delete;

  bool bound() const { return bound_; }
  std::string receive() const {
    char buf[512];
    const ssize_t n = recv(fd_, buf, sizeof buf, 0);
    return n < 0 ? std::string("<nothing: ") + std::strerror(errno) + ">"
                 : std::string(buf, static_cast<size_t>(n));
  }

 private:
  std::string address_;
  int fd_ = -1;
  bool bound_ = false;
};

std::string tempSocketPath() {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/pecman-sdnotify-" +
         std::to_string(getpid()) + ".sock";
}

TEST(SdNotify, WithoutNotifySocketNothingIsSent) {
  unsetenv("NOTIFY_SOCKET");
  auto r = sdNotify("READY=1");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_FALSE(r.value());
  setenv("NOTIFY_SOCKET", "", 1);
  auto r2 = sdNotify("READY=1");
  ASSERT_TRUE(r2.ok());
  EXPECT_FALSE(r2.value());
}

TEST(SdNotify, SendsToAPathSocket) {
  const std::string path = tempSocketPath();
  FakeSystemd systemd(path);
  ASSERT_TRUE(systemd.bound());
  setenv("NOTIFY_SOCKET", path.c_str(), 1);
  auto r = sdNotify("READY=1\nSTATUS=control loop at 50 Hz");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r.value());
  EXPECT_EQ(systemd.receive(), "READY=1\nSTATUS=control loop at 50 Hz");
  ASSERT_TRUE(sdNotify("WATCHDOG=1").ok());
  EXPECT_EQ(systemd.receive(), "WATCHDOG=1");
}

TEST(SdNotify, SendsToAnAbstractSocket) {
  const std::string name = "@pecman-sdnotify-test-" + std::to_string(getpid());
  FakeSystemd systemd(name);
  ASSERT_TRUE(systemd.bound());
  auto r = sdNotifyTo(name, "WATCHDOG=1");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(systemd.receive(), "WATCHDOG=1");
}

TEST(SdNotify, RejectsMalformedAddresses) {
  for (const char* bad : {"relative/socket", "@", "x", "vsock:2:1234"}) {
    auto r = sdNotifyTo(bad, "READY=1");
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.error().message.find("NOTIFY_SOCKET"), std::string::npos) << r.error().message;
  }
  auto r = sdNotifyTo("/" + std::string(200, 'a'), "READY=1");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("longer than"), std::string::npos) << r.error().message;
}

TEST(SdNotify, ReportsANotifySocketNobodyListensOn) {
  setenv("NOTIFY_SOCKET", "/nonexistent-dir/pecman-notify.sock", 1);
  auto r = sdNotify("READY=1");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("/nonexistent-dir/pecman-notify.sock"), std::string::npos)
      << r.error().message;
}

TEST(Watchdog, ParsesTheIntervalForThisProcess) {
  auto r = parseWatchdog("2000000", nullptr, 42);
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_TRUE(r.value().has_value());
  EXPECT_EQ(r.value()->count(), 2000000);
  auto same = parseWatchdog("500000", "42", 42);
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(same.value()->count(), 500000);
}

TEST(Watchdog, OtherPidOrUnsetMeansNoWatchdog) {
  auto other = parseWatchdog("2000000", "43", 42);
  ASSERT_TRUE(other.ok());
  EXPECT_FALSE(other.value().has_value());
  auto unset = parseWatchdog(nullptr, "42", 42);
  ASSERT_TRUE(unset.ok());
  EXPECT_FALSE(unset.value().has_value());
}

TEST(Watchdog, RejectsMalformedValues) {
  for (const char* bad : {"0", "-5", "2s", "abc", " 100", "99999999999999999999999"}) {
    auto r = parseWatchdog(bad, nullptr, 42);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.error().message.find("WATCHDOG_USEC"), std::string::npos);
  }
  auto r = parseWatchdog("1000", "x1", 42);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("WATCHDOG_PID"), std::string::npos);
}

TEST(Watchdog, ReadsTheEnvironment) {
  setenv("WATCHDOG_USEC", "1500000", 1);
  setenv("WATCHDOG_PID", std::to_string(getpid()).c_str(), 1);
  auto r = watchdogInterval();
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_TRUE(r.value().has_value());
  EXPECT_EQ(r.value()->count(), 1500000);
  unsetenv("WATCHDOG_USEC");
  unsetenv("WATCHDOG_PID");
}

}  // namespace
}  // namespace pecman::cross
