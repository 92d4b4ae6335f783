#include "sim_core/node/frame_stats.h"

#include <spdlog/spdlog.h>

namespace evtol {

void FrameStats::record_compute(const PartTimer& timer, std::int64_t frame_ns) {
  const double rotor = static_cast<double>(timer.ns(ModelPart::kRotorAero)) * 1e-6;
  const double interf = static_cast<double>(timer.ns(ModelPart::kInterference)) * 1e-6;
  const double lattice = static_cast<double>(timer.ns(ModelPart::kLattice)) * 1e-6;
  const double total = static_cast<double>(frame_ns) * 1e-6;
  last_ms = {rotor, interf, lattice, std::max(0.0, total - rotor - interf - lattice), total};
  for (int i = 0; i < 5; ++i) sum_ms[i] += last_ms[i];
  ++timed_frames;
  max_compute_ms = std::max(max_compute_ms, total);
}

std::array<double, 5> FrameStats::mean_ms() const {
  std::array<double, 5> mean{};
  if (timed_frames) {
    for (int i = 0; i < 5; ++i) mean[i] = sum_ms[i] / static_cast<double>(timed_frames);
  }
  return mean;
}

void FrameStats::report(std::uint64_t frames_run, std::int64_t sim_time_ns, std::uint64_t late_commands) {
  const std::array<double, 5> mean = mean_ms();
  spdlog::info("frames run {}, sim time {:.3f} s; compute per frame mean {:.3f} ms (rotor aero {:.3f}, "
               "interference {:.3f}, lattice {:.3f}, model solution {:.3f}), max {:.3f} ms",
               frames_run, static_cast<double>(sim_time_ns) * 1e-9, mean[kComputeFrame], mean[kComputeRotor],
               mean[kComputeInterference], mean[kComputeLattice], mean[kComputeModelSolution], max_compute_ms);
  spdlog::info("commands: round trip p50 {:.3f} ms p99 {:.3f} ms (n {}); late {}, missed {}, timeouts {}, "
               "rejected {}; overruns {}",
               round_trip_ms.percentile(0.5), round_trip_ms.percentile(0.99), round_trip_ms.total(), late_commands,
               missed, timeouts, bad_commands, overruns);
  if (period_jitter_ms.count()) {
    spdlog::info("realtime frame period jitter p50 {:.3f} ms p99 {:.3f} ms max {:.3f} ms (n {})",
                 period_jitter_ms.percentile(0.5), period_jitter_ms.percentile(0.99), period_jitter_ms.max(),
                 period_jitter_ms.count());
  }
}

}  // namespace evtol
