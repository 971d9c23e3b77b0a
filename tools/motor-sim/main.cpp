// pecman-motor-sim: a motor-controller simulator on a CAN bus.
//
//   pecman-motor-sim --bus unix:/tmp/pecman/bus0 [--profile pecman|odrive] [options]
//
// Design: one thread. epoll waits on the bus fd, a timerfd at --rate and a
// signalfd (SIGINT/SIGTERM stop; SIGUSR1 injects the --signal-fault fault,
// SIGUSR2 clears it: fault injection from a test script); every timer tick drains received frames into
// MotorSim, steps it with the monotonic time since start and sends what it
// produced. Events (state changes, timeouts, faults) go to stdout as
// "[   t.ttt] text"; --log-frames also prints every frame (candump style).
#include <sys/epoll.h>
#include <sys/signalfd.h>
#include <sys/timerfd.h>
#include <unistd.h>

#include <array>
#include <csignal>
#include <cstdio>
#include <ctime>
#include "onboard/drivers/can/can_bus.hpp"
#include "shared/infra/file_input.hpp"
#include "shared/infra/text.hpp"
#include "tools/motor-sim/motor_sim.hpp"
#include "tools/sim/cli_args.hpp"

namespace {

using namespace pecman;

constexpr std::size_t kMaxScheduleBytes = std::size_t{1} << 20;

constexpr const char* kUsage = R"(usage: pecman-motor-sim --bus SPEC [options]
  --bus SPEC               socketcan:IFACE or unix:DIR (required)
  --profile NAME           pecman (own protocol, default) or odrive (CANSimple)
  --node N                 pecman profile: controller node 1..15 (default 1)
  --left-node N --right-node N   odrive axis nodes (default 0 and 1)
  --command-timeout S      stop the wheels without a command for S seconds (0.1)
  --heartbeat-period S     (0.1)   --feedback-period S  encoder frames (0.01)
  --tau S                  wheel time constant (0.08)
  --max-wheel-speed RAD_S  (30)    --gear-ratio R  odrive motor rev per wheel rev (1)
  --fault-at T --fault KIND   inject a fault (overcurrent, overvoltage, undervoltage,
                              overtemperature, encoder, internal) at T seconds
  --clear-at T             the fault goes away by itself at T
  --silent-at T            stop talking (and listening) at T; --resume-at T
  --schedule FILE          more events, lines "T fault KIND|clear|silent|resume"
  --signal-fault KIND      the fault SIGUSR1 injects (default overcurrent); SIGUSR2 clears
  --duration S             exit after S seconds (default: run until SIGINT/SIGTERM)
  --rate HZ                simulation rate (default 500)
  --log-frames             print every frame sent and received
)";

