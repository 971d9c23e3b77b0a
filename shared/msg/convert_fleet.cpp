// Each message has one validator over the wire struct, used by both
// directions: fromDds validates and then copies; to*Msg fills the sample and
// then validates it with the default DecodeLimits, so we never publish what we
// would reject ourselves.
#include "shared/msg/convert_fleet.hpp"

#include <cmath>
#include <string>

namespace pecman::msg {

using detail::checkCount;
using detail::checkFinite;
using detail::fieldError;
using detail::num;

static_assert(pecman_msgs_msg_dds__CoordCommand_Constants_FOLLOW == static_cast<int>(core::CoordMode::kFollow));
static_assert(pecman_msgs_msg_dds__CoordCommand_Constants_KING == static_cast<int>(core::CoordMode::kKing));
static_assert(pecman_msgs_msg_dds__CoordCommand_Constants_FLEE == static_cast<int>(core::CoordMode::kFlee));
static_assert(pecman_msgs_msg_dds__CoordCommand_Constants_PUSHED == static_cast<int>(core::CoordMode::kPushed));
static_assert(pecman_msgs_msg_dds__CoordCommand_Constants_HOLD == static_cast<int>(core::CoordMode::kHold));
static_assert(pecman_msgs_msg_dds__Heartbeat_Constants_STATE_OK == static_cast<int>(HeartbeatState::kOk));
static_assert(pecman_msgs_msg_dds__Heartbeat_Constants_STATE_DEGRADED == static_cast<int>(HeartbeatState::kDegraded));
static_assert(pecman_msgs_msg_dds__Heartbeat_Constants_STATE_ESTOP == static_cast<int>(HeartbeatState::kEstop));
static_assert(pecman_msgs_msg_dds__Heartbeat_Constants_STATE_SHUTTING_DOWN == static_cast<int>(HeartbeatState::kShuttingDown));
static_assert(pecman_msgs_msg_dds__EstopState_Constants_REASON_PLAN_STALE == estop_reason::kPlanStale);
static_assert(pecman_msgs_msg_dds__EstopState_Constants_REASON_CENTRAL_LOST == estop_reason::kCentralLost);
static_assert(pecman_msgs_msg_dds__EstopState_Constants_REASON_POSE_STALE == estop_reason::kPoseStale);
static_assert(pecman_msgs_msg_dds__EstopState_Constants_REASON_OBSTACLE_IN_ZONE == estop_reason::kObstacleInZone);
static_assert(pecman_msgs_msg_dds__EstopState_Constants_REASON_SCAN_IN_ZONE == estop_reason::kScanInZone);
static_assert(pecman_msgs_msg_dds__EstopState_Constants_REASON_MOTOR_LOST == estop_reason::kMotorLost);
static_assert(pecman_msgs_msg_dds__EstopState_Constants_REASON_MOTOR_FAULT == estop_reason::kMotorFault);
static_assert(pecman_msgs_msg_dds__EstopState_Constants_REASON_BUS_DOWN == estop_reason::kBusDown);
static_assert(pecman_msgs_msg_dds__EstopState_Constants_REASON_BUS_OFF == estop_reason::kBusOff);
static_assert(pecman_msgs_msg_dds__EstopState_Constants_REASON_EXTERNAL == estop_reason::kExternal);
static_assert(estop_reason::kAll == 1023u);

namespace {

constexpr const char* kObstacles = "ObstacleArray";
constexpr const char* kCoord = "CoordCommand";
constexpr const char* kHeartbeat = "Heartbeat";
constexpr const char* kEstop = "EstopState";
constexpr const char* kDelta = "MapDelta";

Result<void> checkXY(double x, double y, double bound, const char* msg, const std::string& field) {
  if (auto r = checkFinite(x, bound, msg, field + ".x"); !r) return r;
  return checkFinite(y, bound, msg, field + ".y");
}

Result<void> checkNonEmpty(const char* s, const char* msg, const char* field) {
  if (detail::view(s).empty()) return fieldError(msg, std::string(field) + " is empty");
  return {};
}

template <class Seq>
Result<void> checkSeq(const Seq& seq, std::size_t max, const char* msg, const char* field) {
  if (auto r = checkCount(seq._length, max, msg, field); !r) return r;
  if (seq._length > 0 && seq._buffer == nullptr) return fieldError(msg, std::string(field) + " buffer is null");
  return {};
}

Result<void> validate(const idl::ObstacleArray& m, const DecodeLimits& lim) {
  if (auto r = checkSeq(m.obstacles, lim.max_obstacles, kObstacles, "obstacles"); !r) return r;
  for (std::uint32_t i = 0; i < m.obstacles._length; ++i) {
    const idl::Obstacle& o = m.obstacles._buffer[i];
    const std::string f = "obstacles[" + std::to_string(i) + "]";
    if (auto r = checkXY(o.position.x, o.position.y, lim.max_abs_coordinate, kObstacles, f + ".position"); !r) return r;
    if (auto r = checkXY(o.velocity.x, o.velocity.y, lim.max_abs_speed, kObstacles, f + ".velocity"); !r) return r;
    if (auto r = checkFinite(o.radius, lim.max_abs_coordinate, kObstacles, f + ".radius"); !r) return r;
    if (o.radius < 0.0) return fieldError(kObstacles, f + ".radius = " + num(o.radius) + " (must be >= 0)");
  }
  return {};
}

Result<void> validate(const idl::CoordCommand& m, const DecodeLimits& lim) {
  if (auto r = checkNonEmpty(m.robot, kCoord, "robot"); !r) return r;
  if (m.mode > pecman_msgs_msg_dds__CoordCommand_Constants_HOLD) {
    return fieldError(kCoord, "mode = " + std::to_string(m.mode) + " (must be FOLLOW=0..HOLD=4)");
  }
  if (auto r = checkXY(m.target.x, m.target.y, lim.max_abs_coordinate, kCoord, "target"); !r) return r;
  if (auto r = checkFinite(m.max_speed, lim.max_abs_speed, kCoord, "max_speed"); !r) return r;
  if (m.max_speed < 0.0) return fieldError(kCoord, "max_speed = " + num(m.max_speed) + " (must be >= 0)");
  if (m.king < -1) return fieldError(kCoord, "king = " + std::to_string(m.king) + " (must be >= -1)");
  return {};
}

Result<void> validate(const idl::Heartbeat& m, const DecodeLimits&) {
  if (auto r = checkNonEmpty(m.sender, kHeartbeat, "sender"); !r) return r;
  if (m.state > pecman_msgs_msg_dds__Heartbeat_Constants_STATE_SHUTTING_DOWN) {
    return fieldError(kHeartbeat, "state = " + std::to_string(m.state) + " (must be STATE_OK=0..STATE_SHUTTING_DOWN=3)");
  }
  return {};
}

Result<void> validate(const idl::EstopState& m, const DecodeLimits&) {
  if ((m.reasons & ~estop_reason::kAll) != 0u) {
    return fieldError(kEstop, "reasons = " + std::to_string(m.reasons) + " has unknown bits " +
                                  std::to_string(m.reasons & ~estop_reason::kAll));
  }
  return {};
}

Result<void> validate(const idl::MapDelta& m, const DecodeLimits& lim) {
  if (auto r = checkNonEmpty(m.source_robot, kDelta, "source_robot"); !r) return r;
  if (auto r = checkSeq(m.walls, lim.max_walls, kDelta, "walls"); !r) return r;
  for (std::uint32_t i = 0; i < m.walls._length; ++i) {
    const idl::Wall& w = m.walls._buffer[i];
    const std::string f = "walls[" + std::to_string(i) + "].";
    const std::pair<const char*, double> coords[4] = {{"x1", w.x1}, {"y1", w.y1}, {"x2", w.x2}, {"y2", w.y2}};
    for (const auto& [name, v] : coords) {
      if (auto r = checkFinite(v, lim.max_abs_coordinate, kDelta, f + name); !r) return r;
    }
  }
  return {};
}

/// Shared tail of every to*Msg: header, then validation of the filled sample.
template <class T>
Result<Sample<T>> finish(Sample<T> s, const Header& header, const char* msg) {
  if (auto r = headerToDds(header, msg, s->header); !r) return r.error();
  if (auto r = validate(*s, DecodeLimits{}); !r) return r.error();
  return s;
}

template <class T>
Result<Header> begin(const T& m, const char* msg, const DecodeLimits& lim) {
  auto header = headerFromDds(m.header, msg, lim);
  if (!header) return header.error();
  if (auto r = validate(m, lim); !r) return r.error();
  return header;
}

}  // namespace

Result<Stamped<std::vector<core::TrackedObstacle>>> fromDds(const idl::ObstacleArray& m, const DecodeLimits& lim) {
  auto header = begin(m, kObstacles, lim);
  if (!header) return header.error();
  Stamped<std::vector<core::TrackedObstacle>> out{std::move(*header), {}};
  out.value.reserve(m.obstacles._length);
  for (std::uint32_t i = 0; i < m.obstacles._length; ++i) {
    const idl::Obstacle& o = m.obstacles._buffer[i];
    out.value.push_back(core::TrackedObstacle{o.id, core::Vec2(o.position.x, o.position.y),
                                              core::Vec2(o.velocity.x, o.velocity.y), o.radius});
  }
  return out;
}

Result<Sample<idl::ObstacleArray>> toObstacleArrayMsg(std::span<const core::TrackedObstacle> obstacles,
                                                      const Header& header) {
  if (obstacles.size() > UINT32_MAX) return fieldError(kObstacles, "too many obstacles for a uint32 sequence");
  Sample<idl::ObstacleArray> s;
  idl::Obstacle* out = detail::ddsSequence(s->obstacles, static_cast<std::uint32_t>(obstacles.size()));
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const core::TrackedObstacle& o = obstacles[i];
    out[i] = idl::Obstacle{o.id, idl::Point{o.pos.x(), o.pos.y(), 0.0}, idl::Vector3{o.vel.x(), o.vel.y(), 0.0},
                           o.radius};
  }
  return finish(std::move(s), header, kObstacles);
}

