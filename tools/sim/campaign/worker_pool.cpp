#include "tools/sim/campaign/worker_pool.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <exception>
#include <string>

namespace pecman::sim::campaign {
namespace {

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }

using Clock = std::chrono::steady_clock;

struct Worker {
  pid_t pid = -1;
  int task_fd = -1;    // parent writes trial indices
  int result_fd = -1;  // parent reads rows
  long trial = -1;     // index of the running trial, -1 idle
  long group = -1;     // the (scenario, seed) group it works on
  Clock::time_point deadline;
  std::string buffer;
};

bool writeAll(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

[[noreturn]] void childLoop(int task_fd, int result_fd, const std::vector<TrialKey>& keys,
                            const TrialFn& trial) {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  std::string line;
  char c;
  while (true) {
    line.clear();
    while (true) {
      const ssize_t n = ::read(task_fd, &c, 1);
      if (n == 0) _exit(0);  // parent closed the pipe: done
      if (n < 0) {
        if (errno == EINTR) continue;
        _exit(1);
      }
      if (c == '\n') break;
      line.push_back(c);
    }
    const long index = std::stol(line);
    TrialRow row;
    try {
      row = trial(keys[static_cast<std::size_t>(index)]);
    } catch (const std::exception& e) {
      row.key = keys[static_cast<std::size_t>(index)];
      row.status = "error";
      row.note = e.what();
    }
    if (!writeAll(result_fd, toCsv(row) + "\n")) _exit(1);
  }
}

bool spawn(Worker& w, const std::vector<TrialKey>& keys, const TrialFn& trial,
           const std::vector<Worker>& all) {
  int task[2], result[2];
  if (::pipe(task) != 0) return false;
  if (::pipe(result) != 0) {
    ::close(task[0]);
    ::close(task[1]);
    return false;
  }
  const pid_t pid = ::fork();
  if (pid < 0) return false;
  if (pid == 0) {
    for (const Worker& o : all) {  // the other workers' pipes are not ours
      if (o.task_fd >= 0) ::close(o.task_fd);
      if (o.result_fd >= 0) ::close(o.result_fd);
    }
    ::close(task[1]);
    ::close(result[0]);
    childLoop(task[0], result[1], keys, trial);
  }
  ::close(task[0]);
  ::close(result[1]);
  w.pid = pid;
  w.task_fd = task[1];
  w.result_fd = result[0];
  w.trial = -1;
  w.buffer.clear();
  return true;
}

// Closing the task pipe first lets an idle child see EOF and exit; a busy one
// is killed when `kill_it`.
void reap(Worker& w, bool kill_it) {
  if (w.task_fd >= 0) ::close(w.task_fd);
  if (w.pid > 0) {
    if (kill_it) ::kill(w.pid, SIGKILL);
    int status = 0;
    while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
  if (w.result_fd >= 0) ::close(w.result_fd);
  w = Worker{};
}

TrialRow failedRow(const TrialKey& key, const char* status, const std::string& note) {
  TrialRow r;
  r.key = key;
  r.status = status;
  r.note = note;
  return r;
}

// Hands out trials so that one worker runs the trials of a (scenario, seed)
// group one after the other (consecutive keys with the same scenario and
// seed): its planner cache then builds the group's initial trees once. Whole
// groups go to idle workers in key order; when none is left, a worker helps
// with the rest of another group.
class Dispenser {
 public:
  explicit Dispenser(const std::vector<TrialKey>& keys) {
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (i == 0 || keys[i].scenario != keys[i - 1].scenario || keys[i].seed != keys[i - 1].seed) {
        next_.push_back(i);
        end_.push_back(i);
      }
      ++end_.back();
    }
  }
  /// The next trial for a worker last on `group` (updated), or -1.
  long take(long& group) {
    if (group < 0 || next_[group] >= end_[group]) {
      group = -1;
      while (fresh_ < next_.size() && next_[fresh_] >= end_[fresh_]) ++fresh_;
      if (fresh_ < next_.size()) {
        group = static_cast<long>(fresh_++);
      } else {
        for (std::size_t g = 0; g < next_.size() && group < 0; ++g) {
          if (next_[g] < end_[g]) group = static_cast<long>(g);
        }
        if (group < 0) return -1;
      }
    }
    return static_cast<long>(next_[group]++);
  }

 private:
  std::vector<std::size_t> next_, end_;  // per group: next trial, end
  std::size_t fresh_ = 0;                // groups before it have been started
};

}  // namespace

bool runTrials(const std::vector<TrialKey>& keys, const TrialFn& trial, const RowFn& on_row,
               const PoolOptions& opt) {
  g_stop = 0;
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  struct sigaction old_int {}, old_term {};
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);
  std::signal(SIGPIPE, SIG_IGN);

