#include "tests/integration/fleet/fake_world.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>

#include "shared/msg/convert_nav.hpp"

namespace pecman::fleet_testing {

struct FakeWorld::Robot {
  FakeRobot cfg;
  core::Pose2 inv;                 // world -> robot frame
  core::Vec2 pos;                  // world
  std::vector<core::Vec2> plan;    // world
  std::uint64_t plans = 0;
  bool silent = false;
  core::OccupancyGrid grid;        // robot frame
  std::vector<std::uint8_t> seen;  // revealed cells
  bool grid_changed = true;
  double last_map = -1e9;
  std::optional<dds::Writer<msg::idl::PoseStamped>> pose_w;
  std::optional<dds::Writer<msg::idl::OccupancyGrid>> map_w;
  std::optional<dds::Reader<msg::idl::Path>> plan_r;
};

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::int64_t realtimeNanos() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return std::int64_t{ts.tv_sec} * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace

core::Vec2 followPath(const std::vector<core::Vec2>& path, const core::Vec2& pos, double distance) {
  if (path.empty()) return pos;
  if (path.size() == 1) return path[0];
  std::size_t best = 0;
  double best_t = 0.0, best_d = kInf;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const core::Segment s{path[i], path[i + 1]};
    const double t = core::closestParam(s, pos);
    const double d = core::dist(s.at(t), pos);
    if (d < best_d) {
      best_d = d;
      best = i;
      best_t = t;
    }
  }
  core::Vec2 p = core::Segment{path[best], path[best + 1]}.at(best_t);
  double left = distance;
  for (std::size_t i = best; i + 1 < path.size(); ++i) {
    const double seg = core::dist(p, path[i + 1]);
    if (seg >= left) return p + (path[i + 1] - p) * (left / std::max(seg, 1e-12));
    left -= seg;
    p = path[i + 1];
  }
  return path.back();
}

core::Result<std::unique_ptr<FakeWorld>> FakeWorld::create(const dds::Participant& pp, core::WallMap truth,
                                                           std::vector<FakeRobot> robots, FakeWorldOptions options) {
  std::unique_ptr<FakeWorld> w(new FakeWorld(std::move(truth), options));
  const core::Box& b = w->truth_.bounds();
  for (const FakeRobot& fr : robots) {
    auto r = std::make_unique<Robot>();
    r->cfg = fr;
    r->inv = fr.transform.inverse();
    r->pos = fr.start;
    // The grid covers the world bounds as seen from the robot frame.
    double lo_x = kInf, lo_y = kInf, hi_x = -kInf, hi_y = -kInf;
    for (const core::Vec2& c : {b.min, b.max, core::Vec2(b.min.x(), b.max.y()), core::Vec2(b.max.x(), b.min.y())}) {
      const core::Vec2 q = r->inv.apply(c);
      lo_x = std::min(lo_x, q.x());
      lo_y = std::min(lo_y, q.y());
      hi_x = std::max(hi_x, q.x());
      hi_y = std::max(hi_y, q.y());
    }
    r->grid.resolution = options.resolution;
    r->grid.origin = core::Pose2{lo_x - 0.5, lo_y - 0.5, 0.0};
    r->grid.width = static_cast<std::uint32_t>(std::ceil((hi_x - lo_x + 1.0) / options.resolution));
    r->grid.height = static_cast<std::uint32_t>(std::ceil((hi_y - lo_y + 1.0) / options.resolution));
    r->grid.data.assign(std::size_t{r->grid.width} * r->grid.height, -1);
    r->seen.assign(r->grid.data.size(), 0);
    auto pw = dds::Writer<msg::idl::PoseStamped>::create(pp, "/" + fr.name + "/tracked_pose", dds::qos::defaults());
    auto mw = dds::Writer<msg::idl::OccupancyGrid>::create(pp, "/" + fr.name + "/map", dds::qos::map());
    auto pr = dds::Reader<msg::idl::Path>::create(pp, "/" + fr.name + "/plan", dds::qos::plan());
    if (!pw) return pw.error();
    if (!mw) return mw.error();
    if (!pr) return pr.error();
    r->pose_w.emplace(std::move(*pw));
    r->map_w.emplace(std::move(*mw));
    r->plan_r.emplace(std::move(*pr));
    w->robots_.push_back(std::move(r));
  }
  return w;
}

FakeWorld::FakeWorld(core::WallMap truth, FakeWorldOptions options) : truth_(std::move(truth)), opt_(options) {}

