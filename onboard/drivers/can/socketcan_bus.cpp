// SocketCAN raw-socket driver.
//
// Design: one non-blocking CAN_RAW socket bound to the interface. The MTU is
// checked with SIOCGIFMTU (CAN_MTU or CANFD_MTU; only classic frames are
// used, CAN_RAW_FD_FRAMES stays off). Error frames are enabled with
// CAN_RAW_ERR_FILTER for bus-off, controller state and restarts; they update
// the health flags and are not returned as data. ENETDOWN on write or read
// marks the bus down; the next successful write clears it. Health fields are
// atomics so the receive thread and the sending thread may both update them.
#include <fcntl.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

#include "onboard/drivers/can/can_bus.hpp"
#include "onboard/drivers/can/linux_can.hpp"

namespace pecman::can_driver {
namespace {

class SocketCanBus final : public CanBus {
 public:
  SocketCanBus(int fd, std::string spec) : fd_(fd), spec_(std::move(spec)) {}
  ~SocketCanBus() override { ::close(fd_); }

  SendStatus send(const can::CanFrame& f) override {
    const ::can_frame raw = toLinux(f);
    const ssize_t n = ::write(fd_, &raw, sizeof raw);
    if (n == static_cast<ssize_t>(sizeof raw)) {
      down_.store(false, std::memory_order_relaxed);
      tx_frames_.fetch_add(1, std::memory_order_relaxed);
      return SendStatus::kOk;
    }
    const int e = n < 0 ? errno : EIO;
    last_errno_.store(e, std::memory_order_relaxed);
    if (e == ENETDOWN || e == ENXIO || e == ENODEV) {
      down_.store(true, std::memory_order_relaxed);
      return SendStatus::kBusDown;
    }
    if (e == ENOBUFS || e == EAGAIN) {
      tx_dropped_.fetch_add(1, std::memory_order_relaxed);
      return SendStatus::kQueueFull;
    }
    return SendStatus::kError;
  }

  RecvStatus receive(can::CanFrame& out) override {
    // Bounded: error frames are consumed here; give up after a burst of them.
    for (int i = 0; i < 64; ++i) {
      ::can_frame raw;
      const ssize_t n = ::read(fd_, &raw, sizeof raw);
      if (n < 0) {
        const int e = errno;
        if (e == EAGAIN || e == EWOULDBLOCK) return RecvStatus::kEmpty;
        if (e == EINTR) continue;
        last_errno_.store(e, std::memory_order_relaxed);
        if (e == ENETDOWN) {
          down_.store(true, std::memory_order_relaxed);
          return RecvStatus::kBusDown;
        }
        return RecvStatus::kError;
      }
      if (n != static_cast<ssize_t>(sizeof raw)) {
        rx_ignored_.fetch_add(1, std::memory_order_relaxed);
        continue;
      }
      if ((raw.can_id & CAN_ERR_FLAG) != 0) {
        onErrorFrame(raw);
        continue;
      }
      if (const auto f = fromLinux(raw)) {
        out = *f;
        rx_frames_.fetch_add(1, std::memory_order_relaxed);
        return RecvStatus::kFrame;
      }
      rx_ignored_.fetch_add(1, std::memory_order_relaxed);  // RTR
    }
    return RecvStatus::kEmpty;
  }

  int fd() const override { return fd_; }
  const std::string& spec() const override { return spec_; }

  BusHealth health() const override {
    BusHealth h;
    h.down = down_.load(std::memory_order_relaxed);
    h.bus_off = bus_off_.load(std::memory_order_relaxed);
    h.error_passive = passive_.load(std::memory_order_relaxed);
    h.tx_frames = tx_frames_.load(std::memory_order_relaxed);
    h.rx_frames = rx_frames_.load(std::memory_order_relaxed);
    h.tx_dropped = tx_dropped_.load(std::memory_order_relaxed);
    h.rx_ignored = rx_ignored_.load(std::memory_order_relaxed);
    h.error_frames = error_frames_.load(std::memory_order_relaxed);
    h.last_errno = last_errno_.load(std::memory_order_relaxed);
    return h;
  }

