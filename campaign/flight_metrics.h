#pragma once
// What a campaign measures in each flight: one record() per 20 ms frame, after the frame's
// steps, with the truth at its end and the controller's cycle that answered it. Heights are
// above the start point; a metric a flight never gives (no transition in a hover hop, no
// pack without a powertrain) is NaN ("not measured"). The same figures the whole-flight
// test judges (tests/integration/flight_test.cpp, paper 5.2):
//
//   flight_time_s                          sim time when the mission finished (or the run stopped)
//   max_height_m                           highest point above the start
//   hover_height_error_m                   max |height - target| in the controller's hover mode,
//                                          once within 0.5 m of each target height
//   transition_max_abs_pitch_rate_deg_s    max |q| in transition and back-transition (paper 5.2: < 5)
//   cruise_speed_error_mps                 max |airspeed - target| in fixed-wing flight, once within
//                                          1 m/s of each target speed
//   cruise_height_error_m                  max |height - target| over the same frames
//   max_abs_roll_deg, max_abs_pitch_deg    airborne (gear off the ground)
//   touchdown_sink_rate_mps                sink (NED down speed) in the frame before the first
//                                          touchdown after having been 2 m up (the gear may
//                                          bounce in the lift-off)
//   touchdown_distance_m                   horizontal distance of that touchdown from the start
//   final_state_of_charge                  the pack's, 0..1, at the end
//   energy_used_kwh                        what the pack delivered
//
// The trace (every `trace_every` frames) is what the report draws for the worst runs.

#include <cstdint>
#include <string>
#include <vector>

#include "flight_control_stub/flight_controller.h"
#include "idl/contract/powertrain_truth.h"
#include "idl/contract/vehicle_truth.h"

namespace evtol::campaign {

struct MetricDefinition {
  const char* name;
  const char* what;
};

// In the CSV's order.
const std::vector<MetricDefinition>& metric_definitions();
// Index into metric_definitions(), or -1.
int metric_index(const std::string& name);

struct TraceRow {
  double t_s, height_m, airspeed_mps, climb_mps, pitch_rate_deg_s, roll_deg, pitch_deg, tilt_deg, state_of_charge;
  const char* mode;
};
// The trace CSV's header, matching write order (results_files.h).
inline constexpr const char* kTraceHeader =
    "t_s,mode,height_m,airspeed_mps,climb_mps,pitch_rate_deg_s,roll_deg,pitch_deg,tilt_deg,state_of_charge";

class FlightMetrics {
 public:
  explicit FlightMetrics(int trace_every = 5);

  void record(double t_s, const VehicleTruth& truth, fcs::Mode mode, const fcs::Telemetry& tel,
              const PowertrainTruth* pack);

  std::vector<double> values() const;  // metric_definitions() order
  const std::vector<TraceRow>& trace() const { return trace_; }

 private:
  int trace_every_;
  long frames_ = 0;
  bool started_ = false, airborne_ = false, touched_ = false, reached_ = false, hover_reached_ = false;
  double hover_target_ = -1e9;
  double d0_ = 0.0, n0_ = 0.0, e0_ = 0.0;
  double last_sink_mps_ = 0.0, last_target_speed_ = -1.0;
  double t_end_ = 0.0, max_height_ = 0.0;
  double hover_err_ = -1.0, transition_q_ = -1.0, cruise_speed_err_ = -1.0, cruise_height_err_ = -1.0;
  double max_roll_ = -1.0, max_pitch_ = -1.0, sink_ = -1.0, touchdown_distance_ = -1.0;
  double soc_ = -1.0, energy_j_ = -1.0;
  std::vector<TraceRow> trace_;
};

}  // namespace evtol::campaign
