// Runs pecman-central as a child process for the fleet integration tests:
// writes a config into a temporary folder, forks/execs the binary, and on
// destruction sends SIGTERM and reaps it (so a failing test never leaves it
// running). With `capture` its stdout and stderr go to a file instead, read
// back (and printed) by stop(): output().
#pragma once

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace pecman::fleet_testing {

class CentralProcess {
 public:
  /// `yaml` is the whole config (it should set dds.domain_id).
  /// `extra`: more command-line arguments (e.g. --state FILE).
  explicit CentralProcess(const std::string& yaml, const char* log_level = "info",
                          const std::vector<std::string>& extra = {}, bool capture = false) {
    char dir[] = "/tmp/pecman-fleet-it-XXXXXX";
    if (mkdtemp(dir) == nullptr) return;
    dir_ = dir;
    config_ = dir_ + "/central.yaml";
    std::ofstream(config_) << yaml;
    std::vector<std::string> args = {PECMAN_CENTRAL_EXE, "--config", config_, "--log-level", log_level};
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (capture) log_ = dir_ + "/central.log";
    pid_ = fork();
    if (pid_ == 0) {
      if (capture) {
        const int fd = open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd < 0) _exit(126);
        dup2(fd, 1);
        dup2(fd, 2);
        close(fd);
      }
      execv(PECMAN_CENTRAL_EXE, argv.data());
      _exit(127);
    }
  }
  ~CentralProcess() { stop(); }
  CentralProcess(const CentralProcess&) = delete;
  CentralProcess& operator=(const CentralProcess&) = delete;

  bool started() const { return pid_ > 0; }
  /// SIGTERM + wait; returns the exit status (-1 if not running).
  int stop() {
    if (pid_ <= 0) return -1;
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    if (!log_.empty()) {
      std::ostringstream text;
      text << std::ifstream(log_).rdbuf();
      output_ = text.str();
      std::fputs(output_.c_str(), stdout);
      std::remove(log_.c_str());
    }
    std::remove(config_.c_str());
    rmdir(dir_.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  /// True while the child has not exited.
  /// With `capture`: everything the server printed (after stop()).
  const std::string& output() const { return output_; }
  bool running() const {
    if (pid_ <= 0) return false;
    int status = 0;
    return waitpid(pid_, &status, WNOHANG) == 0;
  }

 private:
  std::string dir_, config_, log_, output_;
  pid_t pid_ = -1;
};

}  // namespace pecman::fleet_testing
