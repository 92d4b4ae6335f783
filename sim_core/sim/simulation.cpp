#include "sim_core/sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>
#include <stdexcept>
#include <utility>

#include "sim_core/aircraft/aircraft_config.h"
#include "sim_core/analysis/trim.h"
#include "sim_core/environment/atmosphere.h"
#include "sim_core/math/units.h"
#include "sim_core/sim/divergence_guard.h"

namespace evtol {
namespace {

AircraftParams with_run_options(const Scenario& s, AircraftParams p) {
  if (s.interference_off) {
    p.interference.propeller_wing = p.interference.propeller_tail = p.interference.propeller_propeller = false;
  }
  return p;
}

// Per actuator channel (sim/actuator_faults.h), the aircraft's own rate; tilt: the joints'.
std::vector<double> nominal_rates(const Aircraft& a) {
  const auto n = static_cast<std::size_t>(a.rotor_count());
  const auto& r = a.params().actuator_rates;
  std::vector<double> rates;
  rates.insert(rates.end(), n, r.rotor_speed_radps2);
  rates.insert(rates.end(), n, r.collective_radps);
  rates.insert(rates.end(), n, std::numeric_limits<double>::infinity());
  rates.insert(rates.end(), static_cast<std::size_t>(a.control_surface_count()), r.deflection_radps);
  return rates;
}

// The controls in one line, for the divergence error: what was being flown.
std::string describe_controls(const AircraftControls& c) {
  auto list = [](const std::vector<double>& v, double scale) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%s%.4g", i ? " " : "", v[i] * scale);
      s += buf;
    }
    return s + "]";
  };
  return "speed " + list(c.rotor_speed_radps, 1.0) + " rad/s, throttle " + list(c.rotor_throttle, 1.0) + ", collective " + list(c.rotor_collective_rad, kDegPerRad) +
         " deg, tilt " + list(c.tilt_cmd_rad, kDegPerRad) + " deg, surfaces " + list(c.deflection_rad, kDegPerRad) +
         " deg";
}

// The span in the turbulence's angular spectra: the widest lifting surface, else the
// rotors' lateral extent (a wingless multirotor).
double turbulence_span_m(const AircraftParams& p) {
  double b = 0.0;
  for (const LiftingSurfaceParams& s : p.surfaces) {
    b = std::max(b, s.symmetric ? s.span_m : 2.0 * (std::abs(s.root_quarter_chord_body_m.y()) + s.span_m));
  }
  if (b > 0.0) return b;
  for (const RotorMount& m : p.rotors) b = std::max(b, 2.0 * (std::abs(m.rotor.hub_pos_body_m.y()) + m.rotor.radius_m));
  return b;
}

}  // namespace

Simulation::Simulation(const Scenario& scenario) : Simulation(scenario, load_aircraft_file(scenario.aircraft_file)) {}

