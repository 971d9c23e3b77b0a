// Children of the demo launcher: start, watch and stop the system's processes.
//
// Design: every child is forked into its own process group (so a Ctrl-C at
// the terminal reaches only the launcher, which then stops the children in
// order) with PR_SET_PDEATHSIG = SIGTERM (so a launcher killed with SIGKILL
// still takes its children down: no orphans). stdout and stderr go to one
// log file (appended, so a restarted child continues its log after a marker
// line). The launcher's blocked signal mask is cleared in the child before
// exec. Exits are collected with waitpid(WNOHANG) from the launcher's loop
// (it wakes on SIGCHLD through a signalfd). Single-threaded: only the
// launcher's main thread uses a ChildSet.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

#include "shared/core/result.hpp"

namespace pecman::demo {

struct ChildSpec {
  std::string name;               ///< "central", "world", "onboard-robot1", "motor-robot1"
  std::vector<std::string> argv;  ///< argv[0] is the executable path
  std::vector<std::string> env;   ///< extra "KEY=VALUE" entries on top of the launcher's environment
  std::string log_path;
  int stage = 0;                  ///< stop order: lower stages are stopped (and waited for) first
};

struct Child {
  ChildSpec spec;
  pid_t pid = -1;                 ///< -1: not running
  int starts = 0;
  bool expected_exit = false;     ///< a fault or the shutdown stopped it (not a failure)
  bool fault_killed = false;      ///< the last incarnation was killed by an injected fault
  bool exited = false;
  int exit_code = -1;             ///< WEXITSTATUS, or -1 if killed by a signal
  int exit_signal = 0;            ///< the signal that ended it, 0 if it exited
  double stop_seconds = -1.0;     ///< SIGTERM -> exit, last shutdown
  bool killed_after_grace = false;
};

class ChildSet {
 public:
  ChildSet() = default;
  ChildSet(const ChildSet&) = delete;
  ChildSet& operator=(const ChildSet&) = delete;
  ~ChildSet();  ///< SIGKILLs whatever is still running (last resort)

  /// Adds and starts a child. Error if fork/exec set-up fails (an exec
  /// failure shows as exit code 127 and a line in the child's log).
  core::Result<std::size_t> start(ChildSpec spec);
  /// Starts child `i` again (after it exited).
  core::Result<void> restart(std::size_t i);
  /// Sends `sig` to child `i` (if running); marks the exit as expected when asked.
  bool signal(std::size_t i, int sig, bool expected);
  /// Collects every exited child. Returns the indices that exited now.
  std::vector<std::size_t> reap();
  /// Waits (reaping, 5 ms steps) until child `i` exited or `timeout_s` passed.
  bool waitExit(std::size_t i, double timeout_s);
  /// SIGTERM by stage (lowest first), waiting up to `grace_s` per stage,
  /// then SIGKILL for stragglers. Records stop times.
  void stopAll(double grace_s);

  std::size_t find(const std::string& name) const;  ///< index or size() if none
  std::size_t size() const { return children_.size(); }
  Child& operator[](std::size_t i) { return children_[i]; }
  const Child& operator[](std::size_t i) const { return children_[i]; }
  const std::vector<Child>& all() const { return children_; }

 private:
  core::Result<void> spawn(Child& c);
  void recordExit(Child& c, int status);
  std::vector<Child> children_;
  std::vector<double> term_sent_;  // monotonic time of the last SIGTERM per child
};

/// The last `lines` lines of a text file ("" if unreadable).
std::string tailOfFile(const std::string& path, int lines);
/// Resident set size of a process [kB] from /proc/<pid>/status (VmRSS), -1 if gone.
long rssKb(pid_t pid);
/// CLOCK_MONOTONIC seconds.
double monoNow();
/// CLOCK_REALTIME seconds.
double realNow();

}  // namespace pecman::demo
