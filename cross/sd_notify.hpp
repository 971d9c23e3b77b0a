// systemd service notifications (sd_notify protocol) without libsystemd.
//
// systemd passes a unix datagram socket in NOTIFY_SOCKET (an absolute path,
// or "@name" for the abstract namespace) to Type=notify services; a service
// sends newline-separated "KEY=VALUE" assignments to it:
//   "READY=1"      start-up finished (the unit becomes active),
//   "WATCHDOG=1"   keep-alive; must arrive within WatchdogSec or systemd
//                  kills and (with Restart=on-failure) restarts the service,
//   "STOPPING=1", "STATUS=free text", "WATCHDOG=trigger" (abort now).
// pecman-onboard calls sdNotify("READY=1") once its loops run and then
// sdNotify("WATCHDOG=1") from the control loop every watchdogInterval()/2.
//
// Thread safety: every call opens, uses and closes its own socket; no state
// is shared, so any thread may call at any time. No heap allocation unless
// an error message is built; one sendmsg() system call per notification.
#pragma once

#include <chrono>
#include <optional>
#include <string_view>

#include "shared/core/result.hpp"

namespace pecman::cross {

// Sends `state` to the socket named by $NOTIFY_SOCKET. Returns false when
// NOTIFY_SOCKET is unset or empty (not started by systemd: nothing to do),
// true when sent, an Error naming NOTIFY_SOCKET when it is malformed or the
// send fails.
core::Result<bool> sdNotify(std::string_view state);

// Sends `state` to `address` ("/abs/path" or "@abstract-name").
core::Result<void> sdNotifyTo(std::string_view address, std::string_view state);

// The watchdog period systemd expects keep-alives within (WatchdogSec), from
// $WATCHDOG_USEC and $WATCHDOG_PID; std::nullopt when no watchdog is set up
// for this process.
core::Result<std::optional<std::chrono::microseconds>> watchdogInterval();

// Pure part of watchdogInterval(): `usec` and `pid` are the variables' values
// (nullptr = unset), `self_pid` this process' id. A WATCHDOG_PID naming
// another process means "not for us" (nullopt). WATCHDOG_USEC must be a
// positive decimal integer (microseconds), WATCHDOG_PID a positive integer.
core::Result<std::optional<std::chrono::microseconds>> parseWatchdog(const char* usec,
                                                                    const char* pid,
                                                                    long self_pid);

}  // namespace pecman::cross