Simulation::Simulation(const Scenario& scenario, AircraftParams aircraft)
    : scenario_(scenario),
      uniform_wind_ned_mps_(scenario.wind_ned_mps),
      wind_field_(scenario.wind),
      aircraft_(with_run_options(scenario, std::move(aircraft))),
      rk4_(aircraft_.state_size()),
      ws_(aircraft_.make_workspace()),
      truth_ws_(aircraft_.make_workspace()),
      x_(StateVector::Zero(aircraft_.state_size())),
      x_before_(StateVector::Zero(aircraft_.state_size())),
      xdot_(StateVector::Zero(aircraft_.state_size())),
      actuator_faults_(actuator_layout(aircraft_.params()), nominal_rates(aircraft_)),
      rotor_failed_(static_cast<std::size_t>(aircraft_.rotor_count()), false) {
  step_ns_ = std::llround(scenario.frame_s * 1e9 / scenario.steps_per_frame);
  if (scenario_.turbulence) {
    scenario_.turbulence->wing_span_m = turbulence_span_m(aircraft_.params());
    AirframeTurbulence check(*scenario_.turbulence);  // a bad parameter fails here, not at the first step
  }
  check_fault_script();
  // The simulation flies the powertrain's dynamics (aircraft.h, "Rotor speed").
  ws_.ideal_governor = truth_ws_.ideal_governor = false;
  const std::size_t nr = static_cast<std::size_t>(aircraft_.rotor_count());
  truth_.rotor_speed_radps.assign(nr, 0.0);
  truth_.rotor_thrust_n.assign(nr, 0.0);
  truth_.tilt_rad.assign(nr, 0.0);
  truth_.surface_deflection_rad.assign(static_cast<std::size_t>(aircraft_.control_surface_count()), 0.0);

  const InitialCondition& ic = scenario.initial;
  if (aircraft_.params().command_limits.throttle_rotors) {
    // A throttle sets no speed to trim at or to idle at: the rotors start at rest.
    if (ic.kind == InitialCondition::Kind::kTrim) {
      throw std::invalid_argument("scenario '" + scenario.name + "': the aircraft '" + aircraft_.params().name +
                                  "' takes rotor throttle; it starts on the ground (initial.kind: ground), not in trim");
    }
    if (ic.rotor_speed_radps != 0.0) {
      throw std::invalid_argument("scenario '" + scenario.name + "': initial.rotor_speed_radps must be 0 for the aircraft '" +
                                  aircraft_.params().name + "' (its rotors take throttle and start at rest)");
    }
  }
  if (ic.kind == InitialCondition::Kind::kTrim) {
    reset_to_trim(ic.airspeed_mps, ic.altitude_m);
  } else {
    // At rest on the gear: all contacts touching, then 3 s of settling on the idle
    // controls so the initial condition is the static equilibrium.
    AircraftControls c = aircraft_.make_controls();
    std::fill(c.rotor_speed_radps.begin(), c.rotor_speed_radps.end(), ic.rotor_speed_radps);
    std::fill(c.rotor_collective_rad.begin(), c.rotor_collective_rad.end(), ic.collective_rad);
    std::fill(c.tilt_cmd_rad.begin(), c.tilt_cmd_rad.end(), aircraft_.params().scheduled_tilt_rad(0.0));
    double lowest = 0.0;
    for (const auto& k : aircraft_.params().gear.contacts) lowest = std::max(lowest, k.pos_body_m.z());
    StateVector x = StateVector::Zero(aircraft_.state_size());
    RigidBodyState b;
    b.pos_ned_m = Vec3(0.0, 0.0, -lowest);
    b.q_ned_body = quat_from_euler({0.0, 0.0, ic.heading_rad});
    RigidBody::write(b, aircraft_.body_slice().data(x));
    for (int i = 0; i < aircraft_.rotor_count(); ++i) {
      x[aircraft_.joint_slice(i).offset] = c.tilt_cmd_rad[static_cast<std::size_t>(i)];
    }
    settle_powertrain(c, x);
    AircraftSystem sys{aircraft_, c, environment(x), ws_};
    const int n = static_cast<int>(std::lround(3.0 / step_s()));
    for (int k = 0; k < n; ++k) {
      rk4_.step(sys, 0.0, step_s(), x);
      const std::string why = divergence(aircraft_.layout(), aircraft_.body_slice(), x);
      if (!why.empty()) {
        throw DivergenceError("scenario '" + scenario_.name + "': the physics diverged settling the aircraft on its " +
                              "gear (step " + std::to_string(k) + " of " + std::to_string(n) + "): " + why);
      }
    }
    // The settling is how the rest state is found, not part of the flight: the pack starts
    // the flight at its initial charge, with no energy spent.
    if (const Powertrain* pt = aircraft_.powertrain()) {
      pt->reset_battery(std::span<double>(aircraft_.powertrain_slice().data(x),
                                          static_cast<std::size_t>(aircraft_.powertrain_slice().size)));
    }
    initial_controls_ = c;
    x0_ = x;
  }
  scenario_x0_ = x0_;
  scenario_controls_ = initial_controls_;
  reset();
}

// The air at the step's start (time and the centre of gravity's height), held over the step.
Environment Simulation::environment(const StateVector& x) const {
  Environment e;
  const double height_agl_m = e.ground_z_ned_m - RigidBody::read(aircraft_.body_slice().data(x)).pos_ned_m.z();
  e.wind_ned_mps = mean_wind_ned_mps(height_agl_m) + turbulent_air_.wind_ned_mps;
  e.wind_gradient_ned_per_s = turbulent_air_.gradient_ned_per_s;
  if (field_turbulence_) e.turbulence_field = field_turbulence_->view();
  e.temperature_offset_k = scenario_.temperature_offset_k;
  e.origin_altitude_m = scenario_.origin.altitude_msl_m;
  return e;
}

