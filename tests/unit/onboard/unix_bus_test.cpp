#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "onboard/drivers/can/can_bus.hpp"
#include "onboard/drivers/can/linux_can.hpp"
#include "shared/can/native_protocol.hpp"

namespace pecman::can_driver {
namespace {

class UnixBusTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/pecman-bus-XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    root_ = tmpl;
    dir_ = root_ + "/bus";
  }
  void TearDown() override {
    const std::string cmd = "rm -rf '" + root_ + "'";
    EXPECT_EQ(std::system(cmd.c_str()), 0);
  }
  std::unique_ptr<CanBus> open() {
    auto r = openCanBus("unix:" + dir_);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
    return r.ok() ? std::move(r.value()) : nullptr;
  }
  // Waits up to 1 s for a frame.
  static RecvStatus recv(CanBus& b, can::CanFrame& f) {
    for (int i = 0; i < 2; ++i) {
      const RecvStatus s = b.receive(f);
      if (s != RecvStatus::kEmpty) return s;
      pollfd p{b.fd(), POLLIN, 0};
      ::poll(&p, 1, 1000);
    }
    return b.receive(f);
  }
  std::string root_, dir_;
};

TEST_F(UnixBusTest, TwoEndpointsExchangeFramesBothWays) {
  auto a = open();
  auto b = open();
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->spec(), "unix:" + dir_);
  const can::CanFrame f = can::native::encode(can::native::WheelCommand{1, 2.0, -2.0, 5, 1});
  ASSERT_EQ(b->send(f), SendStatus::kOk);
  can::CanFrame got;
  ASSERT_EQ(recv(*a, got), RecvStatus::kFrame);
  EXPECT_EQ(got, f);
  can::CanFrame ext = can::makeFrame(0x1234567, 2);
  ext.extended = true;
  ext.data = {0xAB, 0xCD};
  ASSERT_EQ(a->send(ext), SendStatus::kOk);
  ASSERT_EQ(recv(*b, got), RecvStatus::kFrame);
  EXPECT_EQ(got, ext);
  // Nobody receives their own frames.
  EXPECT_EQ(a->receive(got), RecvStatus::kEmpty);
  EXPECT_EQ(b->receive(got), RecvStatus::kEmpty);
  EXPECT_EQ(a->health().tx_frames, 1u);
  EXPECT_EQ(a->health().rx_frames, 1u);
}

TEST_F(UnixBusTest, BusOfThreeEveryoneSeesEveryoneElse) {
  std::vector<std::unique_ptr<CanBus>> ep;
  for (int i = 0; i < 3; ++i) ep.push_back(open());
  can::CanFrame got;
  for (int s = 0; s < 3; ++s) {
    const can::CanFrame f = can::native::encode(
        can::native::Heartbeat{static_cast<std::uint8_t>(s + 1), can::native::NodeState::kIdle,
                               can::native::FaultCode::kNone, static_cast<std::uint8_t>(s), 0});
    ASSERT_EQ(ep[s]->send(f), SendStatus::kOk);
    for (int r = 0; r < 3; ++r) {
      if (r == s) continue;
      ASSERT_EQ(recv(*ep[r], got), RecvStatus::kFrame) << "sender " << s << " receiver " << r;
      EXPECT_EQ(got, f);
    }
  }
  for (auto& e : ep) EXPECT_EQ(e->receive(got), RecvStatus::kEmpty);
}

TEST_F(UnixBusTest, LeaverIsDroppedAndLateJoinerIsFound) {
  auto a = open();
  auto b = open();
  can::CanFrame got;
  EXPECT_EQ(a->send(can::makeFrame(0x0F, 0)), SendStatus::kOk);
  ASSERT_EQ(recv(*b, got), RecvStatus::kFrame);
  b.reset();  // b leaves (socket unlinked)
  EXPECT_EQ(a->send(can::makeFrame(0x10, 0)), SendStatus::kOk);
  auto c = open();  // joins after a's last scan
  ASSERT_EQ(a->send(can::makeFrame(0x11, 1)), SendStatus::kOk);
  ASSERT_EQ(recv(*c, got), RecvStatus::kFrame);
  EXPECT_EQ(got.id, 0x11u);
  EXPECT_EQ(a->health().tx_dropped, 0u);
}

TEST_F(UnixBusTest, DownMarkerFileMeansBusDown) {
  auto a = open();
  auto b = open();
  { std::ofstream(dir_ + "/down") << "1"; }
  EXPECT_EQ(a->send(can::makeFrame(0x10, 0)), SendStatus::kBusDown);
  EXPECT_TRUE(a->health().down);
  ASSERT_EQ(::unlink((dir_ + "/down").c_str()), 0);
  EXPECT_EQ(a->send(can::makeFrame(0x10, 0)), SendStatus::kOk);
  EXPECT_FALSE(a->health().down);
}

