#pragma once
// The runners' progress lines (evtol_stub, evtol_stub_fc): one when the mode changes
// (sim time, mode, leg, estimated height, airspeed, pitch, tilt command), the join message,
// the abort reason and the end of the mission once each.

#include <optional>
#include <string>

#include "flight_control_stub/flight_controller.h"

namespace evtol::fcs {

class ProgressLog {
 public:
  void reset() { *this = ProgressLog{}; }
  void report(const FlightController& fc, const ControllerOutput& out, const std::string& mission_name);

 private:
  std::optional<Mode> mode_;
  bool abort_ = false, finish_ = false, join_ = false;
};

}  // namespace evtol::fcs
