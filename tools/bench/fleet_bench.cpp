// pecman-bench-fleet (part 1): the map-delta transport and grid -> walls.
//
//   DeltaLog (one writer, R readers, each its own cursor: the server's design)
//   vs moodycamel::ConcurrentQueue (Debian libconcurrentqueue-dev) used the
//   way a queue must be for broadcast: one queue per reader, the writer
//   enqueues a shared_ptr to the same immutable delta into each.
//   Both carry the same payload (a delta of 4 wall segments), the readers
//   spin with yield, and the time is end to end: the writer publishes N
//   deltas and every reader has consumed all N.
//   Readers keep what they receive (a planner keeps every wall it applies):
//   the log retains its entries until every reader passed them (then folds
//   them into its base), the queue readers retain their shared_ptrs. glibc is told not to
//   hand freed heap back to the kernel between iterations (M_TRIM_THRESHOLD,
//   M_MMAP_THRESHOLD), so iterations after the first measure the work, not
//   page faults (touching fresh memory costs ~170 ms per 16 MB on this VM,
//   docs/MAPPING.md).
//   Plus occupancy grid -> walls on a 4000 x 4000 synthetic building (the
//   server's per-map ingest cost; central/mapping measured it too).
// Run: build/<dir>/bin/pecman-bench-fleet [--benchmark_filter=...]
#include <benchmark/benchmark.h>
#include <concurrentqueue/concurrentqueue.h>
#include <malloc.h>

#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include "central/fleet/delta_log.hpp"
#include "central/fleet/fleet_ingest.hpp"
#include "central/mapping/grid_walls.hpp"
#include "central/mapping/testing/synthetic_grid.hpp"

namespace pecman::fleet {
namespace {

constexpr std::uint64_t kDeltas = 20000;

const bool kMallocTuned = [] {
  // Fixed thresholds (setting one turns glibc's dynamic adjustment off):
  // blocks < 32 MiB (a 16 MB grid too) come from the heap, and the heap is
  // not trimmed, so steady-state iterations reuse memory.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  mallopt(M_TOP_PAD, 64 << 20);
  return true;
}();

std::vector<core::Segment> payload(std::uint64_t k) {
  const double x = static_cast<double>(k % 97);
  return {core::Segment{core::Vec2(x, 0), core::Vec2(x, 1)}, core::Segment{core::Vec2(x, 1), core::Vec2(x + 1, 1)},
          core::Segment{core::Vec2(x + 1, 1), core::Vec2(x + 1, 0)}, core::Segment{core::Vec2(x + 1, 0), core::Vec2(x, 0)}};
}

void BM_DeltaLogBroadcast(benchmark::State& state) {
  const int readers = static_cast<int>(state.range(0));
  std::uint64_t checksum = kMallocTuned ? 0 : 1;
  for (auto _ : state) {
    DeltaLog log(kDeltas + 1);
    std::atomic<int> ready{0};
    std::atomic<std::uint64_t> sum{0};
    std::vector<std::thread> ts;
    for (int r = 0; r < readers; ++r) {
      ts.emplace_back([&] {
        auto c = log.cursor();
        (void)c.read([](auto) {}, [](const WallDelta&) {});  // registered at entry 0: no snapshot later
        ready.fetch_add(1);
        std::uint64_t n = 0, s = 0;
        while (n < kDeltas) {
          const auto rep = c.read([](auto) {}, [&](const WallDelta& d) { s += d.walls.size(); });
          n += rep.entries;
          if (rep.entries == 0) std::this_thread::yield();
        }
        sum.fetch_add(s);
      });
    }
    while (ready.load() < readers) std::this_thread::yield();
    const auto t0 = std::chrono::steady_clock::now();
    for (std::uint64_t k = 0; k < kDeltas; ++k) (void)log.append(static_cast<int>(k % 16), payload(k));
    for (auto& t : ts) t.join();
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    checksum += sum.load();
  }
  benchmark::DoNotOptimize(checksum);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kDeltas));
  state.counters["readers"] = readers;
}