TEST_F(UnixBusTest, SendAndReceiveFromTwoThreads) {
  auto a = open();
  auto b = open();
  constexpr int kN = 2000;
  std::thread rx([&] {
    int seen = 0;
    can::CanFrame f;
    while (seen < kN) {
      if (recv(*b, f) != RecvStatus::kFrame) break;
      EXPECT_EQ(can::getU16(f, 0), seen);
      ++seen;
    }
    EXPECT_EQ(seen, kN);
  });
  for (int i = 0; i < kN; ++i) {
    can::CanFrame f = can::makeFrame(0x100, 2);
    can::putU16(f, 0, static_cast<std::uint16_t>(i));
    while (true) {
      const auto before = a->health().tx_dropped;
      ASSERT_EQ(a->send(f), SendStatus::kOk);
      if (a->health().tx_dropped == before) break;
      std::this_thread::yield();  // b's queue was full: resend this one
    }
  }
  rx.join();
}

TEST_F(UnixBusTest, StaleSocketOfADeadProcessIsRemoved) {
  auto a = open();
  // A socket file nobody listens on (a crashed endpoint).
  const std::string stale = dir_ + "/ep-999999-0";
  {
    const int s = ::socket(AF_UNIX, SOCK_DGRAM, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::snprintf(addr.sun_path, sizeof addr.sun_path, "%s", stale.c_str());
    ASSERT_EQ(::bind(s, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
    ::close(s);  // file stays, nobody bound: ECONNREFUSED
  }
  struct stat st;
  ASSERT_EQ(::stat(stale.c_str(), &st), 0);
  EXPECT_EQ(a->send(can::makeFrame(0x10, 0)), SendStatus::kOk);
  EXPECT_NE(::stat(stale.c_str(), &st), 0);  // unlinked
}

TEST_F(UnixBusTest, FilesThatAreNotSocketsAreNeverTouched) {
  auto a = open();
  ASSERT_TRUE(a);
  const std::string file = dir_ + "/ep-notes.txt", link = dir_ + "/ep-link",
                    target = root_ + "/precious";
  std::ofstream(file) << "keep me\n";
  std::ofstream(target) << "keep me too\n";
  ASSERT_EQ(::symlink(target.c_str(), link.c_str()), 0);
  ::utimensat(AT_FDCWD, dir_.c_str(), nullptr, 0);  // make sure the next send rescans
  EXPECT_EQ(a->send(can::makeFrame(0x10, 0)), SendStatus::kOk);
  EXPECT_EQ(a->send(can::makeFrame(0x11, 0)), SendStatus::kOk);
  struct stat st;
  EXPECT_EQ(::lstat(file.c_str(), &st), 0) << "regular file deleted";
  EXPECT_EQ(::lstat(link.c_str(), &st), 0) << "symlink deleted";
  EXPECT_EQ(::stat(target.c_str(), &st), 0);
  // Nor one in the way of a new endpoint's own name: bind fails and says so.
  const std::string own = dir_ + "/ep-" + std::to_string(::getpid()) + "-";
  constexpr int kNames = 1024;  // more than this process opens endpoints
  for (int n = 0; n < kNames; ++n) std::ofstream(own + std::to_string(n)) << "x";
  auto r = openCanBus("unix:" + dir_);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("not a stale socket"), std::string::npos) << r.error().message;
  for (int n = 0; n < kNames; ++n)
    ASSERT_EQ(::lstat((own + std::to_string(n)).c_str(), &st), 0) << n;
}

TEST_F(UnixBusTest, MoreThan32PeersAllReceive) {
  std::vector<std::unique_ptr<CanBus>> ep;
  for (int i = 0; i < 41; ++i) {
    ep.push_back(open());
    ASSERT_TRUE(ep.back());
  }
  const can::CanFrame f = can::makeFrame(0x42, 0);
  ASSERT_EQ(ep[0]->send(f), SendStatus::kOk);
  can::CanFrame got;
  for (int i = 1; i < 41; ++i) {
    ASSERT_EQ(recv(*ep[static_cast<std::size_t>(i)], got), RecvStatus::kFrame) << "endpoint " << i;
    EXPECT_EQ(got, f);
  }
}

TEST(CanBusSpec, BadSpecsAreExplained) {
  auto r = openCanBus("vcan0");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("socketcan:<interface>"), std::string::npos);
  auto u = openCanBus("unix:");
  EXPECT_FALSE(u.ok());
  auto s = openCanBus("socketcan:");
  EXPECT_FALSE(s.ok());
}

TEST(LinuxCan, ConversionRoundTripAndErrorFrames) {
  can::CanFrame f = can::makeFrame(0x7FF, 8);
  for (std::uint8_t i = 0; i < 8; ++i) f.data[i] = i;
  EXPECT_EQ(*fromLinux(toLinux(f)), f);
  f.extended = true;
  f.id = 0x1FFFFFFF;
  EXPECT_EQ(*fromLinux(toLinux(f)), f);
  ::can_frame err = toLinux(f);
  err.can_id |= CAN_ERR_FLAG;
  EXPECT_FALSE(fromLinux(err).has_value());
  can::CanFrame big = can::makeFrame(0x1, 15);
  EXPECT_EQ(toLinux(big).can_dlc, 8);
}

}  // namespace
}  // namespace pecman::can_driver