Result<Stamped<RobotCommand>> fromDds(const idl::CoordCommand& m, const DecodeLimits& lim) {
  auto header = begin(m, kCoord, lim);
  if (!header) return header.error();
  auto robot = detail::stringFromDds(m.robot, kCoord, "robot", lim);
  if (!robot) return robot.error();
  core::CoordCommand c;
  c.mode = static_cast<core::CoordMode>(m.mode);
  c.target = core::Vec2(m.target.x, m.target.y);
  c.max_speed = m.max_speed;
  c.king = m.king;
  return Stamped<RobotCommand>{std::move(*header), RobotCommand{std::move(*robot), c}};
}

Result<Sample<idl::CoordCommand>> toCoordCommandMsg(const RobotCommand& command, const Header& header) {
  Sample<idl::CoordCommand> s;
  const core::CoordCommand& c = command.command;
  s->robot = detail::ddsString(command.robot);
  s->mode = static_cast<std::uint8_t>(c.mode);
  s->target = idl::Point{c.target.x(), c.target.y(), 0.0};
  s->max_speed = c.max_speed;
  s->king = c.king;
  return finish(std::move(s), header, kCoord);
}

Result<Stamped<Heartbeat>> fromDds(const idl::Heartbeat& m, const DecodeLimits& lim) {
  auto header = begin(m, kHeartbeat, lim);
  if (!header) return header.error();
  auto sender = detail::stringFromDds(m.sender, kHeartbeat, "sender", lim);
  if (!sender) return sender.error();
  return Stamped<Heartbeat>{std::move(*header),
                            Heartbeat{std::move(*sender), m.seq, static_cast<HeartbeatState>(m.state)}};
}

