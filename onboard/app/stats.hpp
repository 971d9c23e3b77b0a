// Histogram: fixed-bin latency histogram for the control loop's own
// measurements (period jitter, e-stop latency). add() is O(1), lock-free of
// any shared state and allocation-free (bins are inline). Single writer;
// read it only after the writer thread has been joined.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace pecman::onboard::app {

class Histogram {
 public:
  static constexpr double kBin = 2e-6;          ///< [s] bin width
  static constexpr std::size_t kBins = 10000;   ///< covers 0..20 ms; above goes to overflow

  void add(double seconds);
  std::uint64_t count() const { return count_; }
  double max() const { return max_; }
  double mean() const { return count_ ? sum_ / static_cast<double>(count_) : 0.0; }
  /// Upper edge of the bin holding quantile q (0..1) [s]; max() for the overflow.
  double quantile(double q) const;
  /// "n=.. p50=..us p99=..us max=..us"
  std::string summary() const;

 private:
  std::array<std::uint32_t, kBins> bins_{};
  std::uint64_t overflow_ = 0;
  std::uint64_t count_ = 0;
  double max_ = 0.0;
  double sum_ = 0.0;
};

}  // namespace pecman::onboard::app
