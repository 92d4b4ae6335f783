#pragma once
// Percentiles of a bounded sample window (the last `capacity` values), for the
// round-trip and jitter figures the sim reports. Storage is fixed at construction.

#include <algorithm>
#include <cstddef>
#include <vector>

namespace evtol {

class LatencyStats {
 public:
  explicit LatencyStats(std::size_t capacity) : ring_(capacity), scratch_(capacity) {}

  void add(double v) {
    ring_[next_] = v;
    next_ = (next_ + 1) % ring_.size();
    if (count_ < ring_.size()) ++count_;
    ++total_;
  }
  std::size_t count() const { return count_; }
  std::size_t total() const { return total_; }

  // p in [0, 1]; nearest-rank on the window; 0 when empty.
  double percentile(double p) {
    if (count_ == 0) return 0.0;
    std::copy(ring_.begin(), ring_.begin() + static_cast<std::ptrdiff_t>(count_), scratch_.begin());
    const auto end = scratch_.begin() + static_cast<std::ptrdiff_t>(count_);
    const std::size_t rank = std::min(count_ - 1, static_cast<std::size_t>(p * static_cast<double>(count_)));
    std::nth_element(scratch_.begin(), scratch_.begin() + static_cast<std::ptrdiff_t>(rank), end);
    return scratch_[rank];
  }
  double max() const {
    return count_ ? *std::max_element(ring_.begin(), ring_.begin() + static_cast<std::ptrdiff_t>(count_)) : 0.0;
  }

 private:
  std::vector<double> ring_, scratch_;
  std::size_t next_ = 0, count_ = 0, total_ = 0;
};

}  // namespace evtol