Vec3 Simulation::mean_wind_ned_mps(double height_agl_m) const {
  return uniform_wind_ned_mps_ + wind_field_.wind_ned_mps(1e-9 * static_cast<double>(time_ns()), height_agl_m);
}

void Simulation::reset() { restart(scenario_x0_, scenario_controls_); }

void Simulation::restart(const StateVector& x0, const AircraftControls& u0) {
  x0_ = x0;
  initial_controls_ = u0;
  pad_unused_rotor_command(initial_controls_, aircraft_.params().command_limits,
                           static_cast<std::size_t>(aircraft_.rotor_count()));
  std::fill(rotor_failed_.begin(), rotor_failed_.end(), false);
  powertrain_faults_ = PowertrainFaults{};
  actuator_faults_.clear();
  x_ = x0_;
  uniform_wind_ned_mps_ = scenario_.wind_ned_mps;
  wind_field_ = WindField(scenario_.wind);
  controls_ = initial_controls_;
  effective_ = controls_;  // the actuators start where the initial condition has them
  frame_ = 0;
  step_ = 0;
  // The scenario's turbulence, from its start (the mean wind read at time 0). The scenario's
  // field is drawn once and restarted; one set_turbulence() drew is not the scenario's.
  turbulence_.reset();
  const std::optional<AirframeTurbulenceParams>& t = scenario_.turbulence;
  if (t && !t->field) turbulence_.emplace(*t);
  if (t && t->field) {
    if (field_turbulence_ && field_is_scenarios_) {
      field_turbulence_->restart();
    } else {
      field_turbulence_.emplace(*t, mean_wind_ned_mps(t->field->reference_height_m));
      field_is_scenarios_ = true;
    }
  } else {
    field_turbulence_.reset();
  }
  turbulent_air_ = TurbulentAir{};
  next_script_event_ = 0;
  sensors_frame_ = ~0ULL;
  truth_valid_ = false;
  stage_held_ = false;
  sensors_ = std::make_unique<SensorSuite>(scenario_.sensors, scenario_.origin, scenario_.frame_s, scenario_.seed);
  sensors_->set_utc_start_usec(scenario_.start_utc_usec);
  apply_effective_controls();
  // What the stepping workspace carries from one step to the next (the wing's ground image
  // reads the last circulations, aircraft.h) is primed from this state, so a reset flies as
  // a fresh start does, bit for bit.
  Aircraft::clear_step(ws_);
  aircraft_.derivative(effective_, environment(x_), x_, xdot_, ws_);
}

void Simulation::reset_to_trim(double airspeed_mps, double altitude_m) {
  TrimRequest r;
  r.airspeed_mps = airspeed_mps;
  r.altitude_m = scenario_.origin.altitude_msl_m + altitude_m;  // the atmosphere's altitude
  r.tilt_rad = aircraft_.params().scheduled_tilt_rad(airspeed_mps);
  r.rotor_speed_radps = scenario_.initial.rotor_speed_radps;
  const TrimResult t = trim_level_flight(aircraft_, r);
  if (!t.converged) {
    throw std::runtime_error("scenario '" + scenario_.name + "': no level-flight trim at " +
                             std::to_string(airspeed_mps) + " m/s, " + std::to_string(altitude_m) +
                             " m (residual " + std::to_string(t.residual_mps2) + " m/s^2)");
  }
  StateVector x = t.state;
  RigidBodyState b = RigidBody::read(aircraft_.body_slice().data(x));
  b.pos_ned_m = Vec3(0.0, 0.0, -altitude_m);
  b.q_ned_body = quat_from_euler({0.0, t.pitch_rad, scenario_.initial.heading_rad});
  RigidBody::write(b, aircraft_.body_slice().data(x));
  settle_powertrain(t.controls, x);
  restart(x, t.controls);
}

