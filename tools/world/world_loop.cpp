// WorldNode's main loop: timer-driven physics steps, sensors, the summary.
#include <sys/epoll.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>

#include "tools/world/world_node_impl.hpp"

namespace pecman::world {
namespace detail {

void Node::physicsStep(double now) {
  const double dt = c_.time.dt;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    RobotRt& r = *robots_[i];
    if (r.odo) {
      const WheelDelta d = r.odo->takeDelta();
      const BodyDelta b = wheelsToBody(d.left, d.right, r.p.wheel_radius, r.p.track_width);
      world_.moveRobot(i, b.ds, b.dtheta);
    } else {
      const core::Twist2 t = inbox_.get(i, now, r.p.cmd_vel_timeout);
      world_.moveRobot(i, t.v * dt, t.w * dt);
    }
  }
  world_.finishStep(dt);
  reportContacts();
  if (recorder_ && due(world_.time(), next_record_, c_.time.record_period)) recorder_->sample(world_);
}

void Node::reportContacts() {
  contacts_.clear();
  world_.drainContacts(contacts_);
  for (const Contact& k : contacts_) {
    if (recorder_) recorder_->contact(world_, k);
    if (o_.quiet) continue;
    const RobotBody& r = world_.robots()[k.robot];
    const std::string other = k.kind == Contact::Kind::kRobot ? world_.robots()[static_cast<std::size_t>(k.other)].name
                              : k.kind == Contact::Kind::kPedestrian ? std::to_string(k.other)
                                                                     : std::string();
    std::printf("[%8.3f] collision: %s with %s %s at (%.2f, %.2f)%s\n", k.t, r.name.c_str(), toString(k.kind),
                other.c_str(), k.at.x(), k.at.y(), k.kind == Contact::Kind::kWall ? ": motion refused" : "");
  }
  if (!contacts_.empty()) std::fflush(stdout);
}

void Node::scanRobot(std::size_t i, std::int64_t stamp) {
  RobotRt& r = *robots_[i];
  const core::Pose2& pose = world_.robots()[i].pose;
  world_.bodiesAround(i, c_.lidar.range_max, r.bodies);
  castScan(world_.walls(), pose, r.bodies, c_.lidar, &r.noise, r.scan);
  insertScan(r.grid, r.scan, r.t_inv.compose(pose));
  core::LaserScan& s = r.staging_scan;
  s.angle_min = r.scan.angle_min;
  s.angle_increment = r.scan.angle_increment;
  s.range_min = c_.lidar.range_min;
  s.range_max = c_.lidar.range_max;
  s.ranges = r.scan.ranges;
  outbox_.postScan(i, s, stamp);
  ++r.scans;
}

void Node::sensors(std::int64_t stamp) {
  const double t = world_.time();
  if (due(t, next_pose_, 1.0 / c_.time.pose_rate)) {
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      outbox_.postPose(i, robots_[i]->t_inv.compose(world_.robots()[i].pose), stamp);
    }
  }
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    RobotRt& r = *robots_[i];
    if (due(t, r.next_scan, 1.0 / c_.lidar.rate)) scanRobot(i, stamp);
    if (due(t, r.next_map, 1.0 / c_.map.rate) && r.grid.dirty()) {
      const core::OccupancyGrid& g = r.grid.grid();
      r.staging_grid.width = g.width;
      r.staging_grid.height = g.height;
      r.staging_grid.resolution = g.resolution;
      r.staging_grid.origin = g.origin;
      r.staging_grid.data = g.data;
      outbox_.postMap(i, r.staging_grid, stamp);
      r.grid.clearDirty();
      ++r.maps;
    }
  }
}

