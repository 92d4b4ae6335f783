// Google Benchmark of what the sim runs, frame after frame, in a flown state (not a test;
// never run by ctest). The stub flies the paper's whole profile in one process, as
// evtol_fly does (config/scenarios/paper_ground.yaml, the stub's controller, the
// paper_profile mission); each benchmark flies on to its phase (untimed) and then times
// 250 frames in sequence (5 s of flight), each as the sim node runs it in lockstep
// (sim_node.cpp): the four RK4 steps, the truth at the frame's end, the state-log row
// (formatted, written to /dev/null), the sensor sample and the powertrain truth. The
// controller's step is not timed (it is the other process's work).
//
// The phases are one flight flown forward, so run them in this file's order (a filter
// that picks a later phase flies the earlier ones untimed):
//   takeoff     frames 10..259: the lift-off (frame 13) and the first 4 m of the climb, the
//               wing at no airspeed in the rotors' slipstream
//   hover       2 s into the hover at 100 m
//   transition  3 s into the tilt transition
//   cruise      fixed-wing at 80 m/s (the first frame at 79.5 m/s or more)
//   ground      1 s after the touchdown at the profile's end, on the gear, disarmed (the
//               rotors running down)
//
// Counters per frame (us): the paper's Table-5 split of the steps (rotor, interference,
// lattice, model; the same profiler hook SimStatus uses) and truth, sensors, log.
// Instructions: tools/bench/flight_instructions.sh, which runs this under callgrind with
// instrumentation only over the timed frames (the client requests below; no-ops outside
// valgrind) and the controller's step left out.
//   build/tests/flight_benchmark      (EVTOL_BLADE_LOOP=scalar: the rotors' scalar blade loop)

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#define CALLGRIND_TOGGLE_COLLECT
#define CALLGRIND_DUMP_STATS_AT(x)
#define RUNNING_ON_VALGRIND 0
#endif

#include "flight_control_stub/controller_config.h"
#include "flight_control_stub/flight_controller.h"
#include "flight_control_stub/mission.h"
#include "idl/contract/powertrain_truth.h"
#include "sim_core/node/frame_clock.h"
#include "sim_core/node/part_timer.h"
#include "sim_core/sim/scenario.h"
#include "sim_core/sim/simulation.h"
#include "sim_core/sim/state_log.h"

namespace evtol {
namespace {

constexpr int kFramesPerPhase = 250;

std::string source(const std::string& path) { return std::string(EVTOL_SOURCE_DIR) + "/" + path; }

// One flight, flown forward by the benchmarks in turn.
struct Flight {
  Simulation sim{load_scenario_file(source("config/scenarios/paper_ground.yaml"))};
  fcs::FlightController fc{fcs::load_controller_config(source("config/controllers/paper_evtol_stub.yaml")),
                           fcs::load_mission_file(source("config/missions/paper_profile.yaml"))};
  std::FILE* log = std::fopen("/dev/null", "w");
  PowertrainTruth powertrain;
  fcs::Mode mode = fcs::Mode::kOnGround;
  double mode_since_s = 0.0;
  bool flown = false;  // has been in a mode past the take-off
  Flight() {
    // EVTOL_BLADE_LOOP=scalar: the rotors' scalar blade loop (the AVX2 row otherwise, where
    // the CPU has it), for the before/after of docs/performance.md.
    if (const char* loop = std::getenv("EVTOL_BLADE_LOOP"); loop != nullptr && std::string(loop) == "scalar") {
      sim.use_blade_loop(BladeLoop::kScalar);
    }
    write_state_log_header(log, sim.aircraft());
  }
  ~Flight() { std::fclose(log); }
  double time_s() const { return static_cast<double>(sim.time_ns()) * 1e-9; }

