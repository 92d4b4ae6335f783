#include "sim_core/sim/state_log.h"

#include <span>

#include "sim_core/sim/csv_row.h"

namespace evtol {

void write_state_log_header(std::FILE* f, const Aircraft& a) {
  std::fprintf(f, "frame,time_s,n_m,e_m,d_m,u_mps,v_mps,w_mps,qw,qx,qy,qz,p_radps,q_radps,r_radps");
  const int nr = a.rotor_count();
  for (int i = 0; i < nr; ++i) std::fprintf(f, ",tilt%d_rad", i);
  // A rotor's drive command: its speed, or its throttle where the rotors take throttle.
  const char* drive = a.params().command_limits.throttle_rotors ? ",throttle%d_cmd" : ",speed%d_cmd_radps";
  for (int i = 0; i < nr; ++i) {
    std::fprintf(f, drive, i);
    std::fprintf(f, ",coll%d_cmd_rad,tilt%d_cmd_rad", i, i);
  }
  for (int i = 0; i < a.control_surface_count(); ++i) std::fprintf(f, ",defl%d_cmd_rad", i);
  std::fprintf(f, ",wow");
  if (a.powertrain()) {
    for (int i = 0; i < nr; ++i) std::fprintf(f, ",speed%d_radps,current%d_a,torque%d_nm,bus_power%d_w", i, i, i, i);
    std::fprintf(f, ",bus_v,pack_a,pack_power_w,soc,energy_j");
  }
  std::fprintf(f, "\n");
}

void write_state_log_row(std::FILE* f, Simulation& sim, const AircraftControls& applied) {
  const StateVector& x = sim.state();
  const Aircraft& a = sim.aircraft();
  CsvRow row(f);
  row.first(static_cast<unsigned long long>(sim.frame()));
  row.add_fixed9(static_cast<double>(sim.time_ns()) * 1e-9);
  for (int i = 0; i < 13; ++i) row.add(x[a.body_slice().offset + i]);
  const int nr = a.rotor_count();
  for (int i = 0; i < nr; ++i) row.add(x[a.joint_slice(i).offset]);
  const std::vector<double>& drive =
      a.params().command_limits.throttle_rotors ? applied.rotor_throttle : applied.rotor_speed_radps;
  for (std::size_t i = 0; i < static_cast<std::size_t>(nr); ++i) {
    // A controller's own controls may leave the command out (command_limits.h: empty = zero).
    row.add(i < drive.size() ? drive[i] : 0.0);
    row.add(applied.rotor_collective_rad[i]);
    row.add(applied.tilt_cmd_rad[i]);
  }
  for (double d : applied.deflection_rad) row.add(d);
  row.add(sim.truth().loads.weight_on_wheels ? 1 : 0);
  if (const Powertrain* pt = a.powertrain()) {
    const PowertrainOutput& p = *sim.powertrain();
    const std::span<const double> xp(a.powertrain_slice().data(x), static_cast<std::size_t>(a.powertrain_slice().size));
    for (const DriveOutput& d : p.drives) {
      row.add(d.rotor_speed_radps);
      row.add(d.current_a);
      row.add(d.rotor_torque_nm);
      row.add(d.bus_power_w);
    }
    row.add(p.bus_voltage_v);
    row.add(p.battery.current_a);
    row.add(p.battery.power_w);
    row.add(pt->state_of_charge(xp));
    row.add(pt->energy_delivered_j(xp));
  }
  row.end_line();
}

}  // namespace evtol
