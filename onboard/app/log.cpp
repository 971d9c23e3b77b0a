#include "onboard/app/log.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace pecman::onboard::app {

void Logger::vlog(LogLevel l, const char* fmt, va_list ap) const {
  if (!enabled(l)) return;
  char buf[1024];
  int n = std::snprintf(buf, sizeof buf, "%s %s: ", prefix_.c_str(), toString(l));
  if (n < 0) return;
  const int m = std::vsnprintf(buf + n, sizeof buf - static_cast<std::size_t>(n) - 1, fmt, ap);
  if (m > 0) n += std::min(m, static_cast<int>(sizeof buf) - n - 2);
  buf[n++] = '\n';
  [[maybe_unused]] const ssize_t w = ::write(STDERR_FILENO, buf, static_cast<std::size_t>(n));
}

#define PECMAN_LOG_FN(name, level)             \
  void Logger::name(const char* fmt, ...) const { \
    va_list ap;                                \
    va_start(ap, fmt);                         \
    vlog(level, fmt, ap);                      \
    va_end(ap);                                \
  }
PECMAN_LOG_FN(error, LogLevel::kError)
PECMAN_LOG_FN(warn, LogLevel::kWarn)
PECMAN_LOG_FN(info, LogLevel::kInfo)
PECMAN_LOG_FN(debug, LogLevel::kDebug)
#undef PECMAN_LOG_FN

void Logger::log(LogLevel l, const char* fmt, ...) const {
  va_list ap;
  va_start(ap, fmt);
  vlog(l, fmt, ap);
  va_end(ap);
}

}  // namespace pecman::onboard::app
