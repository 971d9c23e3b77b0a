#include "central/fleet/server.hpp"

#include <malloc.h>

#include <ctime>

#include "central/fleet/fleet_ingest.hpp"
#include "central/fleet/server_internal.hpp"
#include "shared/msg/convert_fleet.hpp"
#include "shared/msg/header.hpp"

namespace pecman::fleet {

FleetServer::FleetServer(FleetConfig config, dds::Participant participant)
    : config_(std::move(config)),
      participant_(std::move(participant)),
      state_(config_.robots.size()),
      log_(config_.ingest.max_deltas),
      grids_(config_.robots.size()),
      t0_(std::chrono::steady_clock::now()) {
  for (const auto& r : config_.robots) frames_.emplace_back(r.transform);
  limits_.max_grid_cells = config_.ingest.max_grid_cells;
  for (std::size_t i = 0; i < config_.robots.size(); ++i) {
    if (config_.robots[i].goal) state_.requestGoal(i, *config_.robots[i].goal);
  }
  if (!config_.state_file.empty()) goal_file_ = std::make_unique<GoalStateFile>(config_.state_file);
}

FleetServer::~FleetServer() {
  requestStop();
  join();
  // Endpoints before the participant (members are destroyed in reverse order,
  // participant_ is declared first).
  waitset_.reset();
  io_.clear();
  markers_.reset();
  heartbeat_.reset();
}

core::Result<std::unique_ptr<FleetServer>> FleetServer::create(FleetConfig config, ServerOptions options) {
  if (auto v = validate(config); !v) return v.error();
  dds::ParticipantOptions po;
  if (options.participant) {
    po = *options.participant;
  } else {
    po.domain_id = config.dds_domain;
    po.config = config.dds_config;
    auto sec = dds::securityOptionsFrom(config.dds_security);
    if (!sec) return sec.error();
    po.security = *sec;
  }
  auto pp = dds::Participant::create(po);
  if (!pp) return core::makeError("DDS participant: " + pp.error().message);
  std::unique_ptr<FleetServer> s(new FleetServer(std::move(config), std::move(*pp)));
  if (auto e = s->createEndpoints(); !e) return e.error();
  return s;
}

core::Result<void> FleetServer::createEndpoints() {
  auto ws = dds::WaitSet::create(participant_);
  if (!ws) return ws.error();
  waitset_.emplace(std::move(*ws));
  for (std::size_t i = 0; i < config_.robots.size(); ++i) {
    auto io = std::make_unique<RobotIo>();
    io->name = config_.robots[i].name;
    io->frame = config_.robotFrame(static_cast<int>(i));
    const std::string ns = io->name;
    auto map = dds::Reader<msg::idl::OccupancyGrid>::create(participant_, "/" + ns + "/map", dds::qos::map());
    auto pose = dds::Reader<msg::idl::PoseStamped>::create(participant_, "/" + ns + "/tracked_pose",
                                                            dds::qos::defaults());
    auto obs = dds::Reader<msg::idl::ObstacleArray>::create(participant_, "/" + ns + "/obstacles",
                                                             dds::qos::obstacles());
    auto goal = dds::Reader<msg::idl::PoseStamped>::create(participant_, "/" + ns + "/goal_pose",
                                                            dds::qos::defaults());
    auto plan = dds::Writer<msg::idl::Path>::create(participant_, "/" + ns + "/plan", dds::qos::plan());
    auto coord = dds::Writer<msg::idl::CoordCommand>::create(participant_, "/" + ns + "/coord",
                                                             dds::qos::coordCommand());
    for (const core::Error* e : {map ? nullptr : &map.error(), pose ? nullptr : &pose.error(),
                                 obs ? nullptr : &obs.error(), goal ? nullptr : &goal.error(),
                                 plan ? nullptr : &plan.error(), coord ? nullptr : &coord.error()}) {
      if (e) return *e;
    }
    io->map.emplace(std::move(*map));
    io->pose.emplace(std::move(*pose));
    io->obstacles.emplace(std::move(*obs));
    io->goal.emplace(std::move(*goal));
    io->plan.emplace(std::move(*plan));
    io->coord.emplace(std::move(*coord));
    io_.push_back(std::move(io));
  }
  for (std::size_t i = 0; i < io_.size(); ++i) {
    RobotIo& io = *io_[i];
    for (auto r : {waitset_->attach(*io.pose, [this, i] { onPose(i); }),
                   waitset_->attach(*io.map, [this, i] { onMap(i); }),
                   waitset_->attach(*io.obstacles, [this, i] { onObstacles(i); }),
                   waitset_->attach(*io.goal, [this, i] { onGoal(i); })}) {
      if (!r) return r.error();
    }
  }
  auto mk = dds::Writer<msg::idl::MarkerArray>::create(participant_, "/fleet/markers", dds::qos::markers());
  if (!mk) return mk.error();
  markers_.emplace(std::move(*mk));
  auto hb = dds::Writer<msg::idl::Heartbeat>::create(participant_, "/central/heartbeat", dds::qos::heartbeat());
  if (!hb) return hb.error();
  heartbeat_.emplace(std::move(*hb));
  return {};
}

core::Result<void> FleetServer::start() {
  if (started_) return core::makeError("FleetServer::start called twice");
  started_ = true;
  const std::vector<ThreadSpec> table = threadTable(config_);
  std::size_t workers = 0;
  for (const auto& s : table) workers += s.role == ThreadRole::kPlanner ? 1 : 0;
  plan_stats_.resize(workers);
  std::size_t worker = 0;
  log::info("starting " + std::to_string(table.size()) + " threads for " + std::to_string(config_.robots.size()) +
            " robots (mode " + toString(config_.mode) + ", strategy " + planner::toString(config_.planner.strategy) +
            ", DDS domain " + std::to_string(participant_.domainId()) + ")");
  for (const ThreadSpec& spec : table) {
    const std::size_t w = spec.role == ThreadRole::kPlanner ? worker++ : 0;
    threads_.emplace_back([this, spec, w] {
      log::setThreadName(spec.name);
      switch (spec.role) {
        case ThreadRole::kDdsRx: runDds(); break;
        case ThreadRole::kIngest: runIngest(); break;
        case ThreadRole::kPlanner: runPlanner(spec, w); break;
        case ThreadRole::kCoord: runCoord(); break;
        case ThreadRole::kHeartbeat: runHeartbeat(); break;
      }
      log::debug("thread exits");
    });
  }
  return {};
}

void FleetServer::requestStop() {
  if (stop_.exchange(true)) return;
  if (waitset_) waitset_->requestStop();
  { std::lock_guard l(wake_mu_); }
  wake_cv_.notify_all();
  { std::lock_guard l(grid_mu_); }
  grid_cv_.notify_all();
}

void FleetServer::join() {
  for (auto& t : threads_) {
    if (t.joinable()) t.join();
  }
  threads_.clear();
}

CycleStats FleetServer::planStats() const {
  CycleStats all;
  for (const auto& s : plan_stats_) all.merge(s);
  return all;
}

bool FleetServer::waitUntil(std::chrono::steady_clock::time_point deadline) {
  std::unique_lock l(wake_mu_);
  wake_cv_.wait_until(l, deadline, [this] { return stop_.load(); });
  return !stop_.load();
}

double FleetServer::now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

std::int64_t FleetServer::stampNanos() const {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return std::int64_t{ts.tv_sec} * 1'000'000'000 + ts.tv_nsec;
}

void FleetServer::runDds() {
  auto r = waitset_->run();
  if (!r) {
    log::error("DDS receive loop failed: " + r.error().message + "; stopping the server");
    requestStop();
  }
}

std::string FleetServer::deltaLogSummary() const {
  const DeltaLog::Stats s = log_.stats();
  return "map-delta log: " + std::to_string(s.published) + " deltas, " + std::to_string(s.trimmed) +
         " trimmed into a base of " + std::to_string(s.base_walls) + " walls, " + std::to_string(s.blocks) +
         " blocks live, " + std::to_string(s.evictions) + " evictions (capacity " + std::to_string(log_.capacity()) +
         "), " + std::to_string(counters_.delta_resyncs.load()) + " resyncs";
}

void FleetServer::runIngest() {
  FleetIngest ingest(config_, log_);
  LogThrottle full_log;
  std::uint64_t evictions = 0;
  std::vector<std::optional<core::OccupancyGrid>> work(grids_.size());
  for (;;) {
    {
      std::unique_lock l(grid_mu_);
      grid_cv_.wait(l, [this] { return stop_.load() || grid_pending_; });
      if (stop_.load()) return;
      work.swap(grids_);
      grid_pending_ = false;
    }
    for (std::size_t i = 0; i < work.size(); ++i) {
      if (!work[i]) continue;
      auto rep = ingest.ingest(static_cast<int>(i), *work[i]);
      work[i].reset();
      if (!rep) {
        log::error(rep.error().message);
        continue;
      }
      if (const std::uint64_t ev = log_.stats().evictions; ev != evictions) {
        evictions = ev;
        full_log.warn(now(), "map-delta log full (capacity " + std::to_string(log_.capacity()) +
                                 " entries, ingest.max_deltas): " + std::to_string(ev) +
                                 " lagging readers evicted so far; each catches up from a snapshot of the known walls");
      }
      if (rep->appended > 0) {
        counters_.deltas.fetch_add(1, std::memory_order_relaxed);
        log::debug(config_.robots[i].name + "/map: " + std::to_string(rep->appended) + " new walls (delta " +
                   std::to_string(rep->seq) + ", " + std::to_string(static_cast<int>(rep->micros / 1000)) + " ms)");
      }
      if (stop_.load()) return;
    }
  }
}

void FleetServer::trimHeap() {
  // The live heap stays flat, but glibc keeps the pages of freed chunks in the
  // middle of its per-thread arenas (map grids of ~1-2 MB, several copies per
  // sample, freed in other threads than they came from): RSS grew ~0.4-0.8
  // MB/min. malloc_trim(0) hands those pages back (docs/RELIABILITY.md "Soak").
  const auto t0 = std::chrono::steady_clock::now();
  (void)malloc_trim(0);
  const auto us = static_cast<std::uint64_t>(
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  counters_.heap_trims.fetch_add(1, std::memory_order_relaxed);
  if (us > counters_.heap_trim_max_us.load(std::memory_order_relaxed)) {
    counters_.heap_trim_max_us.store(us, std::memory_order_relaxed);  // heartbeat thread only writes it
  }
}

void FleetServer::runHeartbeat() {
  using clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(1.0 / config_.rates.heartbeat_hz));
  msg::Heartbeat hb{"central", 0, msg::HeartbeatState::kOk};
  auto send = [&] {
    if (hb.state != msg::HeartbeatState::kShuttingDown) {
      // DEGRADED while any robot that sent poses is lost (the robots keep
      // going on their own; an operator should look).
      bool lost = false;
      for (std::size_t i = 0; i < state_.size() && !lost; ++i) {
        lost = livenessAt(state_.poseSnapshot(i).pose_time, now(), config_.timeouts.pose_lost_s) == Liveness::kLost;
      }
      hb.state = lost ? msg::HeartbeatState::kDegraded : msg::HeartbeatState::kOk;
    }
    auto stamp = msg::rosTimeFromNanos(stampNanos());
    if (!stamp) return;
    auto s = msg::toHeartbeatMsg(hb, msg::Header{*stamp, config_.planning_frame});
    if (s && heartbeat_->write(*s)) counters_.heartbeats.fetch_add(1, std::memory_order_relaxed);
    ++hb.seq;
  };
  auto next = clock::now();
  auto last_trim = next;
  for (;;) {
    if (clock::now() - last_trim >= kHeapTrimPeriod) {
      trimHeap();
      last_trim = clock::now();
    }
    send();
    next += period;
    if (clock::now() > next) next = clock::now();  // late: no burst of catch-up beats
    if (!waitUntil(next)) break;
  }
  hb.state = msg::HeartbeatState::kShuttingDown;
  send();
}

}  // namespace pecman::fleet
