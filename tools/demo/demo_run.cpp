#include "tools/demo/demo_run.hpp"

#include <poll.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>

#include "tools/demo/demo_render.hpp"
#include "tools/demo/demo_run_impl.hpp"

namespace pecman::demo {

namespace fs = std::filesystem;

void say(const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  std::fputs("pecman-demo: ", stdout);
  std::vprintf(fmt, ap);
  std::fputc('\n', stdout);
  std::fflush(stdout);
  va_end(ap);
}

core::Result<void> Run::setup() {
  if (o_.bin_dir.empty()) o_.bin_dir = fs::read_symlink("/proc/self/exe").parent_path().string();
  if (o_.repo_dir.empty()) o_.repo_dir = PECMAN_SOURCE_DIR;
  const std::string xml = o_.repo_dir + "/config/dds/cyclonedds-loopback.xml";
  if (!fs::exists(xml)) return core::makeError("no DDS loopback config at " + xml + " (use --repo DIR)");
  for (const char* exe : {"pecman-central", "pecman-world", "pecman-onboard", "pecman-motor-sim"}) {
    if (::access(bin(exe).c_str(), X_OK) != 0) return core::makeError(bin(exe) + ": not found (build it, or --bin-dir)");
  }
  auto dom = claimDomain(o_.domain);
  if (!dom) return dom.error();
  l_.domain = *dom;
  l_.dds_uri = "file://" + fs::absolute(xml).string();
  l_.out = fs::absolute(o_.out_dir).string();
  l_.config = l_.out + "/config";
  l_.logs = l_.out + "/logs";
  l_.world = l_.out + "/world";
  l_.record = l_.out + "/record";
  l_.state = l_.out + "/state";
  l_.bus_root = "/tmp/pecman-demo." + std::to_string(::getpid());
  std::error_code ec;
  for (const auto& d : {l_.config, l_.logs, l_.world, l_.record, l_.state}) fs::remove_all(d, ec);
  for (const char* f : {"metrics.json", "demo.png", "demo-mid.png", "demo.mp4", "demo.avi"}) fs::remove(l_.out + "/" + f, ec);
  for (const auto& d : {l_.config, l_.logs, l_.world, l_.record, l_.state, l_.bus_root}) {
    fs::create_directories(d, ec);
    if (ec) return core::makeError("cannot create " + d + ": " + ec.message());
  }
  auto w = resolveWorld(o_);
  if (!w) return w.error();
  w_ = std::move(*w);
  if (auto c = writeConfigs(o_, w_, l_); !c) return c.error();
  for (const FaultSpec& f : o_.faults) {
    FaultState s;
    s.spec = f;
    if (!f.robot.empty()) s.robot = static_cast<std::size_t>(std::atoi(f.robot.c_str() + 5) - 1);
    faults_.push_back(s);
  }
  last_reset_.assign(w_.robots.size(), -1e9);
  facts_.resets_per_robot.assign(w_.robots.size(), 0);
  // Signals through a signalfd; blocked before any thread starts, so every
  // thread inherits the mask (children get it cleared before exec).
  sigset_t s;
  sigemptyset(&s);
  sigaddset(&s, SIGINT);
  sigaddset(&s, SIGTERM);
  sigaddset(&s, SIGCHLD);
  sigaddset(&s, SIGHUP);
  ::sigprocmask(SIG_BLOCK, &s, nullptr);
  sigfd_ = ::signalfd(-1, &s, SFD_CLOEXEC | SFD_NONBLOCK);
  if (sigfd_ < 0) return core::makeError(std::string("signalfd: ") + std::strerror(errno));
  return {};
}

core::Result<void> Run::spawn(const std::string& name, std::vector<std::string> argv, int stage) {
  ChildSpec c;
  c.name = name;
  c.argv = std::move(argv);
  c.log_path = l_.logs + "/" + name + ".log";
  c.stage = stage;
  if (o_.dds_drop > 0.0) {
    char p[32];
    std::snprintf(p, sizeof p, "%.6g", o_.dds_drop);
    c.env.push_back(std::string("PECMAN_DDS_DROP=") + p);
    c.env.push_back("PECMAN_DDS_DROP_SEED=" + std::to_string(o_.seed + children_.size()));
    if (!o_.drop_topics.empty()) c.env.push_back("PECMAN_DDS_DROP_TOPICS=" + o_.drop_topics);
  }
  auto r = children_.start(std::move(c));
  if (!r) return r.error();
  if (o_.verbose) say("started %s (pid %d)", name.c_str(), children_[*r].pid);
  return {};
}

core::Result<void> Run::startAll() {
  dds::ParticipantOptions po;
  po.domain_id = l_.domain;
  po.config = l_.dds_uri;
  auto obs = Observer::create(po, w_, l_.record);
  if (!obs) return obs.error();
  observer_ = std::move(*obs);
  if (auto s = observer_->start(); !s) return s.error();
  std::vector<std::string> buses;
  for (const DemoRobot& r : w_.robots) buses.push_back("unix:" + l_.bus_root + "/" + r.name + "-can");
  auto can = CanWatch::open(buses);
  if (!can) return can.error();
  can_ = std::move(*can);
  // Stop order (stage): onboards first (their last frames command zero),
  // then the motor simulators, then central and the world.
  for (std::size_t i = 0; i < w_.robots.size(); ++i) {
    const std::string& n = w_.robots[i].name;
    if (auto s = spawn("motor-" + n, {bin("pecman-motor-sim"), "--bus", buses[i], "--profile", "pecman",
                                      "--command-timeout", "0.5"}, 1); !s) return s;
  }
  if (auto s = spawn("world", {bin("pecman-world"), "--config", l_.config + "/world.yaml", "--record", l_.world}, 2);
      !s) return s;
  for (const DemoRobot& r : w_.robots) {
    if (auto s = spawn("onboard-" + r.name, {bin("pecman-onboard"), "--config", l_.config + "/onboard.yaml",
                                             "--robot", r.name}, 0); !s) return s;
  }
  if (auto s = spawn("central",
                     {bin("pecman-central"), "--config", l_.config + "/central.yaml", "--state", l_.state + "/central-goals.yaml"},
                     2);
      !s)
    return s;
  facts_.rss.assign(children_.size(), RssTrack{});
  return {};
}

std::string Run::missingReadiness(const ObserverView& v, std::string* culprit) const {
  std::string missing;
  const auto add = [&](const std::string& what, const std::string& who) {
    missing += (missing.empty() ? "" : ", ") + what;
    if (culprit->empty()) *culprit = who;
  };
  for (std::size_t i = 0; i < w_.robots.size(); ++i) {
    const std::string& n = w_.robots[i].name;
    if (can_->lastMotorHeartbeat(i) < 0) add(n + " motor heartbeat on CAN", "motor-" + n);
  }
  for (std::size_t i = 0; i < w_.robots.size(); ++i) {
    if (!v.robots[i].has_pose) add(w_.robots[i].name + " pose", "world");
  }
  for (std::size_t i = 0; i < w_.robots.size(); ++i) {
    const std::string& n = w_.robots[i].name;
    if (v.robots[i].robot_hb_t < 0) add(n + " onboard heartbeat", "onboard-" + n);
  }
  if (v.central_hb_t < 0) add("central heartbeat", "central");
  for (std::size_t i = 0; i < w_.robots.size(); ++i) {
    if (v.robots[i].first_plan_t < 0) add(w_.robots[i].name + " plan", "central");
  }
  return missing;
}

core::Result<void> Run::waitReady() {
  const double t0 = monoNow();
  say("waiting for every process (start-up timeout %.0f s) ...", o_.start_timeout);
  for (;;) {
    if (!tick(0.05)) return core::makeError(failure_.empty() ? "interrupted during start-up" : failure_);
    const ObserverView v = observer_->view();
    std::string culprit;
    const std::string missing = missingReadiness(v, &culprit);
    if (missing.empty()) break;
    if (monoNow() - t0 > o_.start_timeout) {
      const std::size_t c = childOf(culprit);
      std::string msg = "start-up timed out after " + std::to_string(static_cast<int>(o_.start_timeout)) +
                        " s; missing: " + missing + "\n  suspect: " + culprit;
      if (c < children_.size()) msg += ", last lines of " + children_[c].spec.log_path + ":\n" + tailOfFile(children_[c].spec.log_path, 15);
      return core::makeError(msg);
    }
  }
  t_go_ = monoNow();
  facts_.fleet_start_real = realNow();
  say("all %zu processes up, every robot has a plan after %.1f s; running (time limit %.0f s)", children_.size(),
      t_go_ - t0, o_.time_limit);
  return {};
}

bool Run::checkExits() {
  for (std::size_t i : children_.reap()) {
    const Child& c = children_[i];
    if (c.expected_exit) continue;
    const std::string how = c.exit_signal ? std::string("was killed by ") + strsignal(c.exit_signal)
                                          : "exited with status " + std::to_string(c.exit_code);
    failure_ = c.spec.name + " (" + c.spec.argv[0] + ") " + how + " unexpectedly; last lines of " +
               c.spec.log_path + ":\n" + tailOfFile(c.spec.log_path, 20);
    return false;
  }
  return true;
}

/// Waits up to timeout_s for a signal; reaps children. False: stop the run.
bool Run::tick(double timeout_s) {
  pollfd p{sigfd_, POLLIN, 0};
  ::poll(&p, 1, static_cast<int>(timeout_s * 1000));
  signalfd_siginfo si;
  while (::read(sigfd_, &si, sizeof si) == sizeof si) {
    if (si.ssi_signo == SIGINT || si.ssi_signo == SIGTERM || si.ssi_signo == SIGHUP) {
      if (!interrupted_) say("got %s: stopping every process", strsignal(static_cast<int>(si.ssi_signo)));
      interrupted_ = true;
    }
  }
  if (interrupted_) return false;
  if (!checkExits()) return false;
  if (monoNow() - last_rss_ >= 2.0) sampleRss();
  return true;
}

void Run::sampleRss() {
  last_rss_ = monoNow();
  for (std::size_t i = 0; i < children_.size() && i < facts_.rss.size(); ++i) {
    if (children_[i].pid <= 0) continue;
    const long kb = rssKb(children_[i].pid);
    if (kb < 0) continue;
    RssTrack& r = facts_.rss[i];
    if (r.first_kb < 0) r.first_kb = kb;
    r.max_kb = std::max(r.max_kb, kb);
    r.last_kb = kb;
    ++r.samples;
  }
}

/// One 50 ms step of the supervision loop; a value ends the run with that status.
std::optional<int> Run::step() {
  if (!tick(0.05)) {
    facts_.end_reason = interrupted_ ? "interrupted" : "process failed: " + failure_.substr(0, failure_.find(';'));
    if (!interrupted_) std::fprintf(stderr, "pecman-demo: error: %s\n", failure_.c_str());
    return interrupted_ ? 130 : 1;
  }
  const double t = monoNow() - t_go_;
  const ObserverView v = observer_->view();
  for (FaultState& f : faults_) {
    if (!f.fired && t >= f.spec.at) fireFault(f);
    if (f.fired && !f.finished) measureFault(f, v);
  }
  if (!failure_.empty()) {
    facts_.end_reason = "fault injection failed: " + failure_;
    std::fprintf(stderr, "pecman-demo: error: %s\n", failure_.c_str());
    return 1;
  }
  if (!faults_.empty() && terminalFaultsDone()) {
    say("fault measurements done (the fleet stays stopped by design); stopping");
    facts_.end_reason = "fault test done";
    return 0;
  }
  if (o_.auto_reset) operatorResets(v);
  progress(v, false);
  if (o_.patrol) {
    patrol(v);
    if (t >= o_.time_limit) {
      progress(v, true);
      facts_.end_reason = "patrol done";
      return 0;
    }
    return std::nullopt;
  }
  bool all = true;
  for (const RobotView& r : v.robots) all = all && r.reached_t > 0;
  bool faults_done = true;
  for (const FaultState& f : faults_) faults_done = faults_done && f.finished;
  if (all && faults_done && all_reached_at_ < 0) {
    all_reached_at_ = monoNow();
    progress(v, true);
    say("every robot reached its goal after %.1f s", t);
  }
  if (all_reached_at_ > 0 && monoNow() - all_reached_at_ >= 1.0) {
    facts_.end_reason = "all reached";
    return 0;
  }
  if (t >= o_.time_limit) {
    progress(v, true);
    say("time limit (%.0f s) reached before every robot reached its goal", o_.time_limit);
    facts_.end_reason = "time limit";
    return 3;
  }
  return std::nullopt;
}

int Run::exec() {
  if (auto s = setup(); !s) {
    std::fprintf(stderr, "pecman-demo: error: %s\n", s.error().message.c_str());
    return 1;
  }
  say("%s, %zu robots, %d pedestrians, DDS domain %u; outputs in %s", w_.name.c_str(), w_.robots.size(),
      o_.pedestrians, l_.domain, l_.out.c_str());
  for (const DemoRobot& r : w_.robots) {
    say("  %s: start (%.2f, %.2f) -> goal (%.2f, %.2f)", r.name.c_str(), r.start.x, r.start.y, r.goal.x(), r.goal.y());
  }
  if (auto s = startAll(); !s) {
    facts_.end_reason = "start failed: " + s.error().message;
    std::fprintf(stderr, "pecman-demo: error: %s\n", s.error().message.c_str());
    return finish(1);
  }
  if (auto s = waitReady(); !s) {
    facts_.end_reason = interrupted_ ? "interrupted" : "start failed: " + s.error().message;
    if (!interrupted_) std::fprintf(stderr, "pecman-demo: error: %s\n", s.error().message.c_str());
    return finish(interrupted_ ? 130 : 1);
  }
  std::optional<int> status;
  while (!status) status = step();
  return finish(*status);
}

int renderOnly(const DemoOptions& o) {
  RunLayout l;
  l.out = fs::absolute(o.out_dir).string();
  l.config = l.out + "/config";
  l.world = l.out + "/world";
  l.record = l.out + "/record";
  std::ifstream in(l.config + "/world.yaml");
  std::stringstream text;
  text << in.rdbuf();
  auto w = worldFromText(o, text.str(), l.config + "/world.yaml");
  if (!w) {
    std::fprintf(stderr, "pecman-demo: error: %s\n", w.error().message.c_str());
    return 1;
  }
  if (auto r = renderRun(o, *w, l); !r) {
    std::fprintf(stderr, "pecman-demo: error: %s\n", r.error().message.c_str());
    return 1;
  }
  say("wrote %s/demo.png and the animation", l.out.c_str());
  return 0;
}

int runDemo(const DemoOptions& o) {
  if (o.render_only) return renderOnly(o);
  Run r(o);
  return r.exec();
}

}  // namespace pecman::demo