void Simulation::settle_powertrain(const AircraftControls& c, StateVector& x) {
  const Powertrain* pt = aircraft_.powertrain();
  if (!pt) return;
  // The rotors' torques at their commanded speeds (the ideal governor's derivative), then
  // each drive at that speed with its speed loop balancing that torque.
  Aircraft::Workspace w = aircraft_.make_workspace();
  StateVector xdot = StateVector::Zero(aircraft_.state_size());
  aircraft_.derivative(c, environment(x), x, xdot, w);
  pt->initial_state(c.rotor_speed_radps, w.rotor_torque_nm,
                    std::span<double>(aircraft_.powertrain_slice().data(x),
                                      static_cast<std::size_t>(aircraft_.powertrain_slice().size)));
}

std::int64_t Simulation::time_ns() const {
  return static_cast<std::int64_t>(frame_) * frame_ns() + static_cast<std::int64_t>(step_) * step_ns_;
}

void Simulation::set_controls(const AircraftControls& c) {
  const std::string why = command_error(c, aircraft_.params().command_limits,
                                        static_cast<std::size_t>(aircraft_.rotor_count()),
                                        static_cast<std::size_t>(aircraft_.control_surface_count()),
                                        aircraft_.params().name);
  if (!why.empty()) throw std::invalid_argument("controls: " + why);
  controls_ = c;
  pad_unused_rotor_command(controls_, aircraft_.params().command_limits,
                           static_cast<std::size_t>(aircraft_.rotor_count()));
  apply_effective_controls();
}

void Simulation::apply_effective_controls() {
  actuator_faults_.target(controls_, actuator_target_);
  actuator_faults_.merge(actuator_target_, effective_);
  if (aircraft_.powertrain()) {
    powertrain_faults_.rotor_stuck = rotor_failed_;
    ws_.powertrain_faults = truth_ws_.powertrain_faults = powertrain_faults_;
  }
  override_failed_rotors(effective_);
  truth_valid_ = false;
}

void Simulation::override_failed_rotors(AircraftControls& c) const {
  for (std::size_t i = 0; i < rotor_failed_.size(); ++i) {
    if (rotor_failed_[i]) {
      c.rotor_speed_radps[i] = 0.0;
      c.rotor_throttle[i] = 0.0;
      c.rotor_collective_rad[i] = 0.0;
    }
  }
}

void Simulation::set_actuator_fault(int channel, ActuatorFaultMode m, double value) {
  actuator_faults_.set(channel, m, value);
  apply_effective_controls();
}

void Simulation::step() {
  if (step_ == 0) run_fault_script();
  if (actuator_faults_.rate_limited()) {  // rate-limited actuators move a step's worth
    actuator_faults_.step(actuator_target_, effective_, step_s());
    override_failed_rotors(effective_);
  }
  advance_turbulence();
  AircraftSystem sys{aircraft_, effective_, environment(x_), ws_};
  sys.frame_start = step_ == 0;
  x_before_ = x_;  // same size: no allocation
  rk4_.step(sys, static_cast<double>(time_ns()) * 1e-9, step_s(), x_);
  truth_valid_ = false;
  stage_held_ = true;
  const std::string why = divergence(aircraft_.layout(), aircraft_.body_slice(), x_);
  if (!why.empty()) {
    // Back to the last good state: what the caller logs and publishes stays the last good one.
    x_ = x_before_;
    stage_held_ = false;
    char at[96];
    std::snprintf(at, sizeof at, "frame %llu, step %d (t = %.3f s)", static_cast<unsigned long long>(frame_), step_,
                  static_cast<double>(time_ns()) * 1e-9);
    throw DivergenceError(std::string("the physics diverged in ") + at + ": " + why + "; controls " +
                          describe_controls(effective_));
  }
  if (++step_ == scenario_.steps_per_frame) {
    step_ = 0;
    ++frame_;
  }
}

void Simulation::set_mean_wind(double speed_mps, double from_deg) {
  if (!(std::isfinite(speed_mps) && speed_mps >= 0.0 && speed_mps <= 100.0) || !std::isfinite(from_deg)) {
    throw std::invalid_argument("wind: speed must be in [0, 100] m/s and the direction finite (got " +
                                std::to_string(speed_mps) + " m/s from " + std::to_string(from_deg) + " deg)");
  }
  WindFieldParams p = wind_field_.params();
  p.mean.speed_mps = speed_mps;
  p.mean.from_deg = from_deg;
  wind_field_ = WindField(p);
  uniform_wind_ned_mps_ = Vec3::Zero();
}

