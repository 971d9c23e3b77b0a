#include "onboard/drivers/can/can_rx_loop.hpp"

#include <gtest/gtest.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <cstdlib>
#include <thread>

namespace pecman::can_driver {
namespace {

TEST(CanRxLoop, ReceiveThreadFeedsTheRingUntilStopped) {
  char tmpl[] = "/tmp/pecman-rx-XXXXXX";
  ASSERT_NE(::mkdtemp(tmpl), nullptr);
  struct Cleanup {
    std::string root;
    ~Cleanup() { (void)std::system(("rm -rf '" + root + "'").c_str()); }
  } cleanup{tmpl};
  const std::string dir = std::string(tmpl) + "/bus";
  auto rx_bus = openCanBus("unix:" + dir);
  auto tx_bus = openCanBus("unix:" + dir);
  ASSERT_TRUE(rx_bus.ok() && tx_bus.ok());
  RxRing ring;
  auto loop = CanRxLoop::create(**rx_bus, ring);
  ASSERT_TRUE(loop.ok()) << loop.error().message;
  bool ok = false;
  std::thread th([&] { ok = (*loop)->run(); });
  constexpr int kN = 500;
  int got = 0;
  double last_t = 0.0;
  for (int i = 0; i < kN; ++i) {
    can::CanFrame f = can::makeFrame(0x180, 2);
    can::putU16(f, 0, static_cast<std::uint16_t>(i));
    // The receiver's socket queue is short (net.unix.max_dgram_qlen): on a
    // drop, wait for the receive thread and send the frame again.
    while (true) {
      const auto before = (*tx_bus)->health().tx_dropped;
      ASSERT_EQ((*tx_bus)->send(f), SendStatus::kOk);
      if ((*tx_bus)->health().tx_dropped == before) break;
      std::this_thread::yield();
    }
    TimedFrame tf;
    while (ring.tryPop(tf)) {  // the control loop side
      EXPECT_EQ(can::getU16(tf.frame, 0), got);
      EXPECT_GE(tf.t, last_t);
      last_t = tf.t;
      ++got;
    }
  }
  const double deadline = monotonicSeconds() + 2.0;
  while (got < kN && monotonicSeconds() < deadline) {
    TimedFrame tf;
    if (ring.tryPop(tf)) {
      EXPECT_EQ(can::getU16(tf.frame, 0), got);
      ++got;
    } else {
      std::this_thread::yield();
    }
  }
  (*loop)->stop();
  th.join();
  EXPECT_TRUE(ok);
  EXPECT_EQ(got, kN);
  EXPECT_EQ((*loop)->received(), static_cast<std::uint64_t>(kN));
  EXPECT_EQ((*loop)->dropped(), 0u);
  EXPECT_LE(last_t, monotonicSeconds());
}

// Frames the predicate marks urgent write the wake eventfd (after the push);
// others do not.
TEST(CanRxLoop, UrgentFramesWakeTheConsumer) {
  char tmpl[] = "/tmp/pecman-rx-XXXXXX";
  ASSERT_NE(::mkdtemp(tmpl), nullptr);
  struct Cleanup {
    std::string root;
    int fd;
    ~Cleanup() {
      ::close(fd);
      (void)std::system(("rm -rf '" + root + "'").c_str());
    }
  } cleanup{tmpl, ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)};
  ASSERT_GE(cleanup.fd, 0);
  const std::string dir = std::string(tmpl) + "/bus";
  auto rx_bus = openCanBus("unix:" + dir);
  auto tx_bus = openCanBus("unix:" + dir);
  ASSERT_TRUE(rx_bus.ok() && tx_bus.ok());
  RxRing ring;
  const auto urgent = [](const can::CanFrame& f) { return f.id == 0x001; };
  auto loop = CanRxLoop::create(**rx_bus, ring, RxWake{cleanup.fd, +urgent});
  ASSERT_TRUE(loop.ok()) << loop.error().message;
  std::thread th([&] { (void)(*loop)->run(); });
  const auto popWithin = [&](double s, TimedFrame& tf) {
    const double end = monotonicSeconds() + s;
    while (monotonicSeconds() < end) {
      if (ring.tryPop(tf)) return true;
      std::this_thread::yield();
    }
    return false;
  };
  std::uint64_t v = 0;
  TimedFrame tf;
  ASSERT_EQ((*tx_bus)->send(can::makeFrame(0x180, 8)), SendStatus::kOk);
  ASSERT_TRUE(popWithin(2.0, tf));
  EXPECT_LT(::read(cleanup.fd, &v, sizeof v), 0) << "woken for a non-urgent frame";
  ASSERT_EQ((*tx_bus)->send(can::makeFrame(0x001, 4)), SendStatus::kOk);
  ASSERT_TRUE(popWithin(2.0, tf));
  EXPECT_EQ(tf.frame.id, 0x001u);
  // The write follows the push: poll the eventfd for a moment.
  pollfd pfd{cleanup.fd, POLLIN, 0};
  ASSERT_EQ(::poll(&pfd, 1, 2000), 1);
  ASSERT_EQ(::read(cleanup.fd, &v, sizeof v), static_cast<ssize_t>(sizeof v));
  EXPECT_EQ(v, 1u);
  EXPECT_EQ((*loop)->wakeups(), 1u);
  (*loop)->stop();
  th.join();
}

}  // namespace
}  // namespace pecman::can_driver
