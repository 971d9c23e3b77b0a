#include "shared/msg/dds/testing/test_domain.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <mutex>

namespace pecman::dds::testing {

namespace {

constexpr const char* kLockDir = "/tmp/pecman-dds-domains";

/// Tries to take the lock of one id; the fd stays open (lock held) on success.
bool tryLock(std::uint32_t id) {
  const std::string path = std::string(kLockDir) + "/" + std::to_string(id) + ".lock";
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd < 0) return false;
  if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return true;  // fd intentionally kept open
  ::close(fd);
  return false;
}

Result<std::uint32_t> acquire() {
  if (::mkdir(kLockDir, 0777) != 0 && errno != EEXIST) {
    return core::makeError(std::string("testDomainId: cannot create ") + kLockDir + ": " + std::strerror(errno));
  }
  ::chmod(kLockDir, 01777);  // shared by users, like /tmp; failure is harmless
  constexpr std::uint32_t n = kLastTestDomain - kFirstTestDomain + 1;
  const auto start = static_cast<std::uint32_t>(::getpid()) % n;
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t id = kFirstTestDomain + (start + k) % n;
    if (tryLock(id)) return id;
  }
  return core::makeError("testDomainId: all domain ids " + std::to_string(kFirstTestDomain) + ".." +
                         std::to_string(kLastTestDomain) + " are held by other test processes");
}

}  // namespace

Result<std::uint32_t> testDomainId() {
  static std::mutex m;
  static std::optional<Result<std::uint32_t>> cached;
  std::lock_guard<std::mutex> lock(m);
  if (!cached) cached.emplace(acquire());
  return *cached;
}

std::string loopbackConfigUri() { return std::string("file://") + PECMAN_SOURCE_DIR + "/config/dds/cyclonedds-loopback.xml"; }

Result<ParticipantOptions> testParticipantOptions() {
  auto id = testDomainId();
  if (!id) return id.error();
  ParticipantOptions o;
  o.domain_id = *id;
  const char* env = std::getenv("CYCLONEDDS_URI");
  if (env == nullptr || *env == '\0') o.config = loopbackConfigUri();
  return o;
}

}  // namespace pecman::dds::testing
