// Progress output for long runs: a single self-updating bar with rate and ETA
// on a terminal, plain periodic lines otherwise (logs, CI).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace pecman::sim::campaign {

class Progress {
 public:
  Progress(std::size_t total, std::FILE* out);
  /// Call after each finished item; `extra` is shown after the counts.
  void update(std::size_t done, const std::string& extra);
  void finish(std::size_t done, const std::string& extra);

 private:
  void draw(std::size_t done, const std::string& extra, bool final);
  std::size_t total_;
  std::FILE* out_;
  bool tty_;
  std::chrono::steady_clock::time_point start_, last_;
};

/// "1h02m", "3m07s", "12s".
std::string formatDuration(double seconds);

}  // namespace pecman::sim::campaign