void Simulation::add_gust(const Vec3& amplitude_ned_mps, double rise_s, GustShape shape) {
  if (!amplitude_ned_mps.allFinite() || amplitude_ned_mps.norm() > 100.0 || !(rise_s > 0.0 && rise_s <= 600.0)) {
    throw std::invalid_argument("gust: amplitude must be finite and at most 100 m/s, the rise in (0, 600] s (got |" +
                                std::to_string(amplitude_ned_mps.norm()) + "| m/s over " + std::to_string(rise_s) + " s)");
  }
  WindFieldParams p = wind_field_.params();
  p.gusts.push_back({1e-9 * static_cast<double>(time_ns()), rise_s, amplitude_ned_mps, shape});
  wind_field_ = WindField(p);
}

void Simulation::set_turbulence(const std::optional<AirframeTurbulenceParams>& p) {
  if (!p) {
    turbulence_.reset();
    field_turbulence_.reset();
    turbulent_air_ = TurbulentAir{};
    return;
  }
  AirframeTurbulenceParams q = *p;
  q.wing_span_m = turbulence_span_m(aircraft_.params());
  const bool had_field = field_turbulence_.has_value();
  if (q.field) {  // a bad parameter throws before anything changed
    field_turbulence_.emplace(FieldTurbulence(q, mean_wind_ned_mps(q.field->reference_height_m)));
    field_is_scenarios_ = false;
    turbulence_.reset();
  } else {
    turbulence_ = AirframeTurbulence(q);
    field_turbulence_.reset();
  }
  // The held air of the model switched from (until the next step) is not the new model's.
  if (had_field || q.field) turbulent_air_ = TurbulentAir{};
}

void Simulation::advance_turbulence() {
  if (!turbulence_ && !field_turbulence_) return;
  const RigidBodyState b = RigidBody::read(aircraft_.body_slice().data(x_));
  const double height_agl_m = Environment{}.ground_z_ned_m - b.pos_ned_m.z();
  if (field_turbulence_) {
    turbulent_air_ = field_turbulence_->step(step_s(), height_agl_m, b.pos_ned_m,
                                             mean_wind_ned_mps(field_turbulence_->params().field->reference_height_m));
    return;
  }
  const Quat q = b.q_ned_body.normalized();
  turbulent_air_ = turbulence_->step(step_s(), height_agl_m, q * b.vel_body_mps - mean_wind_ned_mps(height_agl_m),
                                     euler_from_quat(q).yaw_rad);
}

void Simulation::step_frame() {
  do {
    step();
  } while (step_ != 0);
}

void Simulation::compute_truth() {
  // The loads of the step that ended here, as its last RK4 stage left them in the stepping
  // workspace (simulation.h, truth()): no derivative of the truth's own. Without such a
  // stage, this state's own, in a workspace of its own (not the held wake field, and
  // without touching it: a frame-held field must not depend on when truth is read).
  const Environment env = environment(x_);
  truth_source_ = &ws_;
  if (!stage_held_) {
    aircraft_.derivative(effective_, env, x_, xdot_, truth_ws_);
    truth_source_ = &truth_ws_;
  }
  const AircraftLoads& loads = truth_source_->loads;
  const RigidBodyState b = RigidBody::read(aircraft_.body_slice().data(x_));
  VehicleTruth& t = truth_;
  t.frame = frame_;
  t.time_ns = time_ns();
  t.pos_ned_m = b.pos_ned_m;
  t.geodetic = ned_to_geodetic(scenario_.origin, b.pos_ned_m);
  t.q_ned_body = b.q_ned_body.normalized();
  t.euler = euler_from_quat(t.q_ned_body);
  t.vel_body_mps = b.vel_body_mps;
  t.vel_ned_mps = t.q_ned_body * b.vel_body_mps;
  t.omega_body_radps = b.omega_body_radps;
  t.specific_force_body_mps2 = loads.total().force_body_n / aircraft_.params().body.mass_kg;
  // d(v_ned)/dt = R (dv_body/dt + omega x v_body) = R f + g (rigid_body.cpp's vel_dot)
  t.accel_ned_mps2 = t.q_ned_body * t.specific_force_body_mps2 + Vec3(0.0, 0.0, kGravity_mps2);
  const Vec3 air = b.vel_body_mps - t.q_ned_body.conjugate() * env.wind_ned_mps;
  t.true_airspeed_mps = air.norm();
  t.angle_of_attack_rad = std::atan2(air.z(), air.x());
  t.sideslip_rad = t.true_airspeed_mps > 0.0 ? std::asin(std::clamp(air.y() / t.true_airspeed_mps, -1.0, 1.0)) : 0.0;
  for (std::size_t i = 0; i < t.rotor_speed_radps.size(); ++i) {
    t.rotor_speed_radps[i] = aircraft_.rotor_speed_radps(effective_, x_, static_cast<int>(i));
    t.rotor_thrust_n[i] = truth_source_->rotor_thrust_n[i];
    t.tilt_rad[i] = x_[aircraft_.joint_slice(static_cast<int>(i)).offset];
  }
  std::copy(effective_.deflection_rad.begin(), effective_.deflection_rad.end(), t.surface_deflection_rad.begin());
  t.loads = loads;
  truth_valid_ = true;
}