 private:
  void onErrorFrame(const ::can_frame& raw) {
    error_frames_.fetch_add(1, std::memory_order_relaxed);
    if ((raw.can_id & CAN_ERR_BUSOFF) != 0) bus_off_.store(true, std::memory_order_relaxed);
    if ((raw.can_id & CAN_ERR_RESTARTED) != 0) {
      bus_off_.store(false, std::memory_order_relaxed);
      passive_.store(false, std::memory_order_relaxed);
    }
    if ((raw.can_id & CAN_ERR_CRTL) != 0 && raw.can_dlc >= 2) {
      const std::uint8_t c = raw.data[1];
      if ((c & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) != 0) {
        passive_.store(true, std::memory_order_relaxed);
      }
#ifdef CAN_ERR_CRTL_ACTIVE
      if ((c & CAN_ERR_CRTL_ACTIVE) != 0) passive_.store(false, std::memory_order_relaxed);
#endif
    }
  }

  int fd_;
  std::string spec_;
  std::atomic<bool> down_{false}, bus_off_{false}, passive_{false};
  std::atomic<std::uint64_t> tx_frames_{0}, rx_frames_{0}, tx_dropped_{0}, rx_ignored_{0},
      error_frames_{0};
  std::atomic<int> last_errno_{0};
};

core::Error sysError(const std::string& what, int e) {
  return core::makeError(what + ": " + std::strerror(e));
}

}  // namespace

core::Result<std::unique_ptr<CanBus>> openSocketCan(const std::string& ifname) {
  const std::string spec = "socketcan:" + ifname;
  if (ifname.empty() || ifname.size() >= IFNAMSIZ) {
    return core::makeError(spec + ": interface name must have 1.." + std::to_string(IFNAMSIZ - 1) +
                           " characters");
  }
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    const int e = errno;
    if (e == EAFNOSUPPORT) {
      return core::makeError(spec +
                             ": this kernel has no SocketCAN (socket(PF_CAN) gave EAFNOSUPPORT); "
                             "use a 'unix:/path/to/bus' transport instead");
    }
    return sysError(spec + ": socket(PF_CAN, SOCK_RAW, CAN_RAW)", e);
  }
  const auto fail = [&](const std::string& what) {
    const int e = errno;
    ::close(fd);
    return core::Result<std::unique_ptr<CanBus>>(sysError(spec + ": " + what, e));
  };
  ifreq ifr;
  std::memset(&ifr, 0, sizeof ifr);
  std::memcpy(ifr.ifr_name, ifname.data(), ifname.size());
  if (::ioctl(fd, SIOCGIFINDEX, &ifr) < 0) return fail("no such CAN interface (SIOCGIFINDEX)");
  const int ifindex = ifr.ifr_ifindex;
  if (::ioctl(fd, SIOCGIFMTU, &ifr) < 0) return fail("SIOCGIFMTU");
  if (ifr.ifr_mtu != static_cast<int>(CAN_MTU) && ifr.ifr_mtu != static_cast<int>(CANFD_MTU)) {
    ::close(fd);
    return core::makeError(spec + ": MTU " + std::to_string(ifr.ifr_mtu) +
                           " is not a CAN interface (expected " + std::to_string(CAN_MTU) + " or " +
                           std::to_string(CANFD_MTU) + ")");
  }
  const can_err_mask_t err_mask = CAN_ERR_BUSOFF | CAN_ERR_CRTL | CAN_ERR_RESTARTED |
                                  CAN_ERR_TX_TIMEOUT;
  if (::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask) < 0) {
    return fail("setsockopt(CAN_RAW_ERR_FILTER)");
  }
  sockaddr_can addr;
  std::memset(&addr, 0, sizeof addr);
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifindex;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) return fail("bind");
  return std::unique_ptr<CanBus>(std::make_unique<SocketCanBus>(fd, spec));
}

}  // namespace pecman::can_driver
