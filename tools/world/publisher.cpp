#include "tools/world/publisher.hpp"

#include <chrono>
#include <cstdio>
#include <utility>

#include "shared/msg/convert_nav.hpp"
#include "shared/msg/convert_sensor.hpp"
#include "shared/msg/dds/qos.hpp"

namespace pecman::world {

RobotTopics RobotTopics::forRobot(const std::string& name) {
  RobotTopics t;
  t.pose = "/" + name + "/tracked_pose";
  t.scan = "/" + name + "/scan";
  t.map = "/" + name + "/map";
  t.cmd_vel = "/" + name + "/cmd_vel";
  t.map_frame = name + "/map";
  t.base_frame = name + "/base_link";
  return t;
}

Outbox::Outbox(std::size_t robots) : slots_(robots) {}

void Outbox::postPose(std::size_t robot, const core::Pose2& pose, std::int64_t stamp_ns) {
  {
    std::lock_guard lk(m_);
    Slots& s = slots_[robot];
    if (s.pose_pending) ++s.pose_replaced;
    s.pose = pose;
    s.pose_stamp = stamp_ns;
    s.pose_pending = true;
  }
  cv_.notify_one();
}

void Outbox::postScan(std::size_t robot, core::LaserScan& scan, std::int64_t stamp_ns) {
  {
    std::lock_guard lk(m_);
    Slots& s = slots_[robot];
    if (s.scan_pending) ++s.scan_replaced;
    std::swap(s.scan, scan);
    s.scan_stamp = stamp_ns;
    s.scan_pending = true;
  }
  cv_.notify_one();
}

void Outbox::postMap(std::size_t robot, core::OccupancyGrid& grid, std::int64_t stamp_ns) {
  {
    std::lock_guard lk(m_);
    Slots& s = slots_[robot];
    if (s.map_pending) ++s.map_replaced;
    std::swap(s.grid, grid);
    s.map_stamp = stamp_ns;
    s.map_pending = true;
  }
  cv_.notify_one();
}

void Outbox::stop() {
  {
    std::lock_guard lk(m_);
    stop_ = true;
  }
  cv_.notify_all();
}

core::Result<std::unique_ptr<Publisher>> Publisher::create(const dds::Participant& pp,
                                                           const std::vector<std::string>& robots,
                                                           double scan_period, Outbox& outbox) {
  dds::QosProfile map_qos = dds::qos::map();
  map_qos.max_blocking_time = std::chrono::milliseconds(250);
  std::vector<RobotWriters> out;
  for (const std::string& name : robots) {
    const RobotTopics t = RobotTopics::forRobot(name);
    auto pose = dds::Writer<msg::idl::PoseStamped>::create(pp, t.pose, dds::qos::defaults());
    if (!pose) return pose.error();
    auto scan = dds::Writer<msg::idl::LaserScan>::create(pp, t.scan, dds::qos::sensorData());
    if (!scan) return scan.error();
    auto map = dds::Writer<msg::idl::OccupancyGrid>::create(pp, t.map, map_qos);
    if (!map) return map.error();
    out.push_back(RobotWriters{t, std::move(*pose), std::move(*scan), std::move(*map)});
  }
  return std::unique_ptr<Publisher>(new Publisher(std::move(out), scan_period, outbox));
}

Publisher::Publisher(std::vector<RobotWriters> robots, double scan_period, Outbox& outbox)
    : robots_(std::move(robots)), scan_period_(scan_period), outbox_(outbox) {
  const std::size_t n = robots_.size();
  counters_.resize(n);
  pose_.resize(n);
  pose_stamp_.resize(n);
  scan_stamp_.resize(n);
  map_stamp_.resize(n);
  scan_.resize(n);
  grid_.resize(n);
}

namespace {

template <class S>
void count(const core::Result<S>& sample, const auto& writer, TopicCounters& c, const std::string& topic) {
  core::Result<dds::WriteStatus> st = sample ? writer.write(*sample) : core::Result<dds::WriteStatus>(sample.error());
  if (!st) {
    if (c.errors++ == 0) std::fprintf(stderr, "pecman-world: %s: %s\n", topic.c_str(), st.error().message.c_str());
  } else if (*st == dds::WriteStatus::kTimedOut) {
    ++c.timed_out;
  } else {
    ++c.written;
  }
}

}  // namespace

void Publisher::writeOne(std::size_t i, bool pose, bool scan, bool map) {
  const RobotWriters& w = robots_[i];
  RobotCounters& c = counters_[i];
  const auto header = [](std::int64_t ns, const std::string& frame) {
    const auto t = msg::rosTimeFromNanos(ns);
    return msg::Header{t ? *t : msg::RosTime{}, frame};
  };
  if (pose) count(msg::toPoseStampedMsg(pose_[i], header(pose_stamp_[i], w.topics.map_frame)), w.pose, c.pose, w.topics.pose);
  if (scan) {
    count(msg::toLaserScanMsg(scan_[i], header(scan_stamp_[i], w.topics.base_frame), msg::ScanTiming{0.0, scan_period_}),
          w.scan, c.scan, w.topics.scan);
  }
  if (map) count(msg::toOccupancyGridMsg(grid_[i], header(map_stamp_[i], w.topics.map_frame)), w.map, c.map, w.topics.map);
}

void Publisher::run() {
  const std::size_t n = robots_.size();
  std::vector<unsigned char> what(n, 0);
  std::unique_lock lk(outbox_.m_);
  for (;;) {
    outbox_.cv_.wait(lk, [&] {
      if (outbox_.stop_) return true;
      for (const auto& s : outbox_.slots_) {
        if (s.pose_pending || s.scan_pending || s.map_pending) return true;
      }
      return false;
    });
    if (outbox_.stop_) break;
    for (std::size_t i = 0; i < n; ++i) {
      Outbox::Slots& s = outbox_.slots_[i];
      what[i] = static_cast<unsigned char>((s.pose_pending ? 1 : 0) | (s.scan_pending ? 2 : 0) | (s.map_pending ? 4 : 0));
      if (s.pose_pending) {
        pose_[i] = s.pose;
        pose_stamp_[i] = s.pose_stamp;
      }
      if (s.scan_pending) {
        std::swap(scan_[i], s.scan);
        scan_stamp_[i] = s.scan_stamp;
      }
      if (s.map_pending) {
        std::swap(grid_[i], s.grid);
        map_stamp_[i] = s.map_stamp;
      }
      s.pose_pending = s.scan_pending = s.map_pending = false;
    }
    lk.unlock();
    for (std::size_t i = 0; i < n; ++i) {
      if (what[i] != 0) writeOne(i, what[i] & 1, what[i] & 2, what[i] & 4);
    }
    lk.lock();
  }
  for (std::size_t i = 0; i < n; ++i) {
    counters_[i].pose.replaced = outbox_.slots_[i].pose_replaced;
    counters_[i].scan.replaced = outbox_.slots_[i].scan_replaced;
    counters_[i].map.replaced = outbox_.slots_[i].map_replaced;
  }
}

}  // namespace pecman::world
