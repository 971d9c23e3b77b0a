// Builds received-looking DDS samples (the idlc C structs) from fuzz bytes,
// with the guarantees Cyclone gives for a deserialised sample and nothing
// more: strings are NUL-terminated (any bytes, any length up to the cap,
// embedded NULs cut them short), sequences have _length == _maximum elements
// in a Cyclone-allocated buffer (NULL when empty), bools are 0 or 1. Every
// number is drawn by ByteReader::number() (NaN, inf, huge, raw bits, small).
// Memory belongs to the msg::Sample<T> the caller passes in.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#include "shared/msg/sample.hpp"
#include "shared/msg/types.hpp"
#include "tests/fuzz/byte_reader.hpp"

namespace pecman::fuzz {

class SampleBuilder {
 public:
  /// `max_string`, `max_elems`: caps for drawn strings and sequence lengths.
  SampleBuilder(ByteReader& in, std::size_t max_string, std::uint32_t max_elems)
      : in_(in), max_string_(max_string), max_elems_(max_elems) {}

  /// A name: one of the plausible ones (so frame checks can pass) or fuzz text.
  char* name() {
    switch (in_.u8() % 6) {
      case 0: return msg::detail::ddsString("robot1/map");
      case 1: return msg::detail::ddsString("map");
      case 2: return msg::detail::ddsString("robot1");
      case 3: return msg::detail::ddsString("");
      default: {
        const std::string s = in_.text(max_string_);
        return msg::detail::ddsString(std::string_view(s.c_str()));  // cut at the first NUL
      }
    }
  }
  void header(msg::idl::Header& h) {
    h.stamp.sec = static_cast<std::int32_t>(in_.u32());
    const std::uint32_t ns = in_.u32();
    h.stamp.nanosec = (in_.u8() & 1u) != 0 ? ns : ns % 1000000000u;
    h.frame_id = name();
  }
  void point(msg::idl::Point& p) {
    p.x = in_.number();
    p.y = in_.number();
    p.z = in_.number();
  }
  void vector3(msg::idl::Vector3& v) {
    v.x = in_.number();
    v.y = in_.number();
    v.z = in_.number();
  }
  void pose(msg::idl::Pose& p) {
    point(p.position);
    if ((in_.u8() & 1u) != 0) {  // a plausible unit quaternion about z
      const double yaw = in_.number();
      p.orientation = {0.0, 0.0, std::sin(yaw / 2), std::cos(yaw / 2)};
    } else {
      p.orientation = {in_.number(), in_.number(), in_.number(), in_.number()};
    }
  }
  std::uint32_t count() { return in_.u16() % (max_elems_ + 1); }

  void fill(msg::idl::PoseStamped& m) {
    header(m.header);
    pose(m.pose);
  }
  void fill(msg::idl::Twist& m) {
    vector3(m.linear);
    vector3(m.angular);
  }
  void fill(msg::idl::OccupancyGrid& m);
  void fill(msg::idl::Path& m);
  void fill(msg::idl::LaserScan& m);
  void fill(msg::idl::ObstacleArray& m);
  void fill(msg::idl::CoordCommand& m);
  void fill(msg::idl::Heartbeat& m);
  void fill(msg::idl::EstopState& m);
  void fill(msg::idl::MapDelta& m);

  ByteReader& in() { return in_; }

 private:
  ByteReader& in_;
  std::size_t max_string_;
  std::uint32_t max_elems_;
};

}  // namespace pecman::fuzz