int Node::run() {
  const double t0 = monoNow(), cpu0 = cpuSeconds();
  const auto max_steps = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(c_.time.max_catch_up / c_.time.dt)));
  const auto duration_steps = static_cast<std::uint64_t>(std::llround(o_.duration / c_.time.dt));
  const char* why = "signal";
  start_realtime_ns_ = realNowNs();
  sensors(start_realtime_ns_);
  for (bool running = true; running;) {
    epoll_event evs[16];
    const int n = ::epoll_wait(ep_, evs, 16, -1);
    if (n < 0) {
      if (errno == EINTR) continue;
      std::perror("pecman-world: epoll_wait");
      why = "error";
      break;
    }
    for (int e = 0; e < n; ++e) {
      const std::uint64_t tag = evs[e].data.u64;
      if (tag == 1001) {
        signalfd_siginfo si;
        [[maybe_unused]] const ssize_t rd = ::read(sfd_, &si, sizeof si);
        running = false;
      } else if (tag == 1000) {
        std::uint64_t expirations = 0;
        if (::read(tfd_, &expirations, sizeof expirations) != sizeof expirations || expirations == 0) continue;
        const std::uint64_t steps = std::min(expirations, max_steps);
        skipped_steps_ += expirations - steps;
        if (expirations > 1) ++late_wakes_;
        const double now = monoNow();
        for (std::uint64_t k = 0; k < steps; ++k) physicsStep(now);
        sensors(realNowNs());
        if (duration_steps > 0 && world_.steps() >= duration_steps) {
          why = "duration";
          running = false;
        }
      } else if (tag < robots_.size()) {
        RobotRt& r = *robots_[tag];
        can::CanFrame f;
        can_driver::RecvStatus st;
        while ((st = r.bus->receive(f)) == can_driver::RecvStatus::kFrame) r.odo->onFrame(f);
        if (st != can_driver::RecvStatus::kEmpty && r.bus_errors++ == 0) {
          std::fprintf(stderr, "pecman-world: %s: %s: receive: %s (errno %d)\n", r.p.name.c_str(), r.bus->spec().c_str(),
                       can_driver::toString(st), r.bus->health().last_errno);
        }
      }
    }
  }
  stopThreads();
  const double wall = monoNow() - t0, cpu = cpuSeconds() - cpu0;
  const nlohmann::json s = summary(wall, cpu, why);
  for (const auto& r : s["robots"]) {
    std::printf("[%8.3f] summary: %s distance %.2f m, wall collisions %d, robot contacts %d, pedestrian contacts %d%s\n",
                world_.time(), r["name"].get<std::string>().c_str(), r["distance_m"].get<double>(),
                r["wall_collisions"].get<int>(), r["robot_contacts"].get<int>(), r["pedestrian_contacts"].get<int>(),
                r["reached_goal"].is_boolean() ? (r["reached_goal"].get<bool>() ? ", reached its goal" : ", goal not reached") : "");
  }
  std::printf("[%8.3f] world: exit (%s) after %.2f s, cpu %.2f s (%.1f%% of one core), %llu steps skipped\n",
              world_.time(), why, wall, cpu, wall > 0 ? 100.0 * cpu / wall : 0.0,
              static_cast<unsigned long long>(skipped_steps_));
  std::fflush(stdout);
  if (recorder_) {
    if (auto w = recorder_->writeSummary(s); !w) {
      std::fprintf(stderr, "pecman-world: %s\n", w.error().message.c_str());
      return 1;
    }
  }
  return 0;
}

nlohmann::json Node::summary(double wall_s, double cpu_s, const char* why) {
  nlohmann::json j;
  j["world"] = name_;
  j["config"] = c_.source;
  j["exit"] = why;
  j["sim_time_s"] = world_.time();
  j["wall_time_s"] = wall_s;
  j["start_realtime_s"] = 1e-9 * static_cast<double>(start_realtime_ns_);
  j["dt"] = c_.time.dt;
  j["steps"] = world_.steps();
  j["skipped_steps"] = skipped_steps_;
  j["late_wakes"] = late_wakes_;
  j["cpu_s"] = cpu_s;
  j["cpu_percent"] = wall_s > 0 ? 100.0 * cpu_s / wall_s : 0.0;
  j["pedestrians"] = world_.pedestrians().size();
  j["robots"] = nlohmann::json::array();
  const std::vector<RobotCounters>& pc = publisher_ ? publisher_->counters() : std::vector<RobotCounters>{};
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    const RobotRt& r = *robots_[i];
    nlohmann::json rj = robotSummary(world_.robots()[i]);
    rj["drive"] = toString(r.p.drive);
    rj["scans"] = r.scans;
    rj["maps"] = r.maps;
    rj["map_known_cells"] = r.grid.knownCells();
    rj["map_occupied_cells"] = r.grid.occupiedCells();
    if (r.odo) {
      rj["can_bus"] = r.p.can.bus;
      rj["encoder_frames"] = r.odo->framesUsed();
      rj["other_frames"] = r.odo->framesIgnored();
      rj["encoder_resets"] = r.odo->resets();
      rj["bus_errors"] = r.bus_errors;
    } else {
      rj["cmd_vel_received"] = inbox_.received(i);
      rj["cmd_vel_rejected"] = inbox_.rejected(i);
    }
    if (i < pc.size()) {
      const auto topic = [](const TopicCounters& t) {
        return nlohmann::json{{"written", t.written}, {"timed_out", t.timed_out}, {"replaced", t.replaced}, {"errors", t.errors}};
      };
      rj["published"] = {{"pose", topic(pc[i].pose)}, {"scan", topic(pc[i].scan)}, {"map", topic(pc[i].map)}};
    }
    j["robots"].push_back(rj);
  }
  return j;
}

}  // namespace detail

int runWorld(const WorldConfig& config, BuiltWorld world, const RunOptions& options) {
  // Before any thread exists (Cyclone's included): SIGINT/SIGTERM only via the signalfd.
  sigset_t mask;
  sigemptyset(&mask);
  sigaddset(&mask, SIGINT);
  sigaddset(&mask, SIGTERM);
  ::pthread_sigmask(SIG_BLOCK, &mask, nullptr);
  const std::size_t walls = world.walls.size();
  const core::Box b = world.walls.bounds();
  detail::Node node(config, std::move(world), options);
  if (auto r = node.start(); !r) {
    std::fprintf(stderr, "pecman-world: %s\n", r.error().message.c_str());
    return 1;
  }
  std::printf("[%8.3f] world: %s, %zu walls in [%.1f, %.1f] x [%.1f, %.1f], %d pedestrians, dt %.3f s, %zu robots\n",
              0.0, config.world.scenario.empty() ? "file" : config.world.scenario.c_str(), walls, b.min.x(), b.max.x(),
              b.min.y(), b.max.y(), config.pedestrians.count, config.time.dt, config.robots.size());
  std::fflush(stdout);
  return node.run();
}

}  // namespace pecman::world
