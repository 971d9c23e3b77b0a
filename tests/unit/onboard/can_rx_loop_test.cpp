#include "onboard/drivers/can/can_rx_loop.hpp"

#include <gtest/gtest.h>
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

}  // namespace
}  // namespace pecman::can_driver
