#include "tests/fuzz/dds_sample_builder.hpp"

#include <cmath>

namespace pecman::fuzz {

void SampleBuilder::fill(msg::idl::OccupancyGrid& m) {
  header(m.header);
  m.info.map_load_time.sec = static_cast<std::int32_t>(in_.u32());
  m.info.map_load_time.nanosec = in_.u32() % 1000000000u;
  m.info.resolution = in_.real();
  const std::uint32_t n = count();
  // Mostly a consistent width x height = n; sometimes raw (mismatch, overflow).
  if ((in_.u8() & 3u) != 0) {
    const std::uint32_t w = 1 + in_.u8() % 32;
    m.info.width = w;
    m.info.height = n / w;
  } else {
    m.info.width = in_.u32();
    m.info.height = in_.u32();
  }
  pose(m.info.origin);
  auto* cells = msg::detail::ddsSequence(m.data, n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint8_t b = in_.u8();
    cells[i] = (b & 0x80u) != 0 ? static_cast<std::int8_t>(b) : static_cast<std::int8_t>(b % 102 - 1);
  }
}

void SampleBuilder::fill(msg::idl::Path& m) {
  header(m.header);
  const std::uint32_t n = count();
  auto* poses = msg::detail::ddsSequence(m.poses, n);
  for (std::uint32_t i = 0; i < n; ++i) {
    if ((in_.u8() & 1u) != 0) {
      header(poses[i].header);
    } else {
      poses[i].header.frame_id = msg::detail::ddsString("");
    }
    pose(poses[i].pose);
  }
}

void SampleBuilder::fill(msg::idl::LaserScan& m) {
  header(m.header);
  m.angle_min = in_.real();
  m.angle_max = in_.real();
  m.angle_increment = in_.real();
  m.time_increment = in_.real();
  m.scan_time = in_.real();
  m.range_min = in_.real();
  m.range_max = in_.real();
  const std::uint32_t n = count();
  auto* r = msg::detail::ddsSequence(m.ranges, n);
  for (std::uint32_t i = 0; i < n; ++i) r[i] = in_.real();
  const std::uint8_t k = in_.u8() % 3;  // intensities: none, as many, or a few
  const std::uint32_t ni = k == 0 ? 0 : k == 1 ? n : count();
  auto* it = msg::detail::ddsSequence(m.intensities, ni);
  for (std::uint32_t i = 0; i < ni; ++i) it[i] = in_.real();
}

void SampleBuilder::fill(msg::idl::ObstacleArray& m) {
  header(m.header);
  const std::uint32_t n = count();
  auto* o = msg::detail::ddsSequence(m.obstacles, n);
  for (std::uint32_t i = 0; i < n; ++i) {
    o[i].id = in_.u32();
    point(o[i].position);
    vector3(o[i].velocity);
    o[i].radius = in_.number();
  }
}

void SampleBuilder::fill(msg::idl::CoordCommand& m) {
  header(m.header);
  m.robot = name();
  m.mode = in_.u8();
  point(m.target);
  m.max_speed = in_.number();
  m.king = static_cast<std::int32_t>(in_.u32());
}

void SampleBuilder::fill(msg::idl::Heartbeat& m) {
  header(m.header);
  m.sender = name();
  m.seq = in_.u64();
  m.state = in_.u8();
}

void SampleBuilder::fill(msg::idl::EstopState& m) {
  header(m.header);
  m.active = in_.boolean();
  m.reasons = in_.u32();
  m.reason = name();
}

void SampleBuilder::fill(msg::idl::MapDelta& m) {
  header(m.header);
  m.source_robot = name();
  m.seq = in_.u64();
  const std::uint32_t n = count();
  auto* w = msg::detail::ddsSequence(m.walls, n);
  for (std::uint32_t i = 0; i < n; ++i) {
    w[i].x1 = in_.number();
    w[i].y1 = in_.number();
    w[i].x2 = in_.number();
    w[i].y2 = in_.number();
  }
}

}  // namespace pecman::fuzz
