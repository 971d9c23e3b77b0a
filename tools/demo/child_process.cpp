#include "tools/demo/child_process.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <deque>
#include <fstream>
#include <thread>

extern char** environ;

namespace pecman::demo {

double monoNow() {
  timespec ts;
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double realNow() {
  timespec ts;
  ::clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

ChildSet::~ChildSet() {
  for (Child& c : children_) {
    if (c.pid > 0) {
      ::kill(-c.pid, SIGKILL);
      ::waitpid(c.pid, nullptr, 0);
    }
  }
}

core::Result<void> ChildSet::spawn(Child& c) {
  const int log = ::open(c.spec.log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log < 0) return core::makeError(c.spec.name + ": cannot open log " + c.spec.log_path + ": " + std::strerror(errno));
  if (c.starts > 0) {
    const std::string marker = "=== pecman-demo: restart " + std::to_string(c.starts) + " ===\n";
    [[maybe_unused]] const ssize_t w = ::write(log, marker.data(), marker.size());
  }
  // Everything the child needs is built before fork (no allocation after it).
  std::vector<char*> argv;
  for (auto& a : c.spec.argv) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_store;
  for (char** e = environ; *e; ++e) env_store.emplace_back(*e);
  for (const auto& e : c.spec.env) env_store.push_back(e);
  std::vector<char*> envp;
  for (auto& e : env_store) envp.push_back(e.data());
  envp.push_back(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(log);
    return core::makeError(c.spec.name + ": fork failed: " + std::strerror(errno));
  }
  if (pid == 0) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(1);  // the launcher died before prctl
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::dup2(log, STDOUT_FILENO);
    ::dup2(log, STDERR_FILENO);
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, STDIN_FILENO);
    ::execve(argv[0], argv.data(), envp.data());
    const char* msg = "pecman-demo: exec failed: ";
    [[maybe_unused]] ssize_t w = ::write(STDERR_FILENO, msg, std::strlen(msg));
    w = ::write(STDERR_FILENO, argv[0], std::strlen(argv[0]));
    w = ::write(STDERR_FILENO, "\n", 1);
    ::_exit(127);
  }
  ::setpgid(pid, pid);  // also from the parent: no race with an early signal
  ::close(log);
  c.pid = pid;
  ++c.starts;
  c.exited = false;
  c.expected_exit = false;
  c.fault_killed = false;
  c.exit_code = -1;
  c.exit_signal = 0;
  return {};
}

core::Result<std::size_t> ChildSet::start(ChildSpec spec) {
  children_.push_back(Child{std::move(spec)});
  term_sent_.push_back(-1.0);
  if (auto s = spawn(children_.back()); !s) return s.error();
  return children_.size() - 1;
}

core::Result<void> ChildSet::restart(std::size_t i) {
  if (children_[i].pid > 0) return core::makeError(children_[i].spec.name + ": still running");
  return spawn(children_[i]);
}

bool ChildSet::signal(std::size_t i, int sig, bool expected) {
  Child& c = children_[i];
  if (c.pid <= 0) return false;
  if (expected) c.expected_exit = true;
  if (sig == SIGTERM) term_sent_[i] = monoNow();
  return ::kill(c.pid, sig) == 0;
}

void ChildSet::recordExit(Child& c, int status) {
  c.pid = -1;
  c.exited = true;
  if (WIFEXITED(status)) {
    c.exit_code = WEXITSTATUS(status);
    c.exit_signal = 0;
  } else if (WIFSIGNALED(status)) {
    c.exit_code = -1;
    c.exit_signal = WTERMSIG(status);
  }
}

std::vector<std::size_t> ChildSet::reap() {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < children_.size(); ++i) {
    Child& c = children_[i];
    if (c.pid <= 0) continue;
    int status = 0;
    const pid_t r = ::waitpid(c.pid, &status, WNOHANG);
    if (r == c.pid) {
      if (term_sent_[i] > 0) c.stop_seconds = monoNow() - term_sent_[i];
      recordExit(c, status);
      out.push_back(i);
    }
  }
  return out;
}

bool ChildSet::waitExit(std::size_t i, double timeout_s) {
  const double end = monoNow() + timeout_s;
  while (children_[i].pid > 0) {
    reap();
    if (children_[i].pid <= 0) break;
    if (monoNow() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

void ChildSet::stopAll(double grace_s) {
  int max_stage = 0;
  for (const Child& c : children_) max_stage = std::max(max_stage, c.spec.stage);
  for (int stage = 0; stage <= max_stage; ++stage) {
    std::vector<std::size_t> group;
    for (std::size_t i = 0; i < children_.size(); ++i) {
      if (children_[i].spec.stage == stage && children_[i].pid > 0) {
        signal(i, SIGTERM, true);
        ::kill(children_[i].pid, SIGCONT);  // a SIGSTOPped child (fault test) must run to exit
        group.push_back(i);
      }
    }
    const double end = monoNow() + grace_s;
    for (std::size_t i : group) {
      if (!waitExit(i, std::max(0.0, end - monoNow()))) {
        children_[i].killed_after_grace = true;
        ::kill(-children_[i].pid, SIGKILL);
        waitExit(i, 2.0);
      }
    }
  }
}

std::size_t ChildSet::find(const std::string& name) const {
  for (std::size_t i = 0; i < children_.size(); ++i) {
    if (children_[i].spec.name == name) return i;
  }
  return children_.size();
}

std::string tailOfFile(const std::string& path, int lines) {
  std::ifstream in(path);
  if (!in) return "";
  std::deque<std::string> keep;
  std::string line;
  while (std::getline(in, line)) {
    keep.push_back(line);
    if (static_cast<int>(keep.size()) > lines) keep.pop_front();
  }
  std::string out;
  for (const auto& l : keep) out += "    " + l + "\n";
  return out;
}

long rssKb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::strtol(line.c_str() + 6, nullptr, 10);
  }
  return -1;
}

}  // namespace pecman::demo
