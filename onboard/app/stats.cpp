#include "onboard/app/stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pecman::onboard::app {

void Histogram::add(double s) {
  if (!std::isfinite(s)) return;
  if (s < 0.0) s = 0.0;
  ++count_;
  sum_ += s;
  max_ = std::max(max_, s);
  const double b = s / kBin;
  if (b >= static_cast<double>(kBins)) {
    ++overflow_;
  } else {
    ++bins_[static_cast<std::size_t>(b)];
  }
}

double Histogram::quantile(double q) const {
  if (count_ == 0) return 0.0;
  const auto want = static_cast<std::uint64_t>(std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_)));
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < kBins; ++i) {
    seen += bins_[i];
    if (seen >= std::max<std::uint64_t>(want, 1)) return std::min(max_, (static_cast<double>(i) + 1.0) * kBin);
  }
  return max_;
}

std::string Histogram::summary() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "n=%llu p50=%.0fus p99=%.0fus max=%.0fus mean=%.0fus",
                static_cast<unsigned long long>(count_), quantile(0.5) * 1e6, quantile(0.99) * 1e6,
                max_ * 1e6, mean() * 1e6);
  return buf;
}

}  // namespace pecman::onboard::app