  const int jobs = std::max(1, std::min<int>(opt.jobs, static_cast<int>(keys.size())));
  std::vector<Worker> workers(static_cast<std::size_t>(jobs));
  std::size_t done = 0;
  Dispenser dispenser(keys);
  bool ok = true;
  const auto timeout = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(opt.trial_timeout_s));
  auto assign = [&](Worker& w) {
    if (g_stop) return;
    if (w.pid < 0 && !spawn(w, keys, trial, workers)) return;
    const long next = dispenser.take(w.group);
    if (next < 0) return;
    w.trial = next;
    w.deadline = Clock::now() + timeout;
    if (!writeAll(w.task_fd, std::to_string(next) + "\n")) w.trial = -1;
  };
  auto finish = [&](Worker& w, const TrialRow& row) {
    w.trial = -1;
    ++done;
    if (!on_row(row)) g_stop = 1;
  };
  for (Worker& w : workers) assign(w);
  while (done < keys.size() && !g_stop) {
    std::vector<pollfd> fds;
    Clock::time_point earliest = Clock::time_point::max();
    for (const Worker& w : workers) {
      if (w.trial >= 0) {
        fds.push_back({w.result_fd, POLLIN, 0});
        earliest = std::min(earliest, w.deadline);
      }
    }
    if (fds.empty()) break;  // could not start any worker
    const auto wait_ms = std::chrono::duration_cast<std::chrono::milliseconds>(earliest - Clock::now()).count();
    const int rc = ::poll(fds.data(), fds.size(), static_cast<int>(std::clamp<long long>(wait_ms, 0, 1000)));
    if (rc < 0 && errno != EINTR) break;
    for (Worker& w : workers) {
      if (w.trial < 0) continue;
      const TrialKey& key = keys[static_cast<std::size_t>(w.trial)];
      char buf[4096];
      bool dead = false;
      for (const pollfd& p : fds) {
        if (p.fd != w.result_fd || !(p.revents & (POLLIN | POLLHUP | POLLERR))) continue;
        const ssize_t n = ::read(w.result_fd, buf, sizeof buf);
        if (n > 0) {
          w.buffer.append(buf, static_cast<std::size_t>(n));
        } else if (n == 0 || errno != EINTR) {
          dead = true;
        }
      }
      const auto nl = w.buffer.find('\n');
      if (nl != std::string::npos) {
        auto row = parseCsv(w.buffer.substr(0, nl));
        w.buffer.erase(0, nl + 1);
        finish(w, row ? row.value() : failedRow(key, "error", "unreadable result: " + row.error().message));
        assign(w);
      } else if (dead) {
        int status = 0;
        ::waitpid(w.pid, &status, 0);
        w.pid = -1;
        const std::string why = WIFSIGNALED(status) ? std::string("signal ") + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")"
                                                    : "exit " + std::to_string(WEXITSTATUS(status));
        reap(w, false);
        if (!g_stop) finish(w, failedRow(key, "crash", why));
        assign(w);
      } else if (Clock::now() > w.deadline) {
        reap(w, true);
        finish(w, failedRow(key, "timeout", "over " + std::to_string(opt.trial_timeout_s) + " s"));
        assign(w);
      }
    }
  }
  ok = !g_stop && done == keys.size();
  for (Worker& w : workers) reap(w, w.trial >= 0);
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  return ok;
}

}  // namespace pecman::sim::campaign
