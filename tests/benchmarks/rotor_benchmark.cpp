// Google Benchmark for the rotor hot path (not a test; never run by ctest).
//   build/tests/rotor_benchmark
//   valgrind --tool=callgrind build/tests/rotor_benchmark --benchmark_filter=RotorEvaluate
//       --benchmark_min_time=0.01   (instruction counts, repeatable on a noisy machine)

#include <cstdlib>
#include <span>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "sim_core/aircraft/aircraft.h"
#include "sim_core/aircraft/aircraft_config.h"
#include "sim_core/components/vortex_lattice.h"
#include "sim_core/config/rotor_config.h"
#include "sim_core/dynamics/rk4.h"
#include "sim_core/math/units.h"

namespace evtol {
namespace {

// The aircraft benchmarks' blade loop: EVTOL_BLADE_LOOP=scalar for the scalar loop, else the
// rotor's own choice (AVX2 where the CPU has it).
BladeLoop blade_loop_from_environment() {
  const char* loop = std::getenv("EVTOL_BLADE_LOOP");
  if (loop != nullptr && std::string(loop) == "scalar") return BladeLoop::kScalar;
  return blade_row_avx2_supported() ? BladeLoop::kAvx2 : BladeLoop::kScalar;
}

const RotorParams& paper_rotor() {
  static const RotorParams p =
      load_rotor_file(std::string(EVTOL_SOURCE_DIR) + "/config/rotors/paper_rotor.yaml");
  return p;
}

RotorInput transition_input() {
  RotorInput in;
  in.omega_radps = 100.0;
  in.collective_rad = deg_to_rad(12.0);
  in.vel_hub_mps = Vec3(25.0, 0.0, -15.0);  // oblique flow, as in tilt transition
  in.omega_hub_radps = Vec3(0.05, -0.1, 0.02);
  in.density_kgpm3 = 1.225;
  in.speed_of_sound_mps = 340.3;
  return in;
}

// One evaluation of the paper's rotor: 5 blades x 18 elements, loads and the
// inflow derivative (what RK4 calls four times per 5 ms step, six rotors).
// Argument 1: with an external velocity per element (the interference hook in use).
// Argument 2: the blade loop, 0 scalar, 1 AVX2 (blade_row.h; skipped where the CPU has none).
void RotorEvaluate(benchmark::State& state) {
  Rotor rotor(paper_rotor());
  if (state.range(1) == 1 && !blade_row_avx2_supported()) {
    state.SkipWithError("no AVX2 and FMA on this CPU");
    return;
  }
  rotor.use_blade_loop(state.range(1) == 1 ? BladeLoop::kAvx2 : BladeLoop::kScalar);
  RotorInput in = transition_input();
  std::vector<Vec3> ext(5 * 18, Vec3(0.0, 0.0, 3.0));
  if (state.range(0) == 1) in.vel_external_hub_mps = ext;
  std::vector<double> x(static_cast<std::size_t>(rotor.state_size())), xd(x.size());
  x[0] = 0.3;
  rotor.write_uniform_inflow({0.06, 0.01, -0.005}, x.data());
  RotorOutput out;
  for (auto _ : state) {
    x[0] += 0.01;
    rotor.evaluate(in, x.data(), out, xd.data());
    benchmark::DoNotOptimize(out);
    benchmark::DoNotOptimize(xd);
  }
  state.counters["elements"] = 5 * 18;
}
BENCHMARK(RotorEvaluate)->Args({0, 0})->Args({1, 0})->Args({0, 1})->Args({1, 1});
// Fixed count for callgrind: instructions per evaluation = Ir(evaluate) / 20000.
BENCHMARK(RotorEvaluate)->Args({0, 0})->Args({0, 1})->Iterations(20000);

// Six rotors through one 20 ms frame: 4 RK4 steps of 5 ms = 16 evaluations each.
void SixRotorsOneFrame(benchmark::State& state) {
  const Rotor rotor(paper_rotor());
  struct Stand {
    const Rotor& rotor;
    RotorInput in;
    void derivative(double, const StateVector& x, StateVector& xd) const {
      RotorOutput o;
      for (int k = 0; k < 6; ++k) {
        rotor.evaluate(in, x.data() + 4 * k, o, xd.data() + 4 * k);
      }
    }
  } stand{rotor, transition_input()};
  StateVector x = StateVector::Zero(24);
  for (int k = 0; k < 6; ++k) x[4 * k + 1] = 0.06;
  Rk4 rk4(24);
  for (auto _ : state) {
    for (int i = 0; i < 4; ++i) rk4.step(stand, 0.0, 0.005, x);
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(SixRotorsOneFrame)->Unit(benchmark::kMicrosecond);

void AirfoilLookup(benchmark::State& state) {
  const auto& af = paper_rotor().airfoils[1];
  double a = -0.3, sum = 0.0;
  for (auto _ : state) {
    a += 1e-4;
    if (a > 0.4) a = -0.3;
    sum += af->lookup(a, 0.4).cl;
  }
  benchmark::DoNotOptimize(sum);
}
BENCHMARK(AirfoilLookup);

// The paper's wing and V-tail in one lattice (Tables 3-4: 20 x 2 panels per side
// each, 160 panels; ailerons and ruddervators as four independent controls), one
// solve and force evaluation with all four deflected. Tail placement here is a
// placeholder until the aircraft file exists.
void PaperLiftingSurfaces(benchmark::State& state) {
  LiftingSurfaceParams wing;
  wing.name = "wing";
  wing.span_m = 8.0;
  wing.root_chord_m = 1.36;
  wing.taper = 0.57;
  wing.sweep_quarter_chord_rad = deg_to_rad(-4.0);
  wing.incidence_rad = deg_to_rad(8.0);
  wing.root_quarter_chord_body_m = Vec3(0.35, 0.0, -0.9);
  wing.panels_spanwise = 20;
  wing.panels_chordwise = 2;
  wing.control_chord_fraction = 0.3;
  wing.controls = {{"aileron_right", 0.6, 0.9, ControlSurfaceParams::Side::kRight},
                   {"aileron_left", 0.6, 0.9, ControlSurfaceParams::Side::kLeft}};
  LiftingSurfaceParams tail = wing;
  tail.name = "vtail";
  tail.span_m = 5.0;
  tail.root_chord_m = 0.99;
  tail.taper = 0.82;
  tail.sweep_quarter_chord_rad = deg_to_rad(-21.8);
  tail.dihedral_rad = deg_to_rad(38.0);
  tail.incidence_rad = 0.0;
  tail.root_quarter_chord_body_m = Vec3(-3.5, 0.0, -1.0);
  tail.controls = {{"ruddervator_right", 0.2, 0.8, ControlSurfaceParams::Side::kRight},
                   {"ruddervator_left", 0.2, 0.8, ControlSurfaceParams::Side::kLeft}};
  const VortexLattice vl({wing, tail});
  auto out = vl.make_output();
  auto ws = vl.make_workspace();
  const double defl[4] = {0.05, -0.05, 0.03, 0.02};
  VortexLatticeInput in;
  in.vel_air_body_mps = Vec3(-55.0, 1.0, -3.0);
  in.omega_body_radps = Vec3(0.02, 0.05, -0.01);
  in.density_kgpm3 = 1.225;
  in.deflection_rad = defl;
  for (auto _ : state) {
    vl.evaluate(in, ws, out);
    benchmark::DoNotOptimize(out.force_body_n);
  }
  state.counters["panels"] = vl.panel_count();
}
BENCHMARK(PaperLiftingSurfaces);

// One 20 ms frame (four 5 ms RK4 steps) of the paper's aircraft in transition-like
// flight: 30 m/s, nacelles at 40 deg and moving, all controls deflected. No
// interference yet (its issue adds it).
// Arg: interference classes as bits (1 propeller-wing, 2 propeller-tail, 4
// propeller-propeller; 0 off, 7 all), compared in one run; bit 8: the powertrain's dynamics
// (drives and pack, as the simulation flies them; without it the rotors hold their
// commanded speed, Workspace::ideal_governor).
void PaperAircraftFrame(benchmark::State& state) {
  AircraftParams p = load_aircraft_file(std::string(EVTOL_SOURCE_DIR) + "/config/aircraft/paper_evtol.yaml");
  const auto bits = state.range(0);
  p.interference.propeller_wing = (bits & 1) != 0;
  p.interference.propeller_tail = (bits & 2) != 0;
  p.interference.propeller_propeller = (bits & 4) != 0;
  Aircraft a(p);
  a.use_blade_loop(blade_loop_from_environment());
  AircraftControls c = a.make_controls();
  StateVector x = StateVector::Zero(a.state_size());
  RigidBodyState s;
  s.pos_ned_m = Vec3(0.0, 0.0, -200.0);
  s.vel_body_mps = Vec3(30.0, 0.0, 1.0);
  RigidBody::write(s, a.body_slice().data(x));
  for (int i = 0; i < a.rotor_count(); ++i) {
    c.rotor_speed_radps[static_cast<std::size_t>(i)] = 100.0;
    c.rotor_collective_rad[static_cast<std::size_t>(i)] = deg_to_rad(14.0);
    c.tilt_cmd_rad[static_cast<std::size_t>(i)] = deg_to_rad(60.0);
    a.rotor(i).write_uniform_inflow({0.06, 0.0, 0.0}, a.rotor_slice(i).data(x));
    x[a.joint_slice(i).offset] = deg_to_rad(40.0);
  }
  for (auto& d : c.deflection_rad) d = 0.05;
  auto ws = a.make_workspace();
  if ((bits & 8) != 0 && a.powertrain()) {
    StateVector xdot = StateVector::Zero(a.state_size());
    a.derivative(c, {}, x, xdot, ws);  // the rotors' torques at the commanded speed
    a.powertrain()->initial_state(c.rotor_speed_radps, ws.rotor_torque_nm,
                                  std::span<double>(a.powertrain_slice().data(x),
                                                    static_cast<std::size_t>(a.powertrain_slice().size)));
    ws.ideal_governor = false;
  }
  const StateVector x0 = x;
  AircraftSystem sys{a, c, {}, ws};
  Rk4 rk4(a.state_size());
  bool odd = false;
  for (auto _ : state) {
    x = x0;
    // A controller changes the surfaces every frame: so must the benchmark, or what
    // the lattice keeps while the deflections stay would never be recomputed.
    odd = !odd;
    for (auto& d : c.deflection_rad) d = odd ? 0.05 : 0.0501;
    for (int i = 0; i < 4; ++i) {
      sys.frame_start = i == 0;  // as Simulation::step does
      rk4.step(sys, 0.0, 0.005, x);
    }
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(PaperAircraftFrame)->Arg(0)->Arg(1)->Arg(2)->Arg(4)->Arg(7)->Arg(15)->Unit(benchmark::kMicrosecond);
// Fixed count for callgrind (tools/bench/frame_instructions.sh): instructions per frame.
BENCHMARK(PaperAircraftFrame)->Arg(0)->Arg(1)->Arg(2)->Arg(4)->Arg(7)->Arg(15)->Iterations(20)->Unit(benchmark::kMicrosecond);

// One 250 Hz sample of the PX4 quad tilt-rotor (config/aircraft/quad_tiltrotor_px4.yaml, four
// fixed-pitch rotors, all interference): one 4 ms RK4 step in hover at throttle 0.68, as
// config/scenarios/quad_px4_ground.yaml flies it (docs/operations/px4.md). Arg 1: the
// powertrain's dynamics with the throttle bus solve (powertrain.cpp); arg 0: the rotors held
// at their speed (Workspace::ideal_governor), for the powertrain's share.
void Px4QuadSample(benchmark::State& state) {
  Aircraft a(load_aircraft_file(std::string(EVTOL_SOURCE_DIR) + "/config/aircraft/quad_tiltrotor_px4.yaml"));
  a.use_blade_loop(blade_loop_from_environment());
  AircraftControls c = a.make_controls();
  StateVector x = StateVector::Zero(a.state_size());
  RigidBodyState s;
  s.pos_ned_m = Vec3(0.0, 0.0, -20.0);
  RigidBody::write(s, a.body_slice().data(x));
  for (int i = 0; i < a.rotor_count(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    c.rotor_speed_radps[k] = 93.0;  // the ideal governor's speed (arg 0)
    c.rotor_throttle[k] = 0.68;
    c.rotor_collective_rad[k] = deg_to_rad(12.0);
    a.rotor(i).write_uniform_inflow({0.05, 0.0, 0.0}, a.rotor_slice(i).data(x));
  }
  auto ws = a.make_workspace();
  if (state.range(0) != 0) {
    StateVector xdot = StateVector::Zero(a.state_size());
    a.derivative(c, {}, x, xdot, ws);
    a.powertrain()->initial_state(c.rotor_speed_radps, ws.rotor_torque_nm,
                                  std::span<double>(a.powertrain_slice().data(x),
                                                    static_cast<std::size_t>(a.powertrain_slice().size)));
    ws.ideal_governor = false;
    c.rotor_speed_radps.assign(c.rotor_speed_radps.size(), 0.0);  // the aircraft takes throttle
  }
  const StateVector x0 = x;
  AircraftSystem sys{a, c, {}, ws};
  Rk4 rk4(a.state_size());
  bool odd = false;
  for (auto _ : state) {
    x = x0;
    odd = !odd;
    for (auto& d : c.deflection_rad) d = odd ? 0.0 : 0.0001;
    sys.frame_start = true;  // every 4 ms step starts a frame (one step per frame)
    rk4.step(sys, 0.0, 0.004, x);
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(Px4QuadSample)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(Px4QuadSample)->Arg(0)->Arg(1)->Iterations(50)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace evtol

BENCHMARK_MAIN();
