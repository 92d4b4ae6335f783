// Google Benchmark for the vortex-particle kernel (not a test; never run by ctest).
//   build/tests/vpm_benchmark
//   valgrind --tool=callgrind build/tests/vpm_benchmark --benchmark_filter='VpmInteractions/4096/1'
//       --benchmark_min_time=0.01   (instruction counts, repeatable on a noisy machine)
// Reports particle-particle interactions (one source acting on one target: velocity,
// stretching and vorticity, as ParticleStepper::step evaluates them) per second, and
// per second per thread.

#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "sim_core/vpm/particle_field.h"

namespace evtol::vpm {
namespace {

ParticleField wake_like_field(int n) {
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ParticleField f;
  for (int i = 0; i < n; ++i) f.add({u(gen), u(gen), 3.0 * u(gen)}, {u(gen), u(gen), u(gen)}, 0.25);
  return f;
}

// Arguments: particle count, threads.
void VpmInteractions(benchmark::State& state) {
  const ParticleField f = wake_like_field(static_cast<int>(state.range(0)));
  const int threads = static_cast<int>(state.range(1));
  std::vector<Vec3> t(f.size()), a(f.size()), u(f.size()), g(f.size()), w(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    t[i] = f.position(i);
    a[i] = f.alpha(i);
  }
  for (auto _ : state) {
    induced_velocity(f, t, u, a, g, threads, w);
    benchmark::DoNotOptimize(u.data());
    benchmark::ClobberMemory();
  }
  const double per_iter = static_cast<double>(f.size()) * static_cast<double>(f.size());
  state.counters["interactions_per_s"] =
      benchmark::Counter(per_iter * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["per_s_per_thread"] = benchmark::Counter(
      per_iter * static_cast<double>(state.iterations()) / threads, benchmark::Counter::kIsRate);
}
BENCHMARK(VpmInteractions)->Args({4096, 1})->Args({4096, 2})->Args({16384, 2})->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace evtol::vpm

BENCHMARK_MAIN();
