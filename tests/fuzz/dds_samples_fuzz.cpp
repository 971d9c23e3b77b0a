// Fuzz target dds_samples: every conversion the central server, the onboard
// client and pecman-world run on a RECEIVED DDS sample: msg::fromDds for each
// subscribed type, and the onboard's allocation-free converters (planFromDds,
// scanFromDds, poseFromDds, coordFromDds) behind them.
//
// Input: byte 0 = which message (mod 11), byte 1 bit 0 = small DecodeLimits
// (so the limit checks are reached cheaply), then the sample's fields as
// dds_sample_builder.hpp draws them.
// Properties: never crashes, throws or allocates past a slot's capacity; an
// accepted sample gives finite values within the limits, counts equal to the
// received sequence lengths, and an error's message names the message type.
#include <cmath>
#include <string>
#include <vector>

#include "onboard/app/convert.hpp"
#include "shared/msg/convert_fleet.hpp"
#include "shared/msg/convert_nav.hpp"
#include "shared/msg/convert_sensor.hpp"
#include "tests/fuzz/dds_sample_builder.hpp"
#include "tests/fuzz/fuzz_target.hpp"

namespace {

using namespace pecman;
using fuzz::fuzzCheck;
using fuzz::SampleBuilder;

constexpr const char* kFrame = "robot1/map";

bool finiteWithin(double v, double bound) { return std::isfinite(v) && std::abs(v) <= bound; }

template <class R>
void checkError(const R& r, const char* type) {
  if (!r) fuzzCheck(r.error().message.find(type) != std::string::npos, "error does not name the message type");
}

void pose(SampleBuilder& b, const msg::DecodeLimits& lim) {
  msg::Sample<msg::idl::PoseStamped> s;
  b.fill(*s);
  const auto r = msg::fromDds(*s, lim);
  checkError(r, "PoseStamped");
  if (r) {
    fuzzCheck(finiteWithin(r->value.x, lim.max_abs_coordinate) && finiteWithin(r->value.y, lim.max_abs_coordinate) &&
                  std::isfinite(r->value.yaw), "accepted pose not finite or beyond the limit");
    fuzzCheck(r->header.frame_id.size() <= lim.max_string_length, "frame_id longer than the limit");
  }
  const auto o = onboard::app::poseFromDds(*s, kFrame);
  if (o) fuzzCheck(std::isfinite(o->x) && std::isfinite(o->y) && std::isfinite(o->yaw), "onboard pose not finite");
}

void grid(SampleBuilder& b, const msg::DecodeLimits& lim) {
  msg::Sample<msg::idl::OccupancyGrid> s;
  b.fill(*s);
  const auto r = msg::fromDds(*s, lim);
  checkError(r, "OccupancyGrid");
  if (!r) return;
  const core::OccupancyGrid& g = r->value;
  fuzzCheck(g.data.size() == std::uint64_t{g.width} * g.height, "grid data size != width * height");
  fuzzCheck(g.data.size() <= lim.max_grid_cells, "grid above max_grid_cells");
  fuzzCheck(g.resolution >= lim.min_resolution && g.resolution <= lim.max_resolution, "resolution out of limits");
  fuzzCheck(std::isfinite(g.origin.x) && std::isfinite(g.origin.y) && std::isfinite(g.origin.yaw), "origin not finite");
  for (const std::int8_t v : g.data) fuzzCheck(v >= -1 && v <= 100, "cell outside -1..100");
}

void path(SampleBuilder& b, const msg::DecodeLimits& lim) {
  msg::Sample<msg::idl::Path> s;
  b.fill(*s);
  const auto r = msg::fromDds(*s, lim);
  checkError(r, "Path");
  if (r) {
    fuzzCheck(r->value.size() == s->poses._length, "path point count != poses length");
    for (const auto& p : r->value) fuzzCheck(finiteWithin(p.x(), lim.max_abs_coordinate) &&
                                                 finiteWithin(p.y(), lim.max_abs_coordinate), "path point not finite");
  }
  std::vector<core::Vec2> slot;
  slot.reserve(64);  // a small follower.path_capacity: longer plans must be refused
  const auto* before = slot.data();
  const auto o = onboard::app::planFromDds(*s, kFrame, slot);
  fuzzCheck(slot.data() == before && slot.capacity() == 64, "planFromDds reallocated the slot");
  if (o) fuzzCheck(slot.size() == s->poses._length, "onboard plan size != poses length");
}

void scan(SampleBuilder& b, const msg::DecodeLimits& lim) {
  msg::Sample<msg::idl::LaserScan> s;
  b.fill(*s);
  const auto r = msg::fromDds(*s, lim);
  checkError(r, "LaserScan");
  if (r) {
    fuzzCheck(r->value.ranges.size() == s->ranges._length, "scan size != ranges length");
    fuzzCheck(std::isfinite(r->value.angle_min) && std::isfinite(r->value.angle_increment), "scan angles not finite");
  }
  core::LaserScan slot;
  slot.ranges.reserve(128);
  const auto* before = slot.ranges.data();
  const auto o = onboard::app::scanFromDds(*s, kFrame, slot);
  fuzzCheck(slot.ranges.data() == before, "scanFromDds reallocated the slot");
  if (o) fuzzCheck(slot.ranges.size() == s->ranges._length, "onboard scan size != ranges length");
}

void obstacles(SampleBuilder& b, const msg::DecodeLimits& lim) {
  msg::Sample<msg::idl::ObstacleArray> s;
  b.fill(*s);
  const auto r = msg::fromDds(*s, lim);
  checkError(r, "ObstacleArray");
  if (!r) return;
  fuzzCheck(r->value.size() == s->obstacles._length, "obstacle count != sequence length");
  for (const auto& o : r->value) {
    fuzzCheck(core::isFinite(o.pos) && core::isFinite(o.vel) && std::isfinite(o.radius) && o.radius >= 0.0,
              "accepted obstacle not finite");
  }
}

void coord(SampleBuilder& b, const msg::DecodeLimits& lim) {
  msg::Sample<msg::idl::CoordCommand> s;
  b.fill(*s);
  const auto r = msg::fromDds(*s, lim);
  checkError(r, "CoordCommand");
  if (r) {
    fuzzCheck(static_cast<unsigned>(r->value.command.mode) <= 4, "coord mode out of range");
    fuzzCheck(std::isfinite(r->value.command.max_speed) && r->value.command.max_speed >= 0.0, "max_speed invalid");
  }
  const auto o = onboard::app::coordFromDds(*s, "robot1", kFrame);
  if (o) fuzzCheck(core::isFinite(o->target) && std::isfinite(o->max_speed), "onboard coord not finite");
}

void fleetMessages(SampleBuilder& b, const msg::DecodeLimits& lim, std::uint8_t which) {
  if (which == 0) {
    msg::Sample<msg::idl::Heartbeat> s;
    b.fill(*s);
    const auto r = msg::fromDds(*s, lim);
    checkError(r, "Heartbeat");
    if (r) fuzzCheck(static_cast<unsigned>(r->value.state) <= 3 && !r->value.sender.empty(), "heartbeat invalid");
  } else if (which == 1) {
    msg::Sample<msg::idl::EstopState> s;
    b.fill(*s);
    const auto r = msg::fromDds(*s, lim);
    checkError(r, "EstopState");
    if (r) fuzzCheck((r->value.reasons & ~msg::estop_reason::kAll) == 0, "estop reasons outside kAll");
  } else {
    msg::Sample<msg::idl::MapDelta> s;
    b.fill(*s);
    const auto r = msg::fromDds(*s, lim);
    checkError(r, "MapDelta");
    if (!r) return;
    fuzzCheck(r->value.walls.size() == s->walls._length, "wall count != sequence length");
    for (const auto& w : r->value.walls) fuzzCheck(core::isFinite(w.a) && core::isFinite(w.b), "wall not finite");
  }
}

void twistAndBool(SampleBuilder& b, const msg::DecodeLimits& lim, bool is_bool) {
  if (is_bool) {
    msg::Sample<msg::idl::Bool> s;
    s->data = b.in().boolean();
    fuzzCheck(msg::fromDds(*s) == s->data, "Bool does not read back");
    return;
  }
  msg::Sample<msg::idl::Twist> s;
  b.fill(*s);
  const auto r = msg::fromDds(*s, lim);
  checkError(r, "Twist");
  if (r) fuzzCheck(finiteWithin(r->v, lim.max_abs_speed) && finiteWithin(r->w, lim.max_abs_speed), "twist invalid");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::ByteReader in(data, size);
  const std::uint8_t which = in.u8() % 11;
  msg::DecodeLimits lim;
  if (in.boolean()) {
    lim.max_grid_cells = 256;
    lim.max_scan_ranges = 64;
    lim.max_path_poses = 64;
    lim.max_obstacles = 16;
    lim.max_walls = 64;
    lim.max_string_length = 16;
    lim.max_abs_coordinate = 100.0;
    lim.max_abs_speed = 2.0;
  }
  SampleBuilder b(in, 1100, 300);
  switch (which) {
    case 0: pose(b, lim); break;
    case 1: grid(b, lim); break;
    case 2: path(b, lim); break;
    case 3: scan(b, lim); break;
    case 4: obstacles(b, lim); break;
    case 5: coord(b, lim); break;
    case 6: case 7: case 8: fleetMessages(b, lim, static_cast<std::uint8_t>(which - 6)); break;
    default: twistAndBool(b, lim, which == 10); break;
  }
  return 0;
}