bool Simulation::powertrain_truth(PowertrainTruth& t) {
  const PowertrainOutput* p = powertrain();
  if (!p) return false;
  const Powertrain& pt = *aircraft_.powertrain();
  const std::span<const double> xp(aircraft_.powertrain_slice().data(x_),
                                   static_cast<std::size_t>(aircraft_.powertrain_slice().size));
  t.frame = frame_;
  t.time_ns = time_ns();
  t.bus_voltage_v = p->bus_voltage_v;
  t.pack_current_a = p->battery.current_a;
  t.pack_power_w = p->battery.power_w;
  t.available_power_w = p->battery.available_power_w;
  t.pack_limited = p->current_scale < 1.0;
  t.state_of_charge = pt.state_of_charge(xp);
  t.energy_delivered_j = pt.energy_delivered_j(xp);
  const std::size_t n = p->drives.size();
  t.rotor_speed_radps.resize(n);
  t.motor_current_a.resize(n);
  t.rotor_torque_nm.resize(n);
  t.shaft_power_w.resize(n);
  t.bus_power_w.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const DriveOutput& d = p->drives[i];
    t.rotor_speed_radps[i] = d.rotor_speed_radps;
    t.motor_current_a[i] = d.current_a;
    t.rotor_torque_nm[i] = d.rotor_torque_nm;
    t.shaft_power_w[i] = d.shaft_power_w;
    t.bus_power_w[i] = d.bus_power_w;
  }
  return true;
}

const VehicleTruth& Simulation::truth() {
  if (!truth_valid_) compute_truth();
  return truth_;
}

const SensorFrame& Simulation::sensors() {
  if (sensors_frame_ == frame_) return sensors_->last();
  if (step_ != 0) throw std::logic_error("sensors are sampled at a frame start");
  run_fault_script();  // a fault set at this frame acts on its sample
  const VehicleTruth& t = truth();
  SensorTruth s;
  s.time_ns = t.time_ns;
  s.pos_ned_m = t.pos_ned_m;
  s.vel_ned_mps = t.vel_ned_mps;
  s.q_ned_body = t.q_ned_body;
  s.omega_body_radps = t.omega_body_radps;
  s.specific_force_body_mps2 = t.specific_force_body_mps2;
  s.vel_air_body_mps = t.vel_body_mps - t.q_ned_body.conjugate() * environment(x_).wind_ned_mps;
  s.air = isa(std::clamp(scenario_.origin.altitude_msl_m - t.pos_ned_m.z(), -2000.0, 32000.0),
              scenario_.temperature_offset_k);
  sensors_frame_ = frame_;
  return sensors_->sample(frame_, s);
}

