#include "tools/demo/observer.hpp"

#include <pthread.h>

#include <cinttypes>
#include <cmath>
#include <cstring>

#include "shared/msg/convert_fleet.hpp"
#include "shared/msg/convert_nav.hpp"
#include "shared/msg/dds/endpoint.hpp"
#include "shared/msg/dds/waitset.hpp"
#include "shared/msg/types.hpp"
#include "tools/demo/child_process.hpp"

namespace pecman::demo {

struct RobotIo {
  std::string name;
  core::Pose2 transform;
  core::Vec2 goal;
  std::optional<dds::Reader<msg::idl::PoseStamped>> pose;
  std::optional<dds::Reader<msg::idl::Path>> plan;
  std::optional<dds::Reader<msg::idl::CoordCommand>> coord;
  std::optional<dds::Reader<msg::idl::EstopState>> estop_state;
  std::optional<dds::Reader<msg::idl::Heartbeat>> heartbeat;
  std::optional<dds::Writer<msg::idl::Bool>> estop;
  std::optional<dds::Writer<msg::idl::PoseStamped>> goal_pose;
  std::vector<core::Vec2> last_plan;
};

struct Observer::Impl {
  dds::Participant participant;
  DemoWorld world;
  std::vector<std::unique_ptr<RobotIo>> io;
  std::optional<dds::Reader<msg::idl::Heartbeat>> central_hb;
  std::optional<dds::Reader<msg::idl::MarkerArray>> markers;
  std::optional<dds::WaitSet> waitset;
  std::thread thread;
  mutable std::mutex mu;
  ObserverView view;
  std::vector<core::Segment> last_walls;
  std::FILE* plans = nullptr;
  std::FILE* coord = nullptr;
  std::FILE* estops = nullptr;
  std::FILE* walls = nullptr;

  explicit Impl(dds::Participant p) : participant(std::move(p)) {}
  ~Impl() {
    for (std::FILE* f : {plans, coord, estops, walls}) {
      if (f) std::fclose(f);
    }
  }

