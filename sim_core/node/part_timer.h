#pragma once
// The paper's Table 5 timing: the physics calls enter(part) (DerivativeProfiler, no clock
// in the library); the clock lives here, in the node.

#include <algorithm>
#include <cstdint>
#include <iterator>

#include "sim_core/aircraft/aircraft.h"
#include "sim_core/node/frame_clock.h"

namespace evtol {

class PartTimer : public DerivativeProfiler {
 public:
  void enter(ModelPart part) override {
    const std::int64_t now = monotonic_ns();
    close(now);
    current_ = static_cast<int>(part);
    since_ = now;
  }
  void stop() { close(monotonic_ns()), current_ = -1; }
  // Starts a frame's timing afresh: nothing before it (truth, waiting) is counted.
  void clear() {
    std::fill(std::begin(ns_), std::end(ns_), 0);
    current_ = -1;
  }
  std::int64_t ns(ModelPart p) const { return ns_[static_cast<int>(p)]; }

 private:
  void close(std::int64_t now) {
    if (current_ >= 0) ns_[current_] += now - since_;
  }
  int current_ = -1;
  std::int64_t since_ = 0;
  std::int64_t ns_[4] = {};
};

}  // namespace evtol