void Simulation::fail_rotor(int index) {
  if (index < 0 || index >= aircraft_.rotor_count()) {
    throw std::out_of_range("fault: rotor index " + std::to_string(index) + " out of range (the aircraft has " +
                            std::to_string(aircraft_.rotor_count()) + " rotors)");
  }
  rotor_failed_[static_cast<std::size_t>(index)] = true;
  if (aircraft_.powertrain()) {
    // A failed rotor stops: seized, its drive's speed state to 0 and held there.
    x_[aircraft_.powertrain_slice().offset + index * ElectricDrive::state_size()] = 0.0;
    stage_held_ = false;  // the state is no longer the one the last stage ended at
  }
  apply_effective_controls();
}

void Simulation::fail_motor(int index) {
  const Powertrain& pt = powertrain_for_fault("motor failure");
  check_drive_index(pt, index);
  powertrain_faults_.motor_failed.resize(static_cast<std::size_t>(pt.drive_count()), false);
  powertrain_faults_.motor_failed[static_cast<std::size_t>(index)] = true;
  apply_effective_controls();
}

void Simulation::limit_drive_current(int index, double scale) {
  const Powertrain& pt = powertrain_for_fault("drive current limit");
  check_drive_index(pt, index);
  if (!(scale >= 0.0 && scale <= 1.0)) {
    throw std::invalid_argument("fault: drive current limit scale must be in 0..1, got " + std::to_string(scale));
  }
  powertrain_faults_.max_current_scale.resize(static_cast<std::size_t>(pt.drive_count()), 1.0);
  powertrain_faults_.max_current_scale[static_cast<std::size_t>(index)] = scale;
  apply_effective_controls();
}

void Simulation::lose_cell_strings(int count) {
  const Powertrain& pt = powertrain_for_fault("cell strings lost");
  const int left = pt.params().battery.n_parallel - powertrain_faults_.strings_lost;
  if (count < 1 || count >= left) {
    throw std::invalid_argument("fault: cell strings lost must be 1.." + std::to_string(left - 1) + " (the pack has " +
                                std::to_string(left) + " strings left), got " + std::to_string(count));
  }
  powertrain_faults_.strings_lost += count;
  apply_effective_controls();
}

const Powertrain& Simulation::powertrain_for_fault(const char* what) const {
  if (!aircraft_.powertrain()) {
    throw std::invalid_argument(std::string("fault: ") + what + ": the aircraft '" + aircraft_.params().name +
                                "' has no powertrain");
  }
  return *aircraft_.powertrain();
}

void Simulation::check_drive_index(const Powertrain& pt, int index) const {
  if (index < 0 || index >= pt.drive_count()) {
    throw std::out_of_range("fault: drive index " + std::to_string(index) + " out of range (the aircraft has " +
                            std::to_string(pt.drive_count()) + " drives)");
  }
}

void Simulation::clear_faults() {
  std::fill(rotor_failed_.begin(), rotor_failed_.end(), false);
  powertrain_faults_ = PowertrainFaults{};
  sensors_->faults().clear();
  actuator_faults_.clear();
  apply_effective_controls();
}

