#include "idl/conversions.h"

#include <cmath>

namespace evtol {

using namespace evtol_msgs::msg;

evtol_msgs::msg::Vector3 to_msg(const Vec3& v) {
  evtol_msgs::msg::Vector3 m;
  m.x(v.x());
  m.y(v.y());
  m.z(v.z());
  return m;
}

Vec3 from_msg(const evtol_msgs::msg::Vector3& v) { return Vec3(v.x(), v.y(), v.z()); }

namespace {
Loads loads_msg(const RigidBodyLoads& l) {
  Loads m;
  m.force_body_n(to_msg(l.force_body_n));
  m.moment_body_nm(to_msg(l.moment_body_nm));
  return m;
}
}  // namespace

SensorSample to_msg(const SensorFrame& s, std::uint32_t vehicle_id) {
  SensorSample m;
  m.vehicle_id(vehicle_id);
  m.frame(s.frame);
  m.sim_time_ns(s.time_ns);
  m.new_mask(s.new_mask);
  m.specific_force_body_mps2(to_msg(s.imu.specific_force_body_mps2));
  m.angular_rate_body_radps(to_msg(s.imu.angular_rate_body_radps));
  m.magnetic_field_body_gauss(to_msg(s.magnetic_field_body_gauss));
  m.static_pressure_pa(s.baro.pressure_pa);
  m.static_temperature_k(s.baro.temperature_k);
  m.pressure_altitude_m(s.baro.pressure_altitude_m);
  m.differential_pressure_pa(s.air.differential_pressure_pa);
  m.indicated_airspeed_mps(s.air.indicated_airspeed_mps);
  m.true_airspeed_mps(s.air.true_airspeed_mps);
  m.vanes_present(s.vanes_present);
  m.angle_of_attack_rad(s.air.angle_of_attack_rad);
  m.sideslip_rad(s.air.sideslip_rad);
  m.gnss_fix_type(static_cast<std::uint8_t>(s.gnss.fix_type));
  m.gnss_satellites(static_cast<std::uint8_t>(s.gnss.satellites));
  m.gnss_fix_time_ns(s.gnss.fix_time_ns);
  m.latitude_deg(s.gnss.position.latitude_deg);
  m.longitude_deg(s.gnss.position.longitude_deg);
  m.altitude_msl_m(s.gnss.position.altitude_msl_m);
  m.gnss_vel_ned_mps(to_msg(s.gnss.vel_ned_mps));
  m.gnss_horizontal_accuracy_m(s.gnss.horizontal_accuracy_m);
  m.gnss_vertical_accuracy_m(s.gnss.vertical_accuracy_m);
  m.gnss_speed_accuracy_mps(s.gnss.speed_accuracy_mps);
  m.utc_start_usec(s.utc_start_usec);
  return m;
}

SensorFrame from_msg(const SensorSample& m) {
  SensorFrame s;
  s.frame = m.frame();
  s.time_ns = m.sim_time_ns();
  s.new_mask = m.new_mask();
  s.imu.specific_force_body_mps2 = from_msg(m.specific_force_body_mps2());
  s.imu.angular_rate_body_radps = from_msg(m.angular_rate_body_radps());
  s.magnetic_field_body_gauss = from_msg(m.magnetic_field_body_gauss());
  s.baro.pressure_pa = m.static_pressure_pa();
  s.baro.temperature_k = m.static_temperature_k();
  s.baro.pressure_altitude_m = m.pressure_altitude_m();
  s.air.differential_pressure_pa = m.differential_pressure_pa();
  s.air.indicated_airspeed_mps = m.indicated_airspeed_mps();
  s.air.true_airspeed_mps = m.true_airspeed_mps();
  s.vanes_present = m.vanes_present();
  s.air.angle_of_attack_rad = m.angle_of_attack_rad();
  s.air.sideslip_rad = m.sideslip_rad();
  s.gnss.fix_type = m.gnss_fix_type();
  s.gnss.satellites = m.gnss_satellites();
  s.gnss.fix_time_ns = m.gnss_fix_time_ns();
  s.gnss.position.latitude_deg = m.latitude_deg();
  s.gnss.position.longitude_deg = m.longitude_deg();
  s.gnss.position.altitude_msl_m = m.altitude_msl_m();
  s.gnss.vel_ned_mps = from_msg(m.gnss_vel_ned_mps());
  s.gnss.horizontal_accuracy_m = m.gnss_horizontal_accuracy_m();
  s.gnss.vertical_accuracy_m = m.gnss_vertical_accuracy_m();
  s.gnss.speed_accuracy_mps = m.gnss_speed_accuracy_mps();
  s.utc_start_usec = m.utc_start_usec();
  return s;
}

VehicleTruth from_msg(const VehicleState& m) {
  VehicleTruth t;
  t.frame = m.frame();
  t.time_ns = m.sim_time_ns();
  t.pos_ned_m = from_msg(m.position_ned_m());
  t.geodetic.latitude_deg = m.latitude_deg();
  t.geodetic.longitude_deg = m.longitude_deg();
  t.geodetic.altitude_msl_m = m.altitude_msl_m();
  t.q_ned_body = Quat(m.q_ned_body().w(), m.q_ned_body().x(), m.q_ned_body().y(), m.q_ned_body().z());
  t.euler.roll_rad = m.roll_rad();
  t.euler.pitch_rad = m.pitch_rad();
  t.euler.yaw_rad = m.yaw_rad();
  t.vel_ned_mps = from_msg(m.vel_ned_mps());
  t.vel_body_mps = from_msg(m.vel_body_mps());
  t.omega_body_radps = from_msg(m.omega_body_radps());
  t.accel_ned_mps2 = from_msg(m.accel_ned_mps2());
  t.specific_force_body_mps2 = from_msg(m.specific_force_body_mps2());
  t.true_airspeed_mps = m.true_airspeed_mps();
  t.angle_of_attack_rad = m.angle_of_attack_rad();
  t.sideslip_rad = m.sideslip_rad();
  t.rotor_speed_radps = m.rotor_speed_radps();
  t.rotor_thrust_n = m.rotor_thrust_n();
  t.tilt_rad = m.tilt_rad();
  t.surface_deflection_rad = m.surface_deflection_rad();
  return t;
}

VehicleState to_msg(const VehicleTruth& t, std::uint32_t vehicle_id) {
  VehicleState m;
  m.vehicle_id(vehicle_id);
  m.frame(t.frame);
  m.sim_time_ns(t.time_ns);
  m.position_ned_m(to_msg(t.pos_ned_m));
  m.latitude_deg(t.geodetic.latitude_deg);
  m.longitude_deg(t.geodetic.longitude_deg);
  m.altitude_msl_m(t.geodetic.altitude_msl_m);
  Quaternion q;
  q.w(t.q_ned_body.w());
  q.x(t.q_ned_body.x());
  q.y(t.q_ned_body.y());
  q.z(t.q_ned_body.z());
  m.q_ned_body(q);
  m.roll_rad(t.euler.roll_rad);
  m.pitch_rad(t.euler.pitch_rad);
  m.yaw_rad(t.euler.yaw_rad);
  m.vel_ned_mps(to_msg(t.vel_ned_mps));
  m.vel_body_mps(to_msg(t.vel_body_mps));
  m.omega_body_radps(to_msg(t.omega_body_radps));
  m.accel_ned_mps2(to_msg(t.accel_ned_mps2));
  m.specific_force_body_mps2(to_msg(t.specific_force_body_mps2));
  m.true_airspeed_mps(t.true_airspeed_mps);
  m.angle_of_attack_rad(t.angle_of_attack_rad);
  m.sideslip_rad(t.sideslip_rad);
  m.rotor_speed_radps(t.rotor_speed_radps);
  m.rotor_thrust_n(t.rotor_thrust_n);
  m.tilt_rad(t.tilt_rad);
  m.surface_deflection_rad(t.surface_deflection_rad);
  m.total(loads_msg(t.loads.total()));
  m.rotors(loads_msg(t.loads.rotors));
  m.surfaces(loads_msg(t.loads.surfaces));
  m.fuselage(loads_msg(t.loads.fuselage));
  m.gear(loads_msg(t.loads.gear));
  m.weight_on_wheels(t.loads.weight_on_wheels);
  return m;
}

PowertrainState to_msg(const PowertrainTruth& t, std::uint32_t vehicle_id) {
  PowertrainState m;
  to_msg(t, vehicle_id, m);
  return m;
}

void to_msg(const PowertrainTruth& t, std::uint32_t vehicle_id, PowertrainState& m) {
  m.vehicle_id(vehicle_id);
  m.frame(t.frame);
  m.sim_time_ns(t.time_ns);
  m.bus_voltage_v(t.bus_voltage_v);
  m.pack_current_a(t.pack_current_a);
  m.pack_power_w(t.pack_power_w);
  m.available_power_w(t.available_power_w);
  m.pack_limited(t.pack_limited);
  m.state_of_charge(t.state_of_charge);
  m.energy_delivered_j(t.energy_delivered_j);
  m.rotor_speed_radps(t.rotor_speed_radps);
  m.motor_current_a(t.motor_current_a);
  m.rotor_torque_nm(t.rotor_torque_nm);
  m.shaft_power_w(t.shaft_power_w);
  m.bus_power_w(t.bus_power_w);  // the setters copy-assign: the vectors keep their capacity
}

PowertrainTruth from_msg(const PowertrainState& m) {
  PowertrainTruth t;
  t.frame = m.frame();
  t.time_ns = m.sim_time_ns();
  t.bus_voltage_v = m.bus_voltage_v();
  t.pack_current_a = m.pack_current_a();
  t.pack_power_w = m.pack_power_w();
  t.available_power_w = m.available_power_w();
  t.pack_limited = m.pack_limited();
  t.state_of_charge = m.state_of_charge();
  t.energy_delivered_j = m.energy_delivered_j();
  t.rotor_speed_radps = m.rotor_speed_radps();
  t.motor_current_a = m.motor_current_a();
  t.rotor_torque_nm = m.rotor_torque_nm();
  t.shaft_power_w = m.shaft_power_w();
  t.bus_power_w = m.bus_power_w();
  return t;
}

ActuatorCommand to_msg(const AircraftControls& c, std::uint32_t vehicle_id, std::uint64_t frame,
                       std::int64_t sim_time_ns, bool armed, const std::string& controller) {
  ActuatorCommand m;
  m.vehicle_id(vehicle_id);
  m.answers_frame(frame);
  m.sim_time_ns(sim_time_ns);
  m.rotor_speed_radps(c.rotor_speed_radps);
  m.rotor_collective_rad(c.rotor_collective_rad);
  m.tilt_rad(c.tilt_cmd_rad);
  m.surface_deflection_rad(c.deflection_rad);
  m.rotor_throttle(c.rotor_throttle);
  m.armed(armed);
  m.flight_mode(FLIGHT_MODE_UNKNOWN);
  m.controller(controller);
  return m;
}

bool from_msg(const ActuatorCommand& m, const ActuatorLayout& a, AircraftControls& out, std::string* error) {
  AircraftControls c;
  c.rotor_speed_radps = m.rotor_speed_radps();
  c.rotor_collective_rad = m.rotor_collective_rad();
  c.tilt_cmd_rad = m.tilt_rad();
  c.deflection_rad = m.surface_deflection_rad();
  c.rotor_throttle = m.rotor_throttle();
  // A speed-commanded aircraft's peers need not know the throttle field (and vice versa).
  pad_unused_rotor_command(c, a.limits, a.rotor_names.size());
  const std::string why = a.command_error(c);
  if (!why.empty()) {
    if (error) *error = "ActuatorCommand." + why;
    return false;
  }
  out = std::move(c);
  if (!m.armed()) {
    std::fill(out.rotor_speed_radps.begin(), out.rotor_speed_radps.end(), 0.0);
    std::fill(out.rotor_throttle.begin(), out.rotor_throttle.end(), 0.0);
  }
  return true;
}

}  // namespace evtol
