// The Unix-datagram virtual CAN bus ("unix:/dir").
//
// Design: a bus is a directory. Every endpoint binds its own SOCK_DGRAM
// socket "<dir>/ep-<pid>-<n>" and keeps a table of peers: the other "ep-*"
// sockets in the directory, any number of them (files of other types are
// ignored). send() stats the directory once; when its mtime changed (an
// endpoint joined or left, or the "down" marker appeared or went) - or is so
// recent that a change in the same coarse-clock tick could hide behind it -
// the table is rebuilt from the directory. The 16-byte `struct can_frame`
// then goes to every peer with MSG_DONTWAIT: a peer whose socket is gone
// (ENOENT) or dead (ECONNREFUSED: its stale socket file is unlinked - never
// a file of another type) is dropped; a full peer queue (EAGAIN) drops that
// frame for that peer only (like a CAN node with a full receive FIFO).
// The file "<dir>/down" marks the whole bus down: send() then returns
// kBusDown (simulates ENETDOWN).
//
// Threads: the peer table belongs to the sending thread; receive() only
// reads the socket. No locks. Allocation only while rescanning the
// directory (opendir, the peer table growing), i.e. when endpoints join or
// leave, never per frame.
#include <dirent.h>
#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <vector>

#include "onboard/drivers/can/can_bus.hpp"
#include "onboard/drivers/can/linux_can.hpp"

