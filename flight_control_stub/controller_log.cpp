#include "flight_control_stub/controller_log.h"

#include "sim_core/math/units.h"

namespace evtol::fcs {

void write_controller_log_header(std::FILE* f) {
  std::fprintf(f,
               "frame,time_s,mode,leg,armed,target_speed_mps,target_height_m,target_heading_deg,speed_mps,"
               "est_height_m,est_climb_mps,est_airspeed_mps,est_roll_deg,est_pitch_deg,est_yaw_deg,pitch_cmd_deg,"
               "roll_cmd_deg,tilt_cmd_deg,blend\n");
}

void write_controller_log_row(std::FILE* f, std::uint64_t frame, const FlightController& fc) {
  const Estimate& e = fc.estimate();
  const Telemetry& t = fc.telemetry();
  std::fprintf(f, "%llu,%.3f,%s,%d,%d,%.4f,%.3f,%.3f,%.4f,%.3f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.5f\n",
               static_cast<unsigned long long>(frame), e.time_s, to_string(fc.output().mode), t.leg,
               fc.output().armed ? 1 : 0, t.target_speed_mps, t.target_height_m, rad_to_deg(t.target_heading_rad),
               t.speed_mps, e.height_m, e.climb_rate_mps, e.airspeed_mps, rad_to_deg(e.euler.roll_rad),
               rad_to_deg(e.euler.pitch_rad), rad_to_deg(e.euler.yaw_rad), rad_to_deg(t.pitch_cmd_rad),
               rad_to_deg(t.roll_cmd_rad), rad_to_deg(t.tilt_cmd_rad), t.blend);
}

}  // namespace evtol::fcs
