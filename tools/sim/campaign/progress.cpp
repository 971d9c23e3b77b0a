#include "tools/sim/campaign/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pecman::sim::campaign {

std::string formatDuration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = static_cast<long>(s + 0.5);
  char b[32];
  if (t >= 3600) {
    std::snprintf(b, sizeof b, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  } else if (t >= 60) {
    std::snprintf(b, sizeof b, "%ldm%02lds", t / 60, t % 60);
  } else {
    std::snprintf(b, sizeof b, "%lds", t);
  }
  return b;
}

Progress::Progress(std::size_t total, std::FILE* out)
    : total_(total), out_(out), tty_(::isatty(::fileno(out)) != 0),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

void Progress::update(std::size_t done, const std::string& extra) {
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  // A terminal redraws twice a second; logs get a line every 30 s.
  if (since < (tty_ ? 0.5 : 30.0) && done < total_) return;
  last_ = now;
  draw(done, extra, false);
}

void Progress::finish(std::size_t done, const std::string& extra) { draw(done, extra, true); }

void Progress::draw(std::size_t done, const std::string& extra, bool final) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - std::min(done, total_)) / rate
                              : std::numeric_limits<double>::quiet_NaN();
  const double frac = total_ ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  if (tty_) {
    constexpr int kWidth = 28;
    const int filled = static_cast<int>(frac * kWidth);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::fprintf(out_, "\r[%s] %zu/%zu %5.1f%%  %.2f trials/s  elapsed %s  ETA %s  %s\033[K", bar.c_str(),
                 done, total_, 100.0 * frac, rate, formatDuration(elapsed).c_str(),
                 final ? "0s" : formatDuration(eta).c_str(), extra.c_str());
    if (final) std::fputc('\n', out_);
  } else {
    std::fprintf(out_, "progress: %zu/%zu (%.1f%%), %.2f trials/s, elapsed %s, ETA %s, %s\n", done,
                 total_, 100.0 * frac, rate, formatDuration(elapsed).c_str(),
                 final ? "0s" : formatDuration(eta).c_str(), extra.c_str());
  }
  std::fflush(out_);
}

}  // namespace pecman::sim::campaign
