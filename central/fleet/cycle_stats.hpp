// CycleStats: latency samples of periodic cycles (p50/p99/max) and missed
// slots. Not thread-safe: one per thread, merged afterwards.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace pecman::fleet {

class CycleStats {
 public:
  explicit CycleStats(std::size_t reserve = 0) { us_.reserve(reserve); }
  void add(double micros) { us_.push_back(micros); }
  void addDropped(std::uint64_t n = 1) { dropped_ += n; }
  void merge(const CycleStats& o) {
    us_.insert(us_.end(), o.us_.begin(), o.us_.end());
    dropped_ += o.dropped_;
  }
  std::size_t count() const { return us_.size(); }
  std::uint64_t dropped() const { return dropped_; }
  /// q in [0, 1]; 0 if empty. Sorts a copy (call rarely).
  double quantile(double q) const {
    if (us_.empty()) return 0.0;
    std::vector<double> v = us_;
    const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
  }
  double max() const { return us_.empty() ? 0.0 : *std::max_element(us_.begin(), us_.end()); }

 private:
  std::vector<double> us_;
  std::uint64_t dropped_ = 0;
};

}  // namespace pecman::fleet