void BM_MoodycamelFanout(benchmark::State& state) {
  const int readers = static_cast<int>(state.range(0));
  std::uint64_t checksum = 0;
  using Item = std::shared_ptr<const WallDelta>;
  for (auto _ : state) {
    std::vector<std::unique_ptr<moodycamel::ConcurrentQueue<Item>>> qs;
    for (int r = 0; r < readers; ++r) qs.push_back(std::make_unique<moodycamel::ConcurrentQueue<Item>>(1024));
    std::atomic<int> ready{0};
    std::atomic<std::uint64_t> sum{0};
    std::vector<std::thread> ts;
    for (int r = 0; r < readers; ++r) {
      ts.emplace_back([&, r] {
        moodycamel::ConsumerToken tok(*qs[static_cast<std::size_t>(r)]);
        ready.fetch_add(1);
        std::uint64_t n = 0, s = 0;
        std::vector<Item> kept;  // a planner keeps what it applied
        kept.reserve(kDeltas);
        Item it;
        while (n < kDeltas) {
          if (qs[static_cast<std::size_t>(r)]->try_dequeue(tok, it)) {
            s += it->walls.size();
            kept.push_back(std::move(it));
            ++n;
          } else {
            std::this_thread::yield();
          }
        }
        sum.fetch_add(s);
      });
    }
    while (ready.load() < readers) std::this_thread::yield();
    std::vector<moodycamel::ProducerToken> toks;
    for (auto& q : qs) toks.emplace_back(*q);
    const auto t0 = std::chrono::steady_clock::now();
    for (std::uint64_t k = 0; k < kDeltas; ++k) {
      auto d = std::make_shared<const WallDelta>(WallDelta{static_cast<int>(k % 16), k, payload(k)});
      for (std::size_t r = 0; r < qs.size(); ++r) qs[r]->enqueue(toks[r], d);
    }
    for (auto& t : ts) t.join();
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    checksum += sum.load();
  }
  benchmark::DoNotOptimize(checksum);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kDeltas));
  state.counters["readers"] = readers;
}

// 1 reader: the plain single-consumer case, by value (no shared_ptr).
void BM_MoodycamelSingleByValue(benchmark::State& state) {
  std::uint64_t checksum = 0;
  for (auto _ : state) {
    moodycamel::ConcurrentQueue<WallDelta> q(1024);
    std::atomic<bool> ready{false};
    std::uint64_t s = 0;
    std::thread t([&] {
      moodycamel::ConsumerToken tok(q);
      ready = true;
      std::uint64_t n = 0;
      std::vector<WallDelta> kept;
      kept.reserve(kDeltas);
      WallDelta d;
      while (n < kDeltas) {
        if (q.try_dequeue(tok, d)) {
          s += d.walls.size();
          kept.push_back(std::move(d));
          ++n;
        } else {
          std::this_thread::yield();
        }
      }
    });
    while (!ready.load()) std::this_thread::yield();
    moodycamel::ProducerToken ptok(q);
    const auto t0 = std::chrono::steady_clock::now();
    for (std::uint64_t k = 0; k < kDeltas; ++k) q.enqueue(ptok, WallDelta{static_cast<int>(k % 16), k, payload(k)});
    t.join();
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    checksum += s;
  }
  benchmark::DoNotOptimize(checksum);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kDeltas));
}

BENCHMARK(BM_DeltaLogBroadcast)->Arg(0)->Arg(1)->Arg(4)->Arg(16)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MoodycamelFanout)->Arg(0)->Arg(1)->Arg(4)->Arg(16)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MoodycamelSingleByValue)->UseManualTime()->Unit(benchmark::kMillisecond);

const core::OccupancyGrid& building4000() {
  static const core::OccupancyGrid g = mapping::testing::makeBuilding(mapping::testing::BuildingParams{});
  return g;
}

void BM_GridToWalls4000(benchmark::State& state) {
  const core::OccupancyGrid& g = building4000();
  std::size_t walls = 0;
  for (auto _ : state) {
    auto w = mapping::extractWalls(g, mapping::ExtractParams{});
    if (!w) state.SkipWithError(w.error().message.c_str());
    walls = w ? w->segments.size() : 0;
  }
  state.counters["walls"] = static_cast<double>(walls);
}
BENCHMARK(BM_GridToWalls4000)->Unit(benchmark::kMillisecond)->Iterations(10);

// The server's whole per-map step on the same grid: extract through T_i,
// diff against the robot's and the fleet's known walls, append the delta.
// First ingest (everything new) and a repeated one (nothing new).
void BM_FleetIngest4000(benchmark::State& state) {
  const core::OccupancyGrid& g = building4000();
  FleetConfig c;
  c.bounds = core::Box{core::Vec2(-10, -10), core::Vec2(210, 210)};
  c.robots.resize(1);
  c.robots[0].name = "robot1";
  c.robots[0].transform = core::Pose2{1.0, 2.0, 0.1};
  const bool repeat = state.range(0) != 0;
  std::size_t appended = 0;
  for (auto _ : state) {
    state.PauseTiming();
    DeltaLog log;
    FleetIngest ingest(c, log);
    if (repeat) (void)ingest.ingest(0, g);
    state.ResumeTiming();
    auto r = ingest.ingest(0, g);
    if (!r) state.SkipWithError(r.error().message.c_str());
    appended = r ? r->appended : 0;
  }
  state.counters["appended"] = static_cast<double>(appended);
}
BENCHMARK(BM_FleetIngest4000)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace
}  // namespace pecman::fleet

BENCHMARK_MAIN();
