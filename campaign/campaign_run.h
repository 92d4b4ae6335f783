#pragma once
// One run of a campaign flown in process (the flight-control library against the
// Simulation, one controller cycle per frame, the rotors stopped while disarmed: as
// evtol_fly and tests/support/in_process_flight.h), measured (flight_metrics.h) and judged
// against the campaign's criteria. Whatever goes wrong (a dispersed value a loader refuses,
// the physics diverging, a command the aircraft refuses, an abort, no finish within max_s)
// is the run's failure with its reason, never an exception out of fly_run.

#include <cstdint>
#include <string>
#include <vector>

#include "campaign/campaign_spec.h"
#include "campaign/flight_metrics.h"

namespace evtol::campaign {

struct RunResult {
  int index = 0;
  std::uint64_t seed = 0;
  std::vector<Draw> values;     // per dispersion, as flown (the raw draws when the set-up refused one)
  std::vector<double> metrics;  // metric_definitions() order; NaN: not measured
  std::vector<std::string> failed_criteria;
  std::string error;            // why the flight failed (empty when it finished)
  bool pass = false;
  std::vector<TraceRow> trace;
};

RunResult fly_run(const CampaignSpec& spec, int index);

// The criteria on a finished flight's metrics: the names of those missed (a metric the
// flight did not give misses its criterion).
std::vector<std::string> judge(const std::vector<Criterion>& criteria, const std::vector<double>& metrics);

}  // namespace evtol::campaign
