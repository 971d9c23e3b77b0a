// A small leveled logger to stderr (no dependency).
//
// Each line: "2026-12-13T13:26:11.123Z W [plan-robot1] text". The thread tag
// is the calling thread's name (pthread_getname_np), so every server thread
// names itself first (setThreadName). One write(2) per line, so lines from
// several threads never interleave. The level threshold is process-wide
// (atomic; setLevel from any thread).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "shared/core/result.hpp"

namespace pecman::fleet::log {

enum class Level : std::uint8_t { kDebug = 0, kInfo = 1, kWarn = 2, kError = 3, kOff = 4 };

/// "debug", "info", "warn", "error", "off".
core::Result<Level> parseLevel(std::string_view name);
void setLevel(Level level);
Level level();
bool enabled(Level level);

/// Writes one line if `level` is enabled.
void write(Level level, std::string_view text);

inline void debug(std::string_view t) { write(Level::kDebug, t); }
inline void info(std::string_view t) { write(Level::kInfo, t); }
inline void warn(std::string_view t) { write(Level::kWarn, t); }
inline void error(std::string_view t) { write(Level::kError, t); }

/// Names the calling thread (Linux: at most 15 characters; longer names are
/// cut). Shown by the logger, top -H, gdb and /proc/<pid>/task/*/comm.
void setThreadName(std::string_view name);
std::string threadName();

}  // namespace pecman::fleet::log
