#include "campaign/campaign_run.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <stdexcept>

#include "campaign/run_setup.h"
#include "flight_control_stub/flight_controller.h"
#include "sim_core/sim/divergence_guard.h"
#include "sim_core/sim/simulation.h"

namespace evtol::campaign {

std::vector<std::string> judge(const std::vector<Criterion>& criteria, const std::vector<double>& metrics) {
  std::vector<std::string> missed;
  for (const Criterion& c : criteria) {
    const double v = metrics.at(c.metric_index);
    if (!(v >= c.min && v <= c.max)) missed.push_back(c.metric);  // NaN misses
  }
  return missed;
}

RunResult fly_run(const CampaignSpec& spec, int index) {
  RunResult r;
  r.index = index;
  r.seed = run_seed(spec.seed, static_cast<std::uint64_t>(index));
  r.values = draw_values(spec, index);  // the draws, should the set-up refuse one of them
  r.metrics.assign(metric_definitions().size(), std::numeric_limits<double>::quiet_NaN());
  FlightMetrics metrics;
  bool finished = false;
  try {
    RunSetup setup = make_run_setup(spec, index);
    r.values = setup.values;
    Simulation sim(setup.scenario, std::move(setup.aircraft));
    fcs::FlightController fc(std::move(setup.controller), std::move(setup.mission));
    const double frame_s = static_cast<double>(sim.frame_ns()) * 1e-9;
    const long frames = std::lround(spec.max_s / frame_s);
    PowertrainTruth pack;
    for (long k = 0; k < frames; ++k) {
      const fcs::ControllerOutput& out = fc.step(sim.sensors());
      AircraftControls u = out.controls;
      if (!out.armed) std::fill(u.rotor_speed_radps.begin(), u.rotor_speed_radps.end(), 0.0);
      const double t = static_cast<double>(sim.time_ns()) / 1e9;
      try {
        sim.set_controls(u);
      } catch (const std::invalid_argument& e) {
        throw std::runtime_error("t " + number_text(std::round(t * 100.0) / 100.0) +
                                 " s: the controller's command is refused: " + e.what());
      }
      try {
        sim.step_frame();
      } catch (const DivergenceError& e) {
        throw std::runtime_error("t " + number_text(std::round(t * 100.0) / 100.0) + " s: " + e.what());
      }
      const bool have_pack = sim.powertrain_truth(pack);
      metrics.record(static_cast<double>(sim.time_ns()) / 1e9, sim.truth(), out.mode, fc.telemetry(),
                     have_pack ? &pack : nullptr);
      // An abort ends the run at once (the controller would hover out the rest of max_s).
      if (fc.telemetry().abort_reason) throw std::runtime_error("aborted: " + *fc.telemetry().abort_reason);
      if (fc.telemetry().finished) {
        finished = true;
        break;
      }
    }
    if (!finished) throw std::runtime_error("the mission did not finish in max_s " + number_text(spec.max_s) + " s");
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  r.metrics = metrics.values();
  r.trace = metrics.trace();
  r.failed_criteria = judge(spec.criteria, r.metrics);
  r.pass = finished && r.failed_criteria.empty();
  return r;
}

}  // namespace evtol::campaign
