#pragma once
// The controller's log (CSV), one row per control cycle: frame, the mode and leg, the
// targets, what the estimator believes, the blend and the tilt command. The stub node
// and the in-process runner write it; tools/plots/plot_flight.py joins it with the
// simulation's state log on the frame number.

#include <cstdint>
#include <cstdio>

#include "flight_control_stub/flight_controller.h"

namespace evtol::fcs {

void write_controller_log_header(std::FILE* f);
void write_controller_log_row(std::FILE* f, std::uint64_t frame, const FlightController& fc);

}  // namespace evtol::fcs
