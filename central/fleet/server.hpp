// FleetServer: pecman-central's process body. Owns the DDS participant and
// endpoints, the shared state, the DeltaLog and every thread of the table
// (server_threads.hpp). main() loads the config, blocks SIGINT/SIGTERM,
// calls start(), waits for a signal, then requestStop() + join().
//
// Concurrency design:
//   dds-rx --(FleetState, per-robot mutex)--> planners, coord
//   dds-rx --(grid mailbox, mutex + cv; newest grid per robot wins: SLAM maps
//            are whole maps, so a superseded one carries nothing new)--> ingest
//   ingest --(DeltaLog, lock-free SWMR)--> every planner + coord (own cursors)
//   planners --(FleetState: path)--> coord;  coord --(FleetState: command)--> planners
// Periodic threads sleep on one condition variable until their next slot
// (wait_until; requestStop() notifies it), the DDS thread blocks on its
// WaitSet (requestStop() triggers the guard condition), so shutdown needs no
// polling and takes one cycle at most (plus a tree build in progress).
// Clocks: steady for timeouts and scheduling, CLOCK_REALTIME for stamps.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "central/fleet/config.hpp"
#include "central/fleet/cycle_stats.hpp"
#include "central/fleet/delta_log.hpp"
#include "central/fleet/fleet_state.hpp"
#include "central/fleet/goal_state.hpp"
#include "central/fleet/frames.hpp"
#include "central/fleet/server_threads.hpp"
#include "shared/msg/dds/endpoint.hpp"
#include "shared/msg/dds/waitset.hpp"
#include "shared/msg/limits.hpp"

namespace pecman::fleet {

struct ServerOptions {
  /// Overrides config dds.domain_id / dds.config when set (tests).
  std::optional<dds::ParticipantOptions> participant;
};

/// Totals for logs and tests (read after join(), or approximately while running).
struct ServerCounters {
  std::atomic<std::uint64_t> poses{0}, maps{0}, obstacles{0}, goals{0};
  std::atomic<std::uint64_t> rejected{0};        ///< samples rejected (bad input, unknown frame)
  std::atomic<std::uint64_t> deltas{0};          ///< deltas appended
  std::atomic<std::uint64_t> delta_resyncs{0};   ///< reads of an evicted cursor (planners, coord) from a snapshot
  std::atomic<std::uint64_t> plans_published{0};
  std::atomic<std::uint64_t> coord_published{0};
  std::atomic<std::uint64_t> heartbeats{0};
  std::atomic<std::uint64_t> goal_errors{0};
  std::atomic<std::uint64_t> stuck_episodes{0};    ///< robots without progress for 30 s (core::ProgressWatch)
  std::atomic<std::uint64_t> heap_trims{0};        ///< malloc_trim calls (heartbeat thread)
  std::atomic<std::uint64_t> heap_trim_max_us{0};  ///< the longest one [us]
};

struct CoordLoop;  // coordinator-thread state (server_plan.cpp)

class FleetServer {
 public:
  static core::Result<std::unique_ptr<FleetServer>> create(FleetConfig config, ServerOptions options = {});
  ~FleetServer();

  /// Starts the thread table. Call once.
  core::Result<void> start();
  /// Any thread: asks every thread to finish its current cycle and exit.
  void requestStop();
  /// Joins every thread (after requestStop()).
  void join();

  const FleetConfig& config() const { return config_; }
  const ServerCounters& counters() const { return counters_; }
  const FleetState& state() const { return state_; }
  const DeltaLog& deltaLog() const { return log_; }
  /// One line: the map-delta log's size, trimming and evictions (exit stats).
  std::string deltaLogSummary() const;
  std::uint32_t domainId() const { return participant_.domainId(); }
  /// Planning-cycle latencies of all planner threads (valid after join()).
  CycleStats planStats() const;

 private:
  struct RobotIo;  // per-robot endpoints and receive-side state (server_rx.cpp)
  struct Planning; // per-robot planner-thread state (server_plan.cpp)

  FleetServer(FleetConfig config, dds::Participant participant);
  core::Result<void> createEndpoints();

  // thread bodies
  void runDds();
  void runIngest();
  void runPlanner(const ThreadSpec& spec, std::size_t worker);
  void runCoord();
  void runHeartbeat();
  /// Heartbeat thread, every kHeapTrimPeriod: malloc_trim(0), timed.
  void trimHeap();
  static constexpr std::chrono::seconds kHeapTrimPeriod{30};

  // server_rx.cpp
  void onPose(std::size_t i);
  void onMap(std::size_t i);
  void onObstacles(std::size_t i);
  void onGoal(std::size_t i);
  void reject(std::size_t i, const char* topic, const std::string& why);

  // server_plan.cpp
  void planRobot(Planning& p, double now);
  /// Planner thread, after robot's planner accepted a goal: the goal state
  /// file (--state), if any.
  void saveGoals(std::size_t robot, const core::Vec2& accepted);
  /// Stuck episodes of p's robot (core::ProgressWatch): logged and counted.
  void watchProgress(Planning& p, const RobotSnapshot& self, bool at_goal, double now);
  void publishPlan(Planning& p, bool changed, double now);
  void publishTree(Planning& p);
  void coordStep(CoordLoop& loop, double now);
  void coordWalls(CoordLoop& loop);

  /// Sleeps until `deadline` (steady) or a stop request; false if stopping.
  bool waitUntil(std::chrono::steady_clock::time_point deadline);
  double now() const;               ///< steady seconds since start
  std::int64_t stampNanos() const;  ///< CLOCK_REALTIME ns

  FleetConfig config_;
  std::vector<FrameTransform> frames_;
  msg::DecodeLimits limits_;
  dds::Participant participant_;
  std::vector<std::unique_ptr<RobotIo>> io_;
  std::optional<dds::Writer<msg::idl::MarkerArray>> markers_;
  std::optional<dds::Writer<msg::idl::Heartbeat>> heartbeat_;
  std::optional<dds::WaitSet> waitset_;

  FleetState state_;
  DeltaLog log_;
  ServerCounters counters_;
  std::unique_ptr<GoalStateFile> goal_file_;  ///< --state, else null

  // grid mailbox (dds-rx -> ingest)
  std::mutex grid_mu_;
  std::condition_variable grid_cv_;
  std::vector<std::optional<core::OccupancyGrid>> grids_;
  bool grid_pending_ = false;

  // stop + periodic sleeping
  std::atomic<bool> stop_{false};
  std::mutex wake_mu_;
  std::condition_variable wake_cv_;

  std::chrono::steady_clock::time_point t0_;
  std::vector<std::thread> threads_;
  std::vector<CycleStats> plan_stats_;  // one per planner worker
  bool started_ = false;
};

}  // namespace pecman::fleet
