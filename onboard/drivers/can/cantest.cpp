// pecman-cantest: checks the SocketCAN driver on a real (v)can interface.
//
//   pecman-cantest [IFACE] [--down-test]
//
// Opens two endpoints on IFACE (default vcan0) through openCanBus, sends a
// table of frames of both profiles on one, waits for each on the other with
// epoll (1 s timeout), compares them, and checks that the sender does not
// receive its own frames. --down-test (root only) also sets the interface
// down with SIOCSIFFLAGS, expects send() to report kBusDown, and brings it
// up again. Prints "pecman-cantest OK" and exits 0 on success; exit codes
// 2 open, 3 send, 4 timeout, 5 mismatch, 6 own frame echoed, 7 down test,
// 8 usage. Not registered with ctest: this host has no CAN in its kernel;
// the HIL suite runs it in a VM with vcan.
#include <net/if.h>
#include <sys/epoll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "onboard/drivers/can/can_bus.hpp"
#include "shared/can/native_protocol.hpp"
#include "shared/can/odrive_cansimple.hpp"

namespace {

using pecman::can::CanFrame;
namespace cd = pecman::can_driver;
namespace native = pecman::can::native;
namespace odrive = pecman::can::odrive;

std::vector<CanFrame> testFrames() {
  std::vector<CanFrame> v;
  v.push_back(native::encode(native::EStop{true, 0, 0x0203}));
  v.push_back(native::encode(native::WheelCommand{1, 3.25, -1.5, 7, 1}));
  v.push_back(native::encode(native::Heartbeat{1, native::NodeState::kRunning,
                                               native::FaultCode::kNone, 9, 0}));
  v.push_back(native::encode(native::Encoder{1, -123456, 654321}));
  v.push_back(odrive::encode(odrive::SetInputVel{1, 2.5f, 0.0f}));
  v.push_back(odrive::encode(odrive::Estop{0}));  // dlc 0
  v.push_back(odrive::encode(odrive::Heartbeat{0, 0, odrive::AxisState::kClosedLoopControl, 0, true}));
  CanFrame ext = pecman::can::makeFrame(0x1ABCDE01, 3);
  ext.extended = true;
  ext.data = {1, 2, 3};
  v.push_back(ext);
  return v;
}

bool waitReadable(int epfd, int ms) {
  epoll_event ev;
  return ::epoll_wait(epfd, &ev, 1, ms) == 1;
}

bool setLinkUp(const std::string& ifname, bool up) {
  const int s = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (s < 0) return false;
  ifreq ifr;
  std::memset(&ifr, 0, sizeof ifr);
  std::strncpy(ifr.ifr_name, ifname.c_str(), IFNAMSIZ - 1);
  bool ok = ::ioctl(s, SIOCGIFFLAGS, &ifr) == 0;
  if (ok) {
    if (up) {
      ifr.ifr_flags = static_cast<short>(ifr.ifr_flags | IFF_UP);
    } else {
      ifr.ifr_flags = static_cast<short>(ifr.ifr_flags & ~IFF_UP);
    }
    ok = ::ioctl(s, SIOCSIFFLAGS, &ifr) == 0;
  }
  ::close(s);
  return ok;
}

int run(const std::string& ifname, bool down_test) {
  auto tx = cd::openCanBus("socketcan:" + ifname);
  auto rx = cd::openCanBus("socketcan:" + ifname);
  if (!tx || !rx) {
    std::fprintf(stderr, "pecman-cantest: %s\n", (!tx ? tx.error() : rx.error()).message.c_str());
    return 2;
  }
  const int epfd = ::epoll_create1(EPOLL_CLOEXEC);
  epoll_event ev{};
  ev.events = EPOLLIN;
  if (epfd < 0 || ::epoll_ctl(epfd, EPOLL_CTL_ADD, (*rx)->fd(), &ev) < 0) return 2;
  int i = 0;
  for (const CanFrame& f : testFrames()) {
    const auto st = (*tx)->send(f);
    if (st != cd::SendStatus::kOk) {
      std::fprintf(stderr, "pecman-cantest: send %s: %s\n", pecman::can::formatCandump(f).c_str(),
                   cd::toString(st));
      return 3;
    }
    CanFrame got;
    auto r = (*rx)->receive(got);
    if (r == cd::RecvStatus::kEmpty && waitReadable(epfd, 1000)) r = (*rx)->receive(got);
    if (r != cd::RecvStatus::kFrame) {
      std::fprintf(stderr, "pecman-cantest: frame %d (%s) not received: %s\n", i,
                   pecman::can::formatCandump(f).c_str(), cd::toString(r));
      return 4;
    }
    if (!(got == f)) {
      std::fprintf(stderr, "pecman-cantest: sent %s, received %s\n",
                   pecman::can::formatCandump(f).c_str(), pecman::can::formatCandump(got).c_str());
      return 5;
    }
    std::printf("pecman-cantest: %s ok\n", pecman::can::formatCandump(got).c_str());
    ++i;
  }
  CanFrame own;
  if ((*tx)->receive(own) == cd::RecvStatus::kFrame) {
    std::fprintf(stderr, "pecman-cantest: sender received its own frame\n");
    return 6;
  }
  if (down_test) {
    if (!setLinkUp(ifname, false)) {
      std::perror("pecman-cantest: SIOCSIFFLAGS down");
      return 7;
    }
    const auto st = (*tx)->send(testFrames()[0]);
    const bool down = (*tx)->health().down;
    setLinkUp(ifname, true);
    if (st != cd::SendStatus::kBusDown || !down) {
      std::fprintf(stderr, "pecman-cantest: send on a down interface gave '%s'\n", cd::toString(st));
      return 7;
    }
    std::printf("pecman-cantest: ENETDOWN -> bus down ok\n");
  }
  ::close(epfd);
  std::printf("pecman-cantest OK (%d frames on %s)\n", i, ifname.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string ifname = "vcan0";
  bool down_test = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--down-test") {
      down_test = true;
    } else if (!a.empty() && a[0] != '-') {
      ifname = a;
    } else {
      std::fprintf(stderr, "usage: pecman-cantest [IFACE] [--down-test]\n");
      return 8;
    }
  }
  return run(ifname, down_test);
}
