// Google Benchmark of what turbulence costs a frame (not a test; never run by ctest): the
// paper aircraft hovering in a 5 m/s wind (config/scenarios/paper_hover.yaml), controls held,
// 250 frames timed in sequence after 50 untimed, in still air, with the point model
// (airframe_turbulence.h) and with a frozen field (turbulence_field.h: 0.5 m cells); and one
// read of the field. Instructions: run under callgrind, only the timed frames instrumented:
//   valgrind --tool=callgrind --instr-atstart=no build/tests/turbulence_benchmark
//   (one callgrind.out file per benchmark; `callgrind_annotate` its totals / 250 frames)
//   build/tests/turbulence_benchmark

#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <benchmark/benchmark.h>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#define CALLGRIND_DUMP_STATS_AT(x)
#endif

#include "common/config_node.h"
#include "sim_core/environment/turbulence_field.h"
#include "sim_core/sim/scenario.h"
#include "sim_core/sim/simulation.h"

namespace evtol {
namespace {

std::string hover_with(const std::string& turbulence) {
  const std::string dir = std::string(EVTOL_SOURCE_DIR) + "/config/scenarios/";
  std::ifstream in(dir + "paper_hover.yaml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  text.replace(text.find("wind_ned_mps: [0, 0, 0]"), 23, "wind_ned_mps: [5, 0, 0]\n  " + turbulence);
  for (const char* rel : {"../aircraft/", "../sensors/"}) text.replace(text.find(rel), 3, dir + "../");
  return text;
}

void Frames(benchmark::State& state, const char* name, const std::string& turbulence) {
  Simulation sim(load_scenario(ConfigNode::from_string(hover_with(turbulence), "turbulence_benchmark")));
  for (int k = 0; k < 50; ++k) sim.step_frame();
  CALLGRIND_START_INSTRUMENTATION;
  for (auto _ : state) {
    sim.step_frame();
    benchmark::DoNotOptimize(sim.truth());
  }
  CALLGRIND_DUMP_STATS_AT(name);
  CALLGRIND_STOP_INSTRUMENTATION;
}

void StillAir(benchmark::State& s) { Frames(s, "still", ""); }
void PointModel(benchmark::State& s) {
  Frames(s, "point", "turbulence: {model: von_karman, level: moderate, seed: 1}");
}
void FrozenField(benchmark::State& s) {
  Frames(s, "field",
         "turbulence: {model: von_karman, level: moderate, seed: 1,"
         " field: {reference_height_m: 100, spacing_m: 0.5, cells: [512, 64, 64], line_cells: 65536}}");
}

void FieldRead(benchmark::State& state) {
  TurbulenceFieldParams p;
  p.scales = {100.0, 100.0, 50.0, 2.0, 2.0, 1.5};
  p.cells = {512, 64, 64};
  p.spacing_m = 0.5;
  p.line_cells = 65536;
  const FrozenTurbulenceField f(p);
  Vec3 x(0.1, 0.2, 0.3);
  const Vec3 step(0.37, 0.011, 0.007);
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.velocity_box_mps(x));
    x += step;
  }
}

BENCHMARK(StillAir)->Name("HoverFrames/still")->Iterations(250)->Unit(benchmark::kMicrosecond);
BENCHMARK(PointModel)->Name("HoverFrames/point_model")->Iterations(250)->Unit(benchmark::kMicrosecond);
BENCHMARK(FrozenField)->Name("HoverFrames/frozen_field")->Iterations(250)->Unit(benchmark::kMicrosecond);
BENCHMARK(FieldRead)->Name("FieldRead")->Unit(benchmark::kNanosecond);

}  // namespace
}  // namespace evtol

BENCHMARK_MAIN();
