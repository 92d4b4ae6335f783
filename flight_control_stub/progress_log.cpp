#include "flight_control_stub/progress_log.h"

#include <spdlog/spdlog.h>

#include "sim_core/math/units.h"

namespace evtol::fcs {

void ProgressLog::report(const FlightController& fc, const ControllerOutput& out, const std::string& mission_name) {
  const Estimate& e = fc.estimate();
  const Telemetry& t = fc.telemetry();
  if (t.join_message && !join_) {
    spdlog::warn("t {:7.1f} s  {}", e.time_s, *t.join_message);
    join_ = true;
  }
  if (!mode_ || *mode_ != out.mode) {
    spdlog::info("t {:7.1f} s  {:<15}  leg {}  height {:6.1f} m  airspeed {:5.1f} m/s  pitch {:5.1f} deg  tilt {:4.1f} deg",
                 e.time_s, to_string(out.mode), t.leg, e.height_m, e.airspeed_mps, rad_to_deg(e.euler.pitch_rad),
                 rad_to_deg(t.tilt_cmd_rad));
    mode_ = out.mode;
  }
  if (t.abort_reason && !abort_) {
    spdlog::warn("t {:7.1f} s  ABORT to a hover: {}", e.time_s, *t.abort_reason);
    abort_ = true;
  }
  if (t.finished && !finish_) {
    spdlog::info("t {:7.1f} s  mission {} finished", e.time_s, mission_name);
    finish_ = true;
  }
}

}  // namespace evtol::fcs