FakeWorld::~FakeWorld() { stop(); }

void FakeWorld::start() {
  stop_ = false;
  thread_ = std::thread([this] { run(); });
}

void FakeWorld::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

core::Vec2 FakeWorld::position(std::size_t i) const {
  std::lock_guard l(mu_);
  return robots_[i]->pos;
}

std::uint64_t FakeWorld::plansReceived(std::size_t i) const {
  std::lock_guard l(mu_);
  return robots_[i]->plans;
}

std::vector<core::Vec2> FakeWorld::plan(std::size_t i) const {
  std::lock_guard l(mu_);
  return robots_[i]->plan;
}

void FakeWorld::setSilent(std::size_t i, bool silent) {
  std::lock_guard l(mu_);
  robots_[i]->silent = silent;
}

void FakeWorld::run() {
  using clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(1.0 / opt_.rate_hz));
  const auto t0 = clock::now();
  auto next = t0;
  while (!stop_.load()) {
    const double t = std::chrono::duration<double>(clock::now() - t0).count();
    const std::int64_t stamp = realtimeNanos();
    for (auto& r : robots_) step(*r, 1.0 / opt_.rate_hz, t, stamp);
    next += period;
    std::this_thread::sleep_until(next);  // a test fake's fixed-rate loop
  }
}

void FakeWorld::step(Robot& r, double dt, double t, std::int64_t stamp_ns) {
  (void)r.plan_r->take([&](const msg::idl::Path& m, const dds::SampleInfo&) {
    auto p = msg::fromDds(m);
    if (!p) return;
    std::vector<core::Vec2> world;
    for (const auto& q : p->value) world.push_back(r.cfg.transform.apply(q));
    std::lock_guard l(mu_);
    r.plan = std::move(world);
    ++r.plans;
  });
  bool silent = false;
  {
    std::lock_guard l(mu_);
    const core::Vec2 before = r.pos;
    r.pos = followPath(r.plan, r.pos, opt_.speed * dt);
    if ((r.pos - before).norm() > 1e-9 && !truth_.segmentClear(before, r.pos, 0.0)) ++crossings_;
    silent = r.silent;
  }
  if (silent) return;
  auto stamp = msg::rosTimeFromNanos(stamp_ns);
  if (!stamp) return;
  const core::Pose2 local = r.inv.compose(core::Pose2{r.pos.x(), r.pos.y(), 0.0});
  auto s = msg::toPoseStampedMsg(local, msg::Header{*stamp, r.cfg.name + "/map"});
  if (s) (void)r.pose_w->write(*s);
  if (opt_.publish_maps && t - r.last_map >= opt_.map_period_s) {
    r.last_map = t;
    publishMap(r, stamp_ns);
  }
}

void FakeWorld::publishMap(Robot& r, std::int64_t stamp_ns) {
  core::OccupancyGrid& g = r.grid;
  const core::Vec2 local = r.inv.apply(r.pos);
  const double res = g.resolution;
  const int cx = static_cast<int>((local.x() - g.origin.x) / res), cy = static_cast<int>((local.y() - g.origin.y) / res);
  const int rc = static_cast<int>(opt_.sensor_range / res);
  for (int y = std::max(0, cy - rc); y < std::min<int>(static_cast<int>(g.height), cy + rc + 1); ++y) {
    for (int x = std::max(0, cx - rc); x < std::min<int>(static_cast<int>(g.width), cx + rc + 1); ++x) {
      const std::size_t k = static_cast<std::size_t>(y) * g.width + static_cast<std::size_t>(x);
      if (r.seen[k]) continue;
      const core::Vec2 c(g.origin.x + (x + 0.5) * res, g.origin.y + (y + 0.5) * res);
      if ((c - local).norm() > opt_.sensor_range) continue;
      r.seen[k] = 1;
      r.grid_changed = true;
      const core::Vec2 w = r.cfg.transform.apply(c);
      g.data[k] = truth_.nearestWallDistance(w, res) < 0.75 * res ? 100 : 0;
    }
  }
  if (!r.grid_changed) return;
  auto stamp = msg::rosTimeFromNanos(stamp_ns);
  if (!stamp) return;
  auto s = msg::toOccupancyGridMsg(g, msg::Header{*stamp, r.cfg.name + "/map"});
  if (s && r.map_w->write(*s)) r.grid_changed = false;
}

}  // namespace pecman::fleet_testing