namespace pecman::can_driver {
namespace {

// A directory mtime younger than this may hide a second change in the same
// coarse-clock tick: keep rescanning until it is older.
constexpr double kRecentSeconds = 0.05;

struct Peer {
  sockaddr_un addr{};
  socklen_t len = 0;
  bool same(const sockaddr_un& a, socklen_t l) const {
    return l == len && std::memcmp(addr.sun_path, a.sun_path, l - offsetof(sockaddr_un, sun_path)) == 0;
  }
};

std::atomic<unsigned> g_endpoint_counter{0};

// True for a socket file (not following a symlink): the only kind of file
// the bus sends to or removes.
bool isSocket(const char* path) {
  struct stat st;
  return ::lstat(path, &st) == 0 && S_ISSOCK(st.st_mode);
}

// True for a socket file nobody is bound to (connecting is refused).
bool staleSocket(const sockaddr_un& addr, socklen_t len) {
  if (!isSocket(addr.sun_path)) return false;
  const int probe = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (probe < 0) return false;
  const bool refused =
      ::connect(probe, reinterpret_cast<const sockaddr*>(&addr), len) < 0 && errno == ECONNREFUSED;
  ::close(probe);
  return refused;
}

core::Error sysError(const std::string& what, int e) {
  return core::makeError(what + ": " + std::strerror(e));
}

// mkdir -p with mode 0777 (minus umask).
bool makeDirs(const std::string& dir) {
  std::string cur;
  for (std::size_t i = 0; i <= dir.size(); ++i) {
    if (i == dir.size() || dir[i] == '/') {
      if (!cur.empty() && ::mkdir(cur.c_str(), 0777) < 0 && errno != EEXIST) return false;
    }
    if (i < dir.size()) cur.push_back(dir[i]);
  }
  struct stat st;
  return ::stat(dir.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

class UnixBus final : public CanBus {
 public:
  UnixBus(int fd, std::string dir, const sockaddr_un& self, socklen_t self_len)
      : fd_(fd), dir_(std::move(dir)), spec_("unix:" + dir_), self_(self), self_len_(self_len) {}

  ~UnixBus() override {
    ::unlink(self_.sun_path);
    ::close(fd_);
  }

  // Rebuilds the peer table and the down flag from the directory if it may
  // have changed since the last scan. Send thread (and openUnixBus) only.
  void refresh() {
    struct stat st;
    if (::stat(dir_.c_str(), &st) < 0) {
      bus_down_ = true;  // the bus directory is gone
      return;
    }
    timespec now;
    ::clock_gettime(CLOCK_REALTIME_COARSE, &now);
    const double age = static_cast<double>(now.tv_sec - st.st_mtim.tv_sec) +
                       1e-9 * static_cast<double>(now.tv_nsec - st.st_mtim.tv_nsec);
    const bool same = st.st_mtim.tv_sec == mtime_.tv_sec && st.st_mtim.tv_nsec == mtime_.tv_nsec;
    if (same && !(age < kRecentSeconds)) return;
    mtime_ = st.st_mtim;
    rescan();
  }

  void rescan() {
    DIR* d = ::opendir(dir_.c_str());
    if (d == nullptr) return;
    npeers_ = 0;
    bool down = false;
    while (const dirent* e = ::readdir(d)) {
      if (std::strcmp(e->d_name, "down") == 0) down = true;
      if (std::strncmp(e->d_name, "ep-", 3) != 0) continue;
      Peer p;
      p.addr.sun_family = AF_UNIX;
      const std::size_t dlen = dir_.size(), nlen = std::strlen(e->d_name);
      if (dlen + 1 + nlen >= sizeof p.addr.sun_path) continue;
      std::memcpy(p.addr.sun_path, dir_.data(), dlen);
      p.addr.sun_path[dlen] = '/';
      std::memcpy(p.addr.sun_path + dlen + 1, e->d_name, nlen + 1);
      p.len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + dlen + nlen + 2);
      if (p.same(self_, self_len_) || !isSocket(p.addr.sun_path)) continue;
      if (npeers_ == peers_.size()) peers_.push_back(p);
      peers_[npeers_++] = p;
    }
    ::closedir(d);
    bus_down_ = down;
  }

  SendStatus send(const can::CanFrame& f) override {
    refresh();
    if (bus_down_) {
      down_.store(true, std::memory_order_relaxed);
      last_errno_.store(ENETDOWN, std::memory_order_relaxed);
      return SendStatus::kBusDown;
    }
    down_.store(false, std::memory_order_relaxed);
    const ::can_frame raw = toLinux(f);
    for (std::size_t i = 0; i < npeers_;) {
      if (deliver(i, &raw, sizeof raw)) ++i;
    }
    tx_frames_.fetch_add(1, std::memory_order_relaxed);
    return SendStatus::kOk;
  }

  RecvStatus receive(can::CanFrame& out) override {
    for (int i = 0; i < 64; ++i) {
      alignas(::can_frame) unsigned char buf[64];
      const ssize_t n = ::recv(fd_, buf, sizeof buf, MSG_DONTWAIT);
      if (n < 0) {
        const int e = errno;
        if (e == EAGAIN || e == EWOULDBLOCK) return RecvStatus::kEmpty;
        if (e == EINTR) continue;
        last_errno_.store(e, std::memory_order_relaxed);
        return RecvStatus::kError;
      }
      if (n == 0) continue;  // zero-length datagrams carry nothing
      ::can_frame raw;
      if (n != static_cast<ssize_t>(sizeof raw)) {
        rx_ignored_.fetch_add(1, std::memory_order_relaxed);
        continue;
      }
      std::memcpy(&raw, buf, sizeof raw);
      if (const auto f = fromLinux(raw)) {
        out = *f;
        rx_frames_.fetch_add(1, std::memory_order_relaxed);
        return RecvStatus::kFrame;
      }
      rx_ignored_.fetch_add(1, std::memory_order_relaxed);
    }
    return RecvStatus::kEmpty;
  }

  int fd() const override { return fd_; }
  const std::string& spec() const override { return spec_; }

  BusHealth health() const override {
    BusHealth h;
    h.down = down_.load(std::memory_order_relaxed);
    h.tx_frames = tx_frames_.load(std::memory_order_relaxed);
    h.rx_frames = rx_frames_.load(std::memory_order_relaxed);
    h.tx_dropped = tx_dropped_.load(std::memory_order_relaxed);
    h.rx_ignored = rx_ignored_.load(std::memory_order_relaxed);
    h.last_errno = last_errno_.load(std::memory_order_relaxed);
    return h;
  }

 private:
  // Sends to peer i; returns false if the peer was removed (i now holds
  // another peer).
  bool deliver(std::size_t i, const void* data, std::size_t size) {
    const Peer& p = peers_[i];
    const ssize_t n = ::sendto(fd_, data, size, MSG_DONTWAIT | MSG_NOSIGNAL,
                               reinterpret_cast<const sockaddr*>(&p.addr), p.len);
    if (n >= 0) return true;
    const int e = errno;
    if (e == ECONNREFUSED || e == ENOENT || e == ENOTSOCK) {
      // A socket nobody is bound to: the stale file of a dead endpoint.
      if (e == ECONNREFUSED && isSocket(p.addr.sun_path)) ::unlink(p.addr.sun_path);
      peers_[i] = peers_[--npeers_];
      return false;
    }
    if (e == EAGAIN || e == EWOULDBLOCK || e == ENOBUFS) {
      tx_dropped_.fetch_add(1, std::memory_order_relaxed);
    } else {
      last_errno_.store(e, std::memory_order_relaxed);
    }
    return true;
  }

  int fd_;
  std::string dir_;
  std::string spec_;
  sockaddr_un self_;
  socklen_t self_len_;
  // Send-thread state.
  std::vector<Peer> peers_;  // [0, npeers_) in use; grows in rescan() only
  std::size_t npeers_ = 0;
  timespec mtime_{};
  bool bus_down_ = false;
  std::atomic<bool> down_{false};
  std::atomic<std::uint64_t> tx_frames_{0}, rx_frames_{0}, tx_dropped_{0}, rx_ignored_{0};
  std::atomic<int> last_errno_{0};
};

}  // namespace

core::Result<std::unique_ptr<CanBus>> openUnixBus(const std::string& dir_in) {
  std::string dir = dir_in;
  while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
  const std::string spec = "unix:" + dir;
  if (dir.empty()) return core::makeError(spec + ": expected a directory path after 'unix:'");
  if (!makeDirs(dir)) return sysError(spec + ": cannot create the bus directory", errno);
  const unsigned n = g_endpoint_counter.fetch_add(1);
  const std::string path = dir + "/ep-" + std::to_string(::getpid()) + "-" + std::to_string(n);
  sockaddr_un self{};
  self.sun_family = AF_UNIX;
  if (path.size() >= sizeof self.sun_path) {
    return core::makeError(spec + ": socket path '" + path + "' is longer than " +
                           std::to_string(sizeof self.sun_path - 1) +
                           " bytes; use a shorter directory");
  }
  std::memcpy(self.sun_path, path.c_str(), path.size() + 1);
  const auto len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + path.size() + 1);
  const int fd = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) return sysError(spec + ": socket(AF_UNIX, SOCK_DGRAM)", errno);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&self), len) < 0) {
    // A stale socket of an earlier process with the same pid: replace it
    // once. Anything else in the way (a live socket, a file, a symlink) stays.
    const int e = errno;
    if (e == EADDRINUSE && !staleSocket(self, len)) {
      ::close(fd);
      return core::makeError(
          spec + ": bind " + path +
          ": the name is taken by a file that is not a stale socket of this bus (left alone)");
    }
    if (e != EADDRINUSE || ::unlink(path.c_str()) < 0 ||
        ::bind(fd, reinterpret_cast<const sockaddr*>(&self), len) < 0) {
      const int e2 = e == EADDRINUSE ? errno : e;
      ::close(fd);
      return sysError(spec + ": bind " + path, e2);
    }
  }
  auto bus = std::make_unique<UnixBus>(fd, dir, self, len);
  bus->refresh();
  return std::unique_ptr<CanBus>(std::move(bus));
}

}  // namespace pecman::can_driver
