#include <chrono>
#include <cmath>

#include "onboard/app/dds_node.hpp"
#include "shared/msg/dds/qos.hpp"

namespace pecman::onboard::app {
namespace {

using can_driver::monotonicSeconds;

// Bounds for the "no walls known" map (require_map: false): no walls, so
// the bounds only size the (coarse) index.
core::WallMap emptyWalls() {
  return core::WallMap(core::Box{core::Vec2(-1e4, -1e4), core::Vec2(1e4, 1e4)}, 1000.0);
}

}  // namespace

PerceptionNode::PerceptionNode(const OnboardConfig& c, Channels& ch, const Logger& log,
                               dds::WaitSet ws)
    : c_(c), ch_(ch), log_(log), ws_(std::move(ws)), tracker_(c.tracker), no_walls_(emptyWalls()),
      obstacle_msg_(c.tracker.max_tracks, c.map_frame) {
  scan_buf_.ranges.reserve(c.max_scan_ranges);
}

core::Result<std::unique_ptr<PerceptionNode>> PerceptionNode::create(const OnboardConfig& c,
                                                                     const dds::Participant& pp,
                                                                     Channels& ch, const Logger& log) {
  auto ws = dds::WaitSet::create(pp);
  if (!ws) return ws.error();
  std::unique_ptr<PerceptionNode> n(new PerceptionNode(c, ch, log, std::move(*ws)));
  auto scan = dds::Reader<msg::idl::LaserScan>::create(pp, c.topic("scan"), dds::qos::sensorData());
  if (!scan) return scan.error();
  n->scan_.emplace(std::move(*scan));
  auto map = dds::Reader<msg::idl::OccupancyGrid>::create(pp, c.topic("map"), dds::qos::map());
  if (!map) return map.error();
  n->map_.emplace(std::move(*map));
  auto obs = dds::Writer<msg::idl::ObstacleArray>::create(pp, c.topic("obstacles"), dds::qos::obstacles());
  if (!obs) return obs.error();
  n->obstacles_.emplace(std::move(*obs));
  PerceptionNode* self = n.get();
  if (auto a = n->ws_.attach(*n->scan_, [self] { self->onScan(); }); !a) return a.error();
  if (auto a = n->ws_.attach(*n->map_, [self] { self->onMap(); }); !a) return a.error();
  return n;
}

void PerceptionNode::onMap() {
  // Only the newest map matters: take everything, convert the last.
  std::optional<msg::Sample<msg::idl::OccupancyGrid>> last;
  for (;;) {
    auto s = map_->takeOne();
    if (!s || !*s) break;
    last = std::move(**s);
  }
  if (!last) return;
  const msg::idl::OccupancyGrid& m = last->get();
  const std::string_view frame = msg::detail::view(m.header.frame_id);
  core::Result<core::WallMap> walls = core::makeError(
      "OccupancyGrid: header.frame_id = '" + std::string(frame) + "', expected '" + c_.map_frame + "'");
  const double t0 = monotonicSeconds();
  if (frame == c_.map_frame) {
    auto yaw = msg::yawFromQuaternion(m.info.origin.orientation, "OccupancyGrid", "info.origin.orientation");
    GridView g;
    g.width = m.info.width;
    g.height = m.info.height;
    g.resolution = m.info.resolution;
    g.origin = core::Pose2{m.info.origin.position.x, m.info.origin.position.y, yaw ? *yaw : std::nan("")};
    g.data = m.data._buffer;
    g.size = m.data._length;
    GridWallStats gs;
    walls = gridToWallMap(g, c_.grid, &gs);
    if (walls) {
      stats_.last_map_ms = (monotonicSeconds() - t0) * 1e3;
      stats_.walls = static_cast<std::uint32_t>(walls->size());
      log_.info("%s: %ux%u cells at %.3f m, %llu occupied -> %zu wall segments (%u rows, %u columns) in %.1f ms",
                c_.topic("map").c_str(), g.width, g.height, g.resolution,
                static_cast<unsigned long long>(gs.occupied), walls->size(), gs.horizontal,
                gs.vertical, stats_.last_map_ms);
    }
  }
  if (!walls) {
    if (bad_map_.shouldLog(monotonicSeconds())) log_.warn("%s rejected (%llu so far): %s", c_.topic("map").c_str(), static_cast<unsigned long long>(bad_map_.count()), walls.error().message.c_str());
    return;
  }
  walls_.emplace(std::move(*walls));
  ++stats_.maps;
}

void PerceptionNode::onScan() {
  bool have = false;
  (void)scan_->take([&](const msg::idl::LaserScan& m, const dds::SampleInfo&) {
    if (auto r = scanFromDds(m, c_.scan_frame, scan_buf_); !r) {
      if (bad_scan_.shouldLog(monotonicSeconds())) log_.warn("%s rejected (%llu so far): %s", c_.topic("scan").c_str(), static_cast<unsigned long long>(bad_scan_.count()), r.error().message.c_str());
      return;
    }
    scan_stamp_ = msg::RosTime{m.header.stamp.sec, m.header.stamp.nanosec};
    have = true;
  });
  if (!have) return;
  const double t = monotonicSeconds();
  ++stats_.scans;
  ScanSlot& slot = ch_.scan.back();
  slot.t = t;
  slot.scan.angle_min = scan_buf_.angle_min;
  slot.scan.angle_increment = scan_buf_.angle_increment;
  slot.scan.range_min = scan_buf_.range_min;
  slot.scan.range_max = scan_buf_.range_max;
  slot.scan.ranges.assign(scan_buf_.ranges.begin(), scan_buf_.ranges.end());  // within capacity
  ch_.scan.publish();
  // Residual clustering at the latest pose (if it is fresh) against the map.
  if (ch_.perception_pose.refresh()) pose_ = ch_.perception_pose.front();
  const bool pose_ok = std::isfinite(pose_.t) && t - pose_.t <= c_.control.supervisor.pose_timeout;
  const core::WallMap* walls = walls_ ? &*walls_ : (c_.require_map ? nullptr : &no_walls_);
  if (pose_ok && walls != nullptr) {
    const core::Pose2 sensor = pose_.pose.compose(c_.control.lidar_mount);
    const auto obs = tracker_.update(t, scan_buf_, sensor, *walls);
    ObstacleSlot& o = ch_.obstacles.back();
    o.t = t;
    o.obstacles.assign(obs.begin(), obs.end());  // max_tracks capacity
    ch_.obstacles.publish();
    if (auto w = obstacles_->write(obstacle_msg_.fill(obs, scan_stamp_)); w) ++stats_.obstacle_msgs;
  }
  ch_.wake.notify();
}

}  // namespace pecman::onboard::app