  // The controller's answer to the current frame's sample (evtol_fly's loop: disarmed, the
  // rotors' drives get no command).
  AircraftControls command() {
    const fcs::ControllerOutput& out = fc.step(sim.sensors());
    if (out.mode != mode) mode = out.mode, mode_since_s = time_s();
    flown = flown || (mode != fcs::Mode::kOnGround && mode != fcs::Mode::kTakeoff);
    AircraftControls u = out.controls;
    if (!out.armed) std::fill(u.rotor_speed_radps.begin(), u.rotor_speed_radps.end(), 0.0);
    return u;
  }
  // The frame's end as the node has it: the truth (published with the next sample), the
  // log row, the next sample, the powertrain truth.
  void frame_end(const AircraftControls& u) {
    benchmark::DoNotOptimize(sim.truth());
    write_state_log_row(log, sim, u);
    benchmark::DoNotOptimize(sim.sensors());
    benchmark::DoNotOptimize(sim.powertrain_truth(powertrain));
  }
  void fly_untimed() {
    const AircraftControls u = command();
    sim.set_controls(u);
    sim.step_frame();
    frame_end(u);
  }
};

Flight& flight() {
  static Flight f;
  return f;
}

template <class Reached>
void FlownFrames(benchmark::State& state, const char* phase, Reached reached) {
  Flight& f = flight();
  for (int guard = 0; !reached(f); ++guard) {
    if (guard > 60000) {
      state.SkipWithError("the phase was never reached");
      return;
    }
    f.fly_untimed();
  }
  PartTimer parts;
  const bool timed_parts = RUNNING_ON_VALGRIND == 0;  // no clock reads in the instruction counts
  if (timed_parts) f.sim.set_profiler(&parts);
  std::int64_t ns[7] = {};  // rotor, interference, lattice, model, truth, log, sensors
  CALLGRIND_START_INSTRUMENTATION;
  for (auto _ : state) {
    CALLGRIND_TOGGLE_COLLECT;
    state.PauseTiming();
    const AircraftControls u = f.command();
    state.ResumeTiming();
    CALLGRIND_TOGGLE_COLLECT;
    f.sim.set_controls(u);
    if (timed_parts) {
      parts.clear();
      const std::int64_t t0 = monotonic_ns();
      f.sim.step_frame();
      parts.stop();
      const std::int64_t t1 = monotonic_ns();
      benchmark::DoNotOptimize(f.sim.truth());
      const std::int64_t t2 = monotonic_ns();
      write_state_log_row(f.log, f.sim, u);
      const std::int64_t t3 = monotonic_ns();
      benchmark::DoNotOptimize(f.sim.sensors());
      benchmark::DoNotOptimize(f.sim.powertrain_truth(f.powertrain));
      const std::int64_t t4 = monotonic_ns();
      const std::int64_t steps[4] = {parts.ns(ModelPart::kRotorAero), parts.ns(ModelPart::kInterference),
                                     parts.ns(ModelPart::kLattice), parts.ns(ModelPart::kModelSolution)};
      for (int i = 0; i < 3; ++i) ns[i] += steps[i];
      ns[3] += (t1 - t0) - steps[0] - steps[1] - steps[2];  // as FrameStats: the rest of the steps
      ns[4] += t2 - t1;
      ns[5] += t3 - t2;
      ns[6] += t4 - t3;
    } else {
      f.sim.step_frame();
      f.frame_end(u);
    }
  }
  CALLGRIND_DUMP_STATS_AT(phase);
  CALLGRIND_STOP_INSTRUMENTATION;
  f.sim.set_profiler(nullptr);
  const char* names[7] = {"rotor_us", "interference_us", "lattice_us", "model_us", "truth_us", "log_us", "sensors_us"};
  for (int i = 0; i < 7; ++i) {
    state.counters[names[i]] = benchmark::Counter(static_cast<double>(ns[i]) * 1e-3, benchmark::Counter::kAvgIterations);
  }
  state.counters["t_s"] = f.time_s();  // where the phase's frames ended
}

void Takeoff(benchmark::State& s) {
  FlownFrames(s, "takeoff", [](const Flight& f) { return f.sim.frame() >= 10; });
}
void Hover(benchmark::State& s) {
  FlownFrames(s, "hover", [](const Flight& f) { return f.mode == fcs::Mode::kHover && f.time_s() >= f.mode_since_s + 2.0; });
}
void Transition(benchmark::State& s) {
  FlownFrames(s, "transition",
              [](const Flight& f) { return f.mode == fcs::Mode::kTransition && f.time_s() >= f.mode_since_s + 3.0; });
}
void Cruise(benchmark::State& s) {
  FlownFrames(s, "cruise", [](Flight& f) {
    return f.mode == fcs::Mode::kFixedWing && f.sim.truth().true_airspeed_mps >= 79.5;
  });
}
void Ground(benchmark::State& s) {
  FlownFrames(s, "ground",
              [](const Flight& f) { return f.flown && f.mode == fcs::Mode::kOnGround && f.time_s() >= f.mode_since_s + 1.0; });
}
BENCHMARK(Takeoff)->Name("FlownFrames/takeoff")->Iterations(kFramesPerPhase)->Unit(benchmark::kMicrosecond);
BENCHMARK(Hover)->Name("FlownFrames/hover")->Iterations(kFramesPerPhase)->Unit(benchmark::kMicrosecond);
BENCHMARK(Transition)->Name("FlownFrames/transition")->Iterations(kFramesPerPhase)->Unit(benchmark::kMicrosecond);
BENCHMARK(Cruise)->Name("FlownFrames/cruise")->Iterations(kFramesPerPhase)->Unit(benchmark::kMicrosecond);
BENCHMARK(Ground)->Name("FlownFrames/ground")->Iterations(kFramesPerPhase)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace evtol

BENCHMARK_MAIN();
