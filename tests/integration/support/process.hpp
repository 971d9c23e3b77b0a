// Child processes for the integration tests: start a binary with its output
// in a log file, wait for it with a timeout.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace pecman::test_support {

/// Starts args[0] (a path) with args, stdout and stderr to `log`
/// (truncated), the test's environment plus `extra_env` ("KEY=VALUE").
/// Returns the pid, or -1 if it could not be started.
pid_t spawnLogged(const std::vector<std::string>& args, const std::string& log,
                  const std::vector<std::string>& extra_env = {});

/// Waits up to `timeout_s` for `pid` to exit and reaps it. Returns its exit
/// status (128 + signal if killed), or -1 if it is still running. `took_s`
/// (optional) receives the time it took.
int waitExit(pid_t pid, double timeout_s, double* took_s = nullptr);

/// A pidfd for `pid` (close-on-exec), or -1 with errno set. Calls the
/// pidfd_open system call directly rather than glibc's wrapper: Debian 12's
/// libc6-dev up to 2.36-9+deb12u14 ships a <sys/pidfd.h> without
/// __BEGIN_DECLS, so C++ callers of its pidfd_open reference a C++-mangled
/// symbol that no library defines (issue 13; tests/unit/support checks it).
int pidfdOpen(pid_t pid);

/// The whole file as text (empty if it cannot be read: a missing log).
std::string slurp(const std::string& path);

}  // namespace pecman::test_support
