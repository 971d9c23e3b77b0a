#include "shared/can/decode_any.hpp"

#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "shared/core/rng.hpp"

namespace pecman::can {
namespace {

template <class T>
bool holds(const Decoded& d) {
  return std::holds_alternative<T>(d);
}

TEST(DecodeAny, ClassifiesEachProfile) {
  EXPECT_TRUE(holds<native::EStop>(decodeAny(native::encode(native::EStop{}), Profile::kNative)));
  EXPECT_TRUE(holds<native::Heartbeat>(
      decodeAny(native::encode(native::Heartbeat{}), Profile::kNative)));
  // The same id means different things in the two profiles.
  const CanFrame hb = odrive::encode(odrive::Heartbeat{});  // id 0x001, dlc 8
  EXPECT_TRUE(holds<odrive::Heartbeat>(decodeAny(hb, Profile::kODrive)));
  EXPECT_TRUE(holds<Malformed>(decodeAny(hb, Profile::kNative)));
  EXPECT_TRUE(holds<Unknown>(decodeAny(makeFrame(0x7FF, 0), Profile::kNative)));
  EXPECT_TRUE(holds<Unknown>(decodeAny(makeFrame(0x1F, 0), Profile::kODrive)));
}

TEST(DecodeAny, BadDlcAndIdsAreMalformedNotUb) {
  CanFrame f = native::encode(native::EStop{});
  f.dlc = 200;
  EXPECT_TRUE(holds<Malformed>(decodeAny(f, Profile::kNative)));
  f.dlc = 4;
  f.id = 0x800;  // not 11-bit
  EXPECT_TRUE(holds<Malformed>(decodeAny(f, Profile::kODrive)));
  f.extended = true;
  EXPECT_TRUE(holds<Unknown>(decodeAny(f, Profile::kNative)));
}

// Every standard id, dlc 0..15, random payloads: decoding is total and a
// frame that decodes to a message re-encodes to exactly the same frame for
// the integer-only messages (lossless ones).
TEST(DecodeAny, TotalOverAllIdsAndDlcs) {
  core::Rng rng(7);
  std::array<int, std::variant_size_v<Decoded>> seen{};
  for (Profile p : {Profile::kNative, Profile::kODrive}) {
    for (std::uint32_t id = 0; id <= kMaxStandardId; ++id) {
      for (std::uint8_t dlc = 0; dlc < 16; ++dlc) {
        CanFrame f;
        f.id = id;
        f.dlc = dlc;
        for (auto& b : f.data) b = static_cast<std::uint8_t>(rng.next());
        const Decoded d = decodeAny(f, p);
        ++seen[d.index()];
        if (dlc > 8) {
          EXPECT_TRUE(holds<Malformed>(d));
        }
        if (const auto* m = std::get_if<native::Encoder>(&d)) {
          EXPECT_EQ(native::encode(*m), f);
        }
        if (const auto* m = std::get_if<odrive::SetInputVel>(&d)) {
          EXPECT_EQ(odrive::encode(*m), f);
        }
      }
    }
  }
  for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_GT(seen[i], 0) << "alternative " << i;
}

TEST(DecodeAny, BytesEntryAcceptsAnyLength) {
  EXPECT_EQ(decodeAnyBytes(nullptr, 0), decodeAny(CanFrame{}, Profile::kNative).index());
  std::vector<std::uint8_t> buf(64, 0xFF);
  for (std::size_t n = 0; n <= buf.size(); ++n) {
    EXPECT_LT(decodeAnyBytes(buf.data(), n), std::variant_size_v<Decoded>);
  }
  // profile byte 0 (native), id 0x001, dlc 4 -> EStop
  const std::uint8_t estop[] = {0, 0x01, 0, 0, 0, 4, 1, 0, 0, 0};
  EXPECT_EQ(decodeAnyBytes(estop, sizeof estop), Decoded(native::EStop{}).index());
}

TEST(DecodeAny, ProfileNames) {
  EXPECT_EQ(*parseProfile("odrive"), Profile::kODrive);
  EXPECT_EQ(*parseProfile("pecman"), Profile::kNative);
  const auto bad = parseProfile("vesc");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("vesc"), std::string::npos);
}

}  // namespace
}  // namespace pecman::can