void Simulation::check_fault_script() {
  const ActuatorLayout layout = actuator_layout(aircraft_.params());
  script_.clear();
  script_targets_.clear();
  for (std::size_t i = 0; i < scenario_.faults.size(); ++i) {
    const ScriptedFault& f = scenario_.faults[i];
    int target = -1;
    try {
      switch (f.kind) {
        case ScriptedFault::Kind::kSensor: {
          SensorFaultStage scratch(scenario_.sensors, 0);
          scratch.set(f.sensor, f.sensor_mode, f.value, f.probability, 0, SensorFrame{});
          break;
        }
        case ScriptedFault::Kind::kActuator: {
          const auto c = actuator_faults_.channel_named(f.target);
          if (!c) {
            std::string names;
            for (int k = 0; k < actuator_faults_.channel_count(); ++k) {
              names += (k ? ", " : "") + actuator_faults_.channel_name(k);
            }
            throw std::invalid_argument("no actuator '" + f.target + "' on aircraft '" + layout.aircraft_name +
                                        "' (its actuators: " + names + ")");
          }
          ActuatorFaultStage scratch = actuator_faults_;
          scratch.set(*c, f.actuator_mode, f.value);
          target = *c;
          break;
        }
        case ScriptedFault::Kind::kRotorFailure:
        case ScriptedFault::Kind::kMotorFailure:
        case ScriptedFault::Kind::kDriveCurrentLimit: {
          const auto it = std::find(layout.rotor_names.begin(), layout.rotor_names.end(), f.target);
          if (it == layout.rotor_names.end()) {
            throw std::invalid_argument("no rotor '" + f.target + "' on aircraft '" + layout.aircraft_name + "'");
          }
          target = static_cast<int>(it - layout.rotor_names.begin());
          if (f.kind != ScriptedFault::Kind::kRotorFailure && !aircraft_.powertrain()) {
            throw std::invalid_argument("aircraft '" + layout.aircraft_name + "' has no powertrain");
          }
          if (f.kind == ScriptedFault::Kind::kDriveCurrentLimit && !(f.value >= 0.0 && f.value <= 1.0)) {
            throw std::invalid_argument("the current limit's scale must be in 0..1");
          }
          break;
        }
        case ScriptedFault::Kind::kCellStringsLost:
          if (!aircraft_.powertrain()) throw std::invalid_argument("aircraft '" + layout.aircraft_name + "' has no powertrain");
          break;
      }
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(f.where + ": " + e.what());
    }
    script_targets_.push_back(target);
    script_.push_back({f.frame, i, false});
    if (f.until_frame) script_.push_back({*f.until_frame, i, true});
  }
  std::stable_sort(script_.begin(), script_.end(), [](const ScriptEvent& a, const ScriptEvent& b) { return a.frame < b.frame; });
}

void Simulation::run_fault_script() {
  while (next_script_event_ < script_.size() && script_[next_script_event_].frame <= frame_) {
    const ScriptEvent& e = script_[next_script_event_++];
    apply_scripted(scenario_.faults[e.fault], script_targets_[e.fault], e.clear);
  }
}

void Simulation::apply_scripted(const ScriptedFault& f, int target, bool clear) {
  switch (f.kind) {
    case ScriptedFault::Kind::kSensor:
      if (clear) {
        sensors_->faults().clear(f.sensor, f.sensor_mode);
      } else {
        set_sensor_fault(f.sensor, f.sensor_mode, f.value, f.probability);
      }
      break;
    case ScriptedFault::Kind::kActuator:
      if (clear) {
        actuator_faults_.clear(target);
        apply_effective_controls();
      } else {
        set_actuator_fault(target, f.actuator_mode, f.value);
      }
      break;
    case ScriptedFault::Kind::kRotorFailure: fail_rotor(target); break;
    case ScriptedFault::Kind::kMotorFailure: fail_motor(target); break;
    case ScriptedFault::Kind::kDriveCurrentLimit: limit_drive_current(target, f.value); break;
    case ScriptedFault::Kind::kCellStringsLost: lose_cell_strings(static_cast<int>(f.value)); break;
  }
}

void Simulation::set_sensor_fault(SensorChannel c, SensorFaultMode m, double value, double probability) {
  sensors_->faults().set(c, m, value, probability, time_ns(), sensors_->last());
}

std::vector<std::string> Simulation::active_faults() const {
  std::vector<std::string> f;
  for (std::size_t i = 0; i < rotor_failed_.size(); ++i) {
    if (rotor_failed_[i]) f.push_back("rotor_failure:" + aircraft_.params().rotors[i].name);
  }
  const PowertrainFaults& p = powertrain_faults_;
  for (std::size_t i = 0; i < p.motor_failed.size(); ++i) {
    if (p.motor_failed[i]) f.push_back("motor_failure:" + aircraft_.params().rotors[i].name);
  }
  for (std::size_t i = 0; i < p.max_current_scale.size(); ++i) {
    if (p.max_current_scale[i] < 1.0) {
      f.push_back("drive_current_limit:" + aircraft_.params().rotors[i].name + ":" + std::to_string(p.max_current_scale[i]));
    }
  }
  if (p.strings_lost > 0) f.push_back("cell_strings_lost:" + std::to_string(p.strings_lost));
  for (std::string& s : sensors_->faults().active()) f.push_back(std::move(s));
  for (std::string& s : actuator_faults_.active()) f.push_back(std::move(s));
  return f;
}

}  // namespace evtol