double monotonic() {
  timespec ts;
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Options {
  std::string bus;
  motorsim::MotorSimParams sim;
  double duration = 0.0;
  double rate = 500.0;
  bool log_frames = false;
  can::native::FaultCode signal_fault = can::native::FaultCode::kNone;  ///< SIGUSR1
};

Options parse(int argc, char** argv) {
  tools::CliArgs a(argc, argv, 1);
  if (a.flag("--help")) {
    std::fputs(kUsage, stdout);
    std::exit(0);
  }
  Options o;
  o.bus = a.requiredText("--bus");
  const auto profile = can::parseProfile(a.text("--profile", "pecman"));
  if (!profile) throw tools::CliError(profile.error().message);
  auto& s = o.sim;
  s.profile = *profile;
  s.native_node = static_cast<std::uint8_t>(a.integer("--node", 1, 1, 15));
  s.odrive_left_node = static_cast<std::uint8_t>(a.integer("--left-node", 0, 0, 63));
  s.odrive_right_node = static_cast<std::uint8_t>(a.integer("--right-node", 1, 0, 63));
  s.command_timeout = a.number("--command-timeout", s.command_timeout);
  s.heartbeat_period = a.number("--heartbeat-period", s.heartbeat_period);
  s.feedback_period = a.number("--feedback-period", s.feedback_period);
  s.tau = a.number("--tau", s.tau);
  s.max_wheel_speed = a.number("--max-wheel-speed", s.max_wheel_speed);
  s.gear_ratio = a.number("--gear-ratio", s.gear_ratio);
  const auto fault_at = a.number("--fault-at");
  const auto fault = a.text("--fault");
  if (fault_at.has_value() != fault.has_value()) {
    throw tools::CliError("--fault-at and --fault go together (e.g. --fault-at 5.0 --fault overcurrent)");
  }
  if (fault) {
    const auto code = motorsim::parseFaultName(*fault);
    if (!code) throw tools::CliError("--fault: " + code.error().message);
    s.schedule.push_back({*fault_at, motorsim::EventKind::kFault, *code});
  }
  if (const auto t = a.number("--clear-at")) s.schedule.push_back({*t, motorsim::EventKind::kClear, {}});
  if (const auto t = a.number("--silent-at")) s.schedule.push_back({*t, motorsim::EventKind::kSilent, {}});
  if (const auto t = a.number("--resume-at")) s.schedule.push_back({*t, motorsim::EventKind::kResume, {}});
  if (const auto file = a.text("--schedule")) {
    // Regular files only, at most 1 MiB: a FIFO or /dev/zero is refused, never read.
    const auto text = infra::readRegularFile(*file, kMaxScheduleBytes);
    if (!text) throw tools::CliError("--schedule " + text.error().message);
    const auto events = motorsim::parseSchedule(*text, *file);
    if (!events) throw tools::CliError(infra::printable(events.error().message));
    s.schedule.insert(s.schedule.end(), events->begin(), events->end());
  }
  o.duration = a.number("--duration", 0.0);
  o.rate = a.number("--rate", 500.0);
  o.log_frames = a.flag("--log-frames");
  const auto sig_fault = motorsim::parseFaultName(a.text("--signal-fault", "overcurrent"));
  if (!sig_fault) throw tools::CliError("--signal-fault: " + sig_fault.error().message);
  o.signal_fault = *sig_fault;
  a.finish();
  if (auto v = s.validate(); !v) throw tools::CliError(v.error().message);
  if (!(o.rate >= 10.0 && o.rate <= 10000.0)) throw tools::CliError("--rate: expected 10..10000 Hz");
  return o;
}

// epoll over the bus, a timerfd at `rate` and a signalfd (SIGINT/SIGTERM).
struct LoopFds {
  int ep = -1, tfd = -1, sfd = -1;
};

bool setupLoop(int bus_fd, double rate, LoopFds& fds) {
  sigset_t mask;
  sigemptyset(&mask);
  sigaddset(&mask, SIGINT);
  sigaddset(&mask, SIGTERM);
  sigaddset(&mask, SIGUSR1);
  sigaddset(&mask, SIGUSR2);
  sigprocmask(SIG_BLOCK, &mask, nullptr);
  fds.sfd = ::signalfd(-1, &mask, SFD_CLOEXEC);
  fds.tfd = ::timerfd_create(CLOCK_MONOTONIC, TFD_CLOEXEC);
  fds.ep = ::epoll_create1(EPOLL_CLOEXEC);
  const long period_ns = static_cast<long>(1e9 / rate);
  itimerspec its{{0, period_ns}, {0, period_ns}};
  if (fds.sfd < 0 || fds.tfd < 0 || fds.ep < 0 || ::timerfd_settime(fds.tfd, 0, &its, nullptr) < 0) {
    std::perror("pecman-motor-sim: setup");
    return false;
  }
  for (int fd : {bus_fd, fds.tfd, fds.sfd}) {
    epoll_event ev{};
    ev.events = EPOLLIN;
    ev.data.fd = fd;
    if (::epoll_ctl(fds.ep, EPOLL_CTL_ADD, fd, &ev) < 0) {
      std::perror("pecman-motor-sim: epoll_ctl");
      return false;
    }
  }
  return true;
}

int run(const Options& o) {
  auto bus = can_driver::openCanBus(o.bus);
  if (!bus) {
    std::fprintf(stderr, "pecman-motor-sim: %s\n", bus.error().message.c_str());
    return 1;
  }
  motorsim::MotorSim sim(o.sim);
  LoopFds fds;
  if (!setupLoop((*bus)->fd(), o.rate, fds)) return 1;
  const int ep = fds.ep, tfd = fds.tfd, sfd = fds.sfd;
  std::printf("[%8.3f] motor-sim: profile %s on %s, command timeout %.3f s, heartbeat %.3f s\n", 0.0,
              can::toString(o.sim.profile), (*bus)->spec().c_str(), o.sim.command_timeout,
              o.sim.heartbeat_period);
  std::fflush(stdout);
  const double t0 = monotonic();
  std::array<can::CanFrame, motorsim::MotorSim::kMaxFrames> out;
  bool was_down = false;
  for (bool running = true; running;) {
    std::array<epoll_event, 4> evs;
    const int n = ::epoll_wait(ep, evs.data(), static_cast<int>(evs.size()), 1000);
    for (int i = 0; i < n; ++i) {
      const double t = monotonic() - t0;
      if (evs[i].data.fd == sfd) {
        signalfd_siginfo si{};
        if (::read(sfd, &si, sizeof si) != static_cast<ssize_t>(sizeof si)) continue;
        if (si.ssi_signo == SIGUSR1) {
          sim.injectFault(t, o.signal_fault);
        } else if (si.ssi_signo == SIGUSR2) {
          sim.clearFaults(t);
        } else {
          running = false;
        }
      } else if (evs[i].data.fd == (*bus)->fd()) {
        can::CanFrame f;
        while ((*bus)->receive(f) == can_driver::RecvStatus::kFrame) {
          if (o.log_frames) std::printf("[%8.3f] rx %s\n", t, can::formatCandump(f).c_str());
          sim.onFrame(t, f);
        }
      } else if (evs[i].data.fd == tfd) {
        std::uint64_t ticks;
        if (::read(tfd, &ticks, sizeof ticks) < 0) continue;
        const std::size_t k = sim.step(t, out);
        for (std::size_t j = 0; j < k; ++j) {
          const auto st = (*bus)->send(out[j]);
          if (o.log_frames) std::printf("[%8.3f] tx %s\n", t, can::formatCandump(out[j]).c_str());
          const bool down = st == can_driver::SendStatus::kBusDown;
          if (down != was_down) std::printf("[%8.3f] bus %s\n", t, down ? "down" : "up again");
          was_down = down;
        }
        if (o.duration > 0.0 && t >= o.duration) running = false;
      }
    }
    for (const auto& e : sim.drainEvents()) std::printf("[%8.3f] %s\n", e.t, e.text.c_str());
    std::fflush(stdout);
  }
  std::printf("[%8.3f] motor-sim: exit\n", monotonic() - t0);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parse(argc, argv));
  } catch (const tools::CliError& e) {
    std::fprintf(stderr, "pecman-motor-sim: %s\n%s", e.what(), kUsage);
    return 2;
  }
}
