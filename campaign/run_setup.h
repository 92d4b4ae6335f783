#pragma once
// Run i of a campaign, ready to fly: its seed (distribution.h: from the campaign's seed and
// i alone), each dispersion's draw from a stream of its own, the documents changed
// (run_documents.h) and parsed by the project's own loaders, the centre of gravity moved.
// A value a loader refuses throws ConfigError naming the file and key as the loader
// reports it (the run is then a failed row, not a crash).

#include <cstdint>
#include <vector>

#include "campaign/campaign_spec.h"
#include "flight_control_stub/controller_config.h"
#include "flight_control_stub/mission.h"
#include "sim_core/aircraft/aircraft.h"
#include "sim_core/sim/scenario.h"

namespace evtol::campaign {

// The draws of run `index`, one per dispersion (pure: no file read).
std::vector<Draw> draw_values(const CampaignSpec& spec, int index);

struct RunSetup {
  int index = 0;
  std::uint64_t seed = 0;
  std::vector<Draw> values;  // per dispersion, as applied (with add and scale: the result)
  Scenario scenario;
  AircraftParams aircraft;
  fcs::ControllerConfig controller;
  fcs::Mission mission;
};

RunSetup make_run_setup(const CampaignSpec& spec, int index);

}  // namespace evtol::campaign
