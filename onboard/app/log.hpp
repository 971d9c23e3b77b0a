// Logger: leveled lines on stderr ("pecman-onboard[robot1] warn: ..."),
// which systemd's journal collects. Each line is formatted into a stack
// buffer and written with one write(2), so lines from different threads
// never interleave. Not for the control loop: it reports through its
// StatusSnapshot and the DDS thread logs the changes.
#pragma once

#include <atomic>
#include <cstdarg>
#include <string>

#include "onboard/app/config.hpp"

namespace pecman::onboard::app {

class Logger {
 public:
  explicit Logger(std::string prefix = "pecman-onboard", LogLevel level = LogLevel::kInfo)
      : prefix_(std::move(prefix)), level_(level) {}
  void setLevel(LogLevel l) { level_.store(l, std::memory_order_relaxed); }
  void setPrefix(std::string p) { prefix_ = std::move(p); }  // before threads start
  bool enabled(LogLevel l) const { return l <= level_.load(std::memory_order_relaxed); }

  [[gnu::format(printf, 3, 4)]] void log(LogLevel l, const char* fmt, ...) const;
  [[gnu::format(printf, 2, 3)]] void error(const char* fmt, ...) const;
  [[gnu::format(printf, 2, 3)]] void warn(const char* fmt, ...) const;
  [[gnu::format(printf, 2, 3)]] void info(const char* fmt, ...) const;
  [[gnu::format(printf, 2, 3)]] void debug(const char* fmt, ...) const;

 private:
  void vlog(LogLevel l, const char* fmt, va_list ap) const;
  std::string prefix_;
  std::atomic<LogLevel> level_;
};

}  // namespace pecman::onboard::app