  /// A point received in `frame` for robot i, in "map" (nullopt: foreign frame).
  std::optional<core::Pose2> toMap(std::size_t i, const std::string& frame, const core::Pose2& p) const {
    if (frame == "map") return p;
    if (frame == io[i]->name + "/map") return io[i]->transform.compose(p);
    return std::nullopt;
  }
  void onPose(std::size_t i);
  void onPlan(std::size_t i);
  void onCoord(std::size_t i);
  void onEstop(std::size_t i);
  void onMarkers();
};

void Observer::Impl::onPose(std::size_t i) {
  (void)io[i]->pose->take([&](const msg::idl::PoseStamped& m, const dds::SampleInfo&) {
    auto s = msg::fromDds(m);
    if (!s) return;
    auto p = toMap(i, s->header.frame_id, s->value);
    if (!p) return;
    const double t = realNow();
    std::lock_guard l(mu);
    RobotView& v = view.robots[i];
    v.has_pose = true;
    v.pose = *p;
    v.pose_t = t;
    if (v.reached_t < 0 && (p->position() - v.goal).norm() <= world.goal_tolerance) v.reached_t = t;
  });
}

void Observer::Impl::onPlan(std::size_t i) {
  (void)io[i]->plan->take([&](const msg::idl::Path& m, const dds::SampleInfo&) {
    auto s = msg::fromDds(m);
    if (!s) return;
    std::vector<core::Vec2> pts;
    pts.reserve(s->value.size());
    for (const core::Vec2& q : s->value) {
      auto p = toMap(i, s->header.frame_id, core::Pose2{q.x(), q.y(), 0.0});
      if (!p) return;
      pts.push_back(p->position());
    }
    const double t = realNow();
    bool changed = pts.size() != io[i]->last_plan.size();
    for (std::size_t k = 0; !changed && k < pts.size(); ++k) changed = (pts[k] - io[i]->last_plan[k]).norm() > 1e-6;
    {
      std::lock_guard l(mu);
      RobotView& v = view.robots[i];
      ++v.plans;
      if (pts.empty()) ++v.empty_plans;
      if (!pts.empty() && v.first_plan_t < 0) v.first_plan_t = t;
      v.plan_t = t;
      v.plan_empty = pts.empty();
      if (!pts.empty()) v.plan_end = pts.back();
      if (changed) ++v.plan_changes;
    }
    if (!changed) return;
    io[i]->last_plan = pts;
    std::fprintf(plans, "{\"t\":%.4f,\"robot\":\"%s\",\"points\":[", t, io[i]->name.c_str());
    for (std::size_t k = 0; k < pts.size(); ++k) std::fprintf(plans, "%s[%.3f,%.3f]", k ? "," : "", pts[k].x(), pts[k].y());
    std::fprintf(plans, "]}\n");
  });
}

void Observer::Impl::onCoord(std::size_t i) {
  (void)io[i]->coord->take([&](const msg::idl::CoordCommand& m, const dds::SampleInfo&) {
    auto s = msg::fromDds(m);
    if (!s) return;
    const int mode = static_cast<int>(s->value.command.mode);
    const int king = s->value.command.king;
    const double t = realNow();
    bool changed = false;
    {
      std::lock_guard l(mu);
      RobotView& v = view.robots[i];
      changed = v.coord_mode != mode || view.king != king;
      v.coord_mode = mode;
      view.king = king;
    }
    if (changed) std::fprintf(coord, "%.4f,%s,%d,%d\n", t, io[i]->name.c_str(), mode, king);
  });
}

void Observer::Impl::onEstop(std::size_t i) {
  (void)io[i]->estop_state->take([&](const msg::idl::EstopState& m, const dds::SampleInfo&) {
    auto s = msg::fromDds(m);
    if (!s) return;
    const double t = realNow();
    const bool latched = s->value.active && s->value.reason.rfind("e-stop at", 0) == 0;
    {
      std::lock_guard l(mu);
      RobotView& v = view.robots[i];
      if (latched && !v.estop_latched) {
        ++v.estop_onsets;
        v.latched_t = t;
      }
      v.estop_known = true;
      v.estop_active = s->value.active;
      v.estop_latched = latched;
      v.estop_reasons = s->value.reasons;
      v.estop_text = s->value.reason;
      v.estop_t = t;
    }
    std::string text = s->value.reason;
    for (char& c : text) {
      if (c == ',' || c == '\n' || c == '"') c = ';';
    }
    std::fprintf(estops, "%.4f,%s,%d,%d,%u,%s\n", t, io[i]->name.c_str(), s->value.active ? 1 : 0, latched ? 1 : 0,
                 s->value.reasons, text.c_str());
    std::fflush(estops);
  });
}

void Observer::Impl::onMarkers() {
  (void)markers->take([&](const msg::idl::MarkerArray& m, const dds::SampleInfo&) {
    for (std::uint32_t k = 0; k < m.markers._length; ++k) {
      const msg::idl::Marker& mk = m.markers._buffer[k];
      if (!mk.ns || std::strcmp(mk.ns, "walls") != 0 || mk.type != 5) continue;  // LINE_LIST
      std::vector<core::Segment> w;
      for (std::uint32_t p = 0; p + 1 < mk.points._length; p += 2) {
        const auto& a = mk.points._buffer[p];
        const auto& b = mk.points._buffer[p + 1];
        w.push_back(core::Segment{core::Vec2(a.x, a.y), core::Vec2(b.x, b.y)});
      }
      // Known walls only grow within a central run, so the count changes with the set
      // (a restarted central starting over at the same count would be missed).
      if (w.size() == last_walls.size()) continue;
      last_walls = w;
      const double t = realNow();
      {
        std::lock_guard l(mu);
        view.known_walls = w.size();
      }
      std::fprintf(walls, "{\"t\":%.4f,\"walls\":[", t);
      for (std::size_t q = 0; q < w.size(); ++q) {
        std::fprintf(walls, "%s[%.3f,%.3f,%.3f,%.3f]", q ? "," : "", w[q].a.x(), w[q].a.y(), w[q].b.x(), w[q].b.y());
      }
      std::fprintf(walls, "]}\n");
    }
  });
}

Observer::Observer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Observer::~Observer() { stop(); }

core::Result<std::unique_ptr<Observer>> Observer::create(const dds::ParticipantOptions& po, const DemoWorld& world,
                                                         const std::string& dir) {
  auto pp = dds::Participant::create(po);
  if (!pp) return core::makeError("observer: " + pp.error().message);
  auto impl = std::make_unique<Impl>(std::move(*pp));
  Impl& s = *impl;
  s.world = world;
  s.view.robots.resize(world.robots.size());
  for (std::size_t i = 0; i < world.robots.size(); ++i) s.view.robots[i].goal = world.robots[i].goal;
  const auto open = [&](const char* name, const char* header) -> std::FILE* {
    std::FILE* f = std::fopen((dir + "/" + name).c_str(), "w");
    if (f && header) std::fputs(header, f);
    return f;
  };
  s.plans = open("plans.jsonl", nullptr);
  s.coord = open("coord.csv", "t,robot,mode,king\n");
  s.estops = open("estops.csv", "t,robot,active,latched,reasons,text\n");
  s.walls = open("walls.jsonl", nullptr);
  if (!s.plans || !s.coord || !s.estops || !s.walls) return core::makeError("observer: cannot write into " + dir);
  const auto err = [](const core::Error& e) { return core::makeError("observer: " + e.message); };
  for (const DemoRobot& r : world.robots) {
    auto io = std::make_unique<RobotIo>();
    io->name = r.name;
    io->transform = r.transform;
    io->goal = r.goal;
    const std::string ns = "/" + r.name + "/";
    auto pose = dds::Reader<msg::idl::PoseStamped>::create(s.participant, ns + "tracked_pose", dds::qos::defaults());
    auto plan = dds::Reader<msg::idl::Path>::create(s.participant, ns + "plan", dds::qos::plan());
    auto coord = dds::Reader<msg::idl::CoordCommand>::create(s.participant, ns + "coord", dds::qos::coordCommand());
    auto est = dds::Reader<msg::idl::EstopState>::create(s.participant, ns + "estop_state", dds::qos::estop());
    auto hb = dds::Reader<msg::idl::Heartbeat>::create(s.participant, ns + "heartbeat", dds::qos::heartbeat());
    auto w = dds::Writer<msg::idl::Bool>::create(s.participant, ns + "estop", dds::qos::defaults());
    if (!pose) return err(pose.error());
    if (!plan) return err(plan.error());
    if (!coord) return err(coord.error());
    if (!est) return err(est.error());
    if (!hb) return err(hb.error());
    if (!w) return err(w.error());
    auto gp = dds::Writer<msg::idl::PoseStamped>::create(s.participant, ns + "goal_pose", dds::qos::defaults());
    if (!gp) return err(gp.error());
    io->goal_pose.emplace(std::move(*gp));
    io->pose.emplace(std::move(*pose));
    io->plan.emplace(std::move(*plan));
    io->coord.emplace(std::move(*coord));
    io->estop_state.emplace(std::move(*est));
    io->heartbeat.emplace(std::move(*hb));
    io->estop.emplace(std::move(*w));
    s.io.push_back(std::move(io));
  }
  auto chb = dds::Reader<msg::idl::Heartbeat>::create(s.participant, "/central/heartbeat", dds::qos::heartbeat());
  auto mk = dds::Reader<msg::idl::MarkerArray>::create(s.participant, "/fleet/markers", dds::qos::markers());
  if (!chb) return err(chb.error());
  if (!mk) return err(mk.error());
  s.central_hb.emplace(std::move(*chb));
  s.markers.emplace(std::move(*mk));
  auto ws = dds::WaitSet::create(s.participant);
  if (!ws) return err(ws.error());
  s.waitset.emplace(std::move(*ws));
  return std::unique_ptr<Observer>(new Observer(std::move(impl)));
}

core::Result<void> Observer::start() {
  Impl& s = *impl_;
  const auto err = [](const core::Error& e) { return core::makeError("observer: " + e.message); };
  for (std::size_t i = 0; i < s.io.size(); ++i) {
    RobotIo& io = *s.io[i];
    if (auto a = s.waitset->attach(*io.pose, [&s, i] { s.onPose(i); }); !a) return err(a.error());
    if (auto a = s.waitset->attach(*io.plan, [&s, i] { s.onPlan(i); }); !a) return err(a.error());
    if (auto a = s.waitset->attach(*io.coord, [&s, i] { s.onCoord(i); }); !a) return err(a.error());
    if (auto a = s.waitset->attach(*io.estop_state, [&s, i] { s.onEstop(i); }); !a) return err(a.error());
    auto on_hb = [&s, i] {
      (void)s.io[i]->heartbeat->take([&](const msg::idl::Heartbeat&, const dds::SampleInfo&) {
        const double t = realNow();
        std::lock_guard l(s.mu);
        s.view.robots[i].robot_hb_t = t;
      });
    };
    if (auto a = s.waitset->attach(*io.heartbeat, on_hb); !a) return err(a.error());
  }
  auto on_central = [&s] {
    (void)s.central_hb->take([&](const msg::idl::Heartbeat& m, const dds::SampleInfo&) {
      const double t = realNow();
      std::lock_guard l(s.mu);
      s.view.central_state = m.state;
      if (m.state <= 1) s.view.central_hb_t = t;  // OK or DEGRADED keep robots alive
    });
  };
  if (auto a = s.waitset->attach(*s.central_hb, on_central); !a) return err(a.error());
  if (auto a = s.waitset->attach(*s.markers, [&s] { s.onMarkers(); }); !a) return err(a.error());
  s.thread = std::thread([&s] {
    pthread_setname_np(pthread_self(), "demo-observer");
    if (auto r = s.waitset->run(); !r) std::fprintf(stderr, "pecman-demo: observer: %s\n", r.error().message.c_str());
  });
  return {};
}

void Observer::stop() {
  if (!impl_) return;
  if (impl_->waitset) impl_->waitset->requestStop();
  if (impl_->thread.joinable()) impl_->thread.join();
  for (std::FILE* f : {impl_->plans, impl_->coord, impl_->estops, impl_->walls}) {
    if (f) std::fflush(f);
  }
}

ObserverView Observer::view() const {
  std::lock_guard l(impl_->mu);
  return impl_->view;
}

core::Result<void> Observer::requestReset(std::size_t robot) {
  auto s = msg::toBoolMsg(false);
  auto w = impl_->io[robot]->estop->write(s);
  if (!w) return w.error();
  return {};
}

core::Result<void> Observer::sendGoal(std::size_t robot, const core::Vec2& goal) {
  {
    std::lock_guard l(impl_->mu);
    impl_->view.robots[robot].goal = goal;
    impl_->view.robots[robot].reached_t = -1.0;
  }
  auto stamp = msg::rosTimeFromNanos(static_cast<std::int64_t>(realNow() * 1e9));
  if (!stamp) return stamp.error();
  auto s = msg::toPoseStampedMsg(core::Pose2{goal.x(), goal.y(), 0.0}, msg::Header{*stamp, "map"});
  if (!s) return s.error();
  auto w = impl_->io[robot]->goal_pose->write(*s);
  if (!w) return w.error();
  return {};
}

}  // namespace pecman::demo