Result<Sample<idl::Heartbeat>> toHeartbeatMsg(const Heartbeat& heartbeat, const Header& header) {
  Sample<idl::Heartbeat> s;
  s->sender = detail::ddsString(heartbeat.sender);
  s->seq = heartbeat.seq;
  s->state = static_cast<std::uint8_t>(heartbeat.state);
  return finish(std::move(s), header, kHeartbeat);
}

Result<Stamped<EstopState>> fromDds(const idl::EstopState& m, const DecodeLimits& lim) {
  auto header = begin(m, kEstop, lim);
  if (!header) return header.error();
  auto reason = detail::stringFromDds(m.reason, kEstop, "reason", lim);
  if (!reason) return reason.error();
  return Stamped<EstopState>{std::move(*header), EstopState{m.active, m.reasons, std::move(*reason)}};
}

Result<Sample<idl::EstopState>> toEstopStateMsg(const EstopState& state, const Header& header) {
  Sample<idl::EstopState> s;
  s->active = state.active;
  s->reasons = state.reasons;
  s->reason = detail::ddsString(state.reason);
  return finish(std::move(s), header, kEstop);
}

Result<Stamped<MapDelta>> fromDds(const idl::MapDelta& m, const DecodeLimits& lim) {
  auto header = begin(m, kDelta, lim);
  if (!header) return header.error();
  auto source = detail::stringFromDds(m.source_robot, kDelta, "source_robot", lim);
  if (!source) return source.error();
  Stamped<MapDelta> out{std::move(*header), MapDelta{std::move(*source), m.seq, {}}};
  out.value.walls.reserve(m.walls._length);
  for (std::uint32_t i = 0; i < m.walls._length; ++i) {
    const idl::Wall& w = m.walls._buffer[i];
    out.value.walls.push_back(core::Segment{core::Vec2(w.x1, w.y1), core::Vec2(w.x2, w.y2)});
  }
  return out;
}

Result<Sample<idl::MapDelta>> toMapDeltaMsg(const MapDelta& delta, const Header& header) {
  if (delta.walls.size() > UINT32_MAX) return fieldError(kDelta, "too many walls for a uint32 sequence");
  Sample<idl::MapDelta> s;
  s->source_robot = detail::ddsString(delta.source_robot);
  s->seq = delta.seq;
  idl::Wall* out = detail::ddsSequence(s->walls, static_cast<std::uint32_t>(delta.walls.size()));
  for (std::size_t i = 0; i < delta.walls.size(); ++i) {
    const core::Segment& w = delta.walls[i];
    out[i] = idl::Wall{w.a.x(), w.a.y(), w.b.x(), w.b.y()};
  }
  return finish(std::move(s), header, kDelta);
}

}  // namespace pecman::msg
