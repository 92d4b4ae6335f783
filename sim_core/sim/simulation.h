#pragma once
// One aircraft in one scenario, advanced step by step: the deterministic core that
// the evtol_sim node drives (the node owns clocks and DDS; this owns the physics).
//
// Time is counted in integers: frame k starts at k * frame_ns, each of its
// steps_per_frame RK4 steps is step_ns long. Controls set with set_controls() act
// from the next step on (the paper's HIL: a command takes effect at a step
// boundary). Sensors are sampled once per frame, at its start; the same seed and the
// same sequence of controls give bit-identical states and samples.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim_core/aircraft/aircraft.h"
#include "sim_core/dynamics/rk4.h"
#include "sim_core/environment/field_turbulence.h"
#include "sim_core/sim/actuator_faults.h"
#include "sim_core/sensors/sensor_suite.h"
#include "sim_core/sim/scenario.h"
#include "idl/contract/powertrain_truth.h"
#include "idl/contract/vehicle_truth.h"

namespace evtol {

class Simulation {
 public:
  explicit Simulation(const Scenario& scenario);
  // With the aircraft given instead of read from scenario.aircraft_file (a campaign's run:
  // its mass or centre of gravity changed); the scenario's run options still apply.
  Simulation(const Scenario& scenario, AircraftParams aircraft);

  const Scenario& scenario() const { return scenario_; }
  const Aircraft& aircraft() const { return aircraft_; }
  void use_blade_loop(BladeLoop loop) { aircraft_.use_blade_loop(loop); }

  // Back to the scenario's initial condition at frame 0 (sensor noise restarts from
  // its seed; every fault is cleared), or to steady level flight at a trim point
  // (throws std::runtime_error when the trim does not converge; the state is then
  // unchanged). A trim-point reset does not replace the scenario's initial condition:
  // a later reset() goes back to the scenario's.
  void reset();
  void reset_to_trim(double airspeed_mps, double altitude_m);

  // The air at run time (SimControl), until the next reset, which goes back to the
  // scenario's. Each throws std::invalid_argument naming the bad value and changes nothing.
  // The mean wind from now on: speed at the reference height, blowing from from_deg; it
  // replaces the scenario's uniform wind and its wind block's mean (shear and reference
  // height stay the block's; none at 10 m without one).
  void set_mean_wind(double speed_mps, double from_deg);
  // A 1-cosine gust (wind_field.h) starting at the current time.
  void add_gust(const Vec3& amplitude_ned_mps, double rise_s, GustShape shape);
  // Turbulence from now on (a fresh field from its seed; the span is the aircraft's; a
  // frozen field when p->field is set, drawn now), or none.
  void set_turbulence(const std::optional<AirframeTurbulenceParams>& p);

  // The controls of the current initial condition (trim, or idle on the ground).
  const AircraftControls& initial_controls() const { return initial_controls_; }
  const AircraftControls& controls() const { return controls_; }
  // Throws std::invalid_argument naming the field, index and range when `c` is not a command
  // the aircraft takes (command_limits.h: sizes, finite, within the aircraft file's limits).
  void set_controls(const AircraftControls& c);

  std::uint64_t frame() const { return frame_; }
  int step_in_frame() const { return step_; }
  std::int64_t time_ns() const;
  std::int64_t frame_ns() const { return step_ns_ * scenario_.steps_per_frame; }
  double step_s() const { return static_cast<double>(step_ns_) * 1e-9; }

  // One RK4 step. Throws DivergenceError (divergence_guard.h) naming the state and value
  // when the step's result is not a state to go on from; the state is then the one before
  // the step, and the simulation should not be stepped again before a reset.
  void step();
  void step_frame();  // the remaining steps of the current frame

  // Sensors at the start of the current frame (sampled once; later calls in the same
  // frame return the same sample).
  const SensorFrame& sensors();
  // Truth at the current state. Its loads (and the specific force, acceleration, rotor
  // thrusts and powertrain outputs made of them) are the last RK4 stage's, held from the
  // step that ended here: the stage at the step's end time, at x + h k3 (x_end differs from
  // it by h/6 (k1 + 2 k2 - 4 k3 + k4), O(h^3) for smooth dynamics); no derivative of its
  // own. After a reset, a restart or a fault that sets a state, before a step, the loads
  // are computed from the state itself (the only time truth() runs a derivative).
  const VehicleTruth& truth();

  // Faults.
  // A failed rotor stops at once and produces nothing (with a powertrain: seized, its
  // drive's speed held at 0, no current); throws std::out_of_range.
  void fail_rotor(int index);
  // Powertrain faults (std::invalid_argument for an aircraft without a powertrain or a value
  // out of range, naming it): motor `index` gives no torque (its rotor coasts down); drive
  // `index`'s current limit scaled to `scale` (0..1); `count` of the pack's parallel strings
  // lost (1 .. parallel - 1; they add up).
  void fail_motor(int index);
  void limit_drive_current(int index, double scale);
  void lose_cell_strings(int count);
  // An actuator fault from the next step on (sim/actuator_faults.h; channel_named() finds a
  // channel by name); std::invalid_argument for a channel or value out of range.
  void set_actuator_fault(int channel, ActuatorFaultMode m, double value);
  const ActuatorFaultStage& actuator_faults() const { return actuator_faults_; }
  void clear_faults();
  // A sensor fault from the next sample on (sensors/sensor_faults.h); std::invalid_argument
  // for a value out of range.
  void set_sensor_fault(SensorChannel c, SensorFaultMode m, double value, double probability = 0.0);
  std::vector<std::string> active_faults() const;

  const StateVector& state() const { return x_; }
  // The powertrain at the current state (bus, pack, each drive; as the truth's loads, the
  // last stage's), or nullptr for an aircraft without one; valid until the next step.
  const PowertrainOutput* powertrain() {
    if (!aircraft_.powertrain()) return nullptr;
    truth();
    return &truth_source_->powertrain_out;
  }
  // The same as the contract's plain values (PowertrainState over DDS); false without one.
  bool powertrain_truth(PowertrainTruth& out);
  void set_profiler(DerivativeProfiler* p) { ws_.profiler = p; }
  // The scenario's turbulence over the step that ended last (zero without a turbulence block).
  const TurbulentAir& turbulent_air() const { return turbulent_air_; }

 private:
  void apply_effective_controls();
  void override_failed_rotors(AircraftControls& c) const;
  // The scenario's fault script: checked when built (errors name the scenario file and key),
  // run at each frame's start.
  void check_fault_script();
  void run_fault_script();
  void apply_scripted(const ScriptedFault& f, int target, bool clear);
  void restart(const StateVector& x0, const AircraftControls& u0);
  void compute_truth();
  // With a powertrain: its drives at the controls' rotor speeds, speed loops settled.
  void settle_powertrain(const AircraftControls& c, StateVector& x);
  const Powertrain& powertrain_for_fault(const char* what) const;
  void check_drive_index(const Powertrain& pt, int index) const;
  Environment environment(const StateVector& x) const;
  // The wind without turbulence at the current time and a height above the ground.
  Vec3 mean_wind_ned_mps(double height_agl_m) const;

  // With a turbulence block: advances the field one step from x_ (the step's start).
  void advance_turbulence();

  Scenario scenario_;
  // The air now: the scenario's, or what set_mean_wind / add_gust / set_turbulence made of it.
  Vec3 uniform_wind_ned_mps_;
  WindField wind_field_;
  // scenario_.turbulence over this aircraft, restarted from its seed by restart(); the air it
  // gave at the current step's start, held over the step (zero before the first step).
  std::optional<AirframeTurbulence> turbulence_;
  // Or, with a field: grid (turbulence: {field: ...}), the frozen field, drawn once and
  // restarted (the same field, the air back at the start) at each reset.
  std::optional<FieldTurbulence> field_turbulence_;
  bool field_is_scenarios_ = false;  // field_turbulence_ is the scenario's (else set_turbulence's)
  TurbulentAir turbulent_air_;
  Aircraft aircraft_;
  Rk4 rk4_;
  Aircraft::Workspace ws_;        // stepping (holds the wake field and the last stage's outputs)
  Aircraft::Workspace truth_ws_;  // compute_truth() when no step has ended at x_ (stage_held_ false)
  const Aircraft::Workspace* truth_source_ = &truth_ws_;  // whose loads the truth holds
  StateVector x_, x_before_, x0_, xdot_, scenario_x0_;
  AircraftControls scenario_controls_;
  AircraftControls initial_controls_, controls_, effective_;
  ActuatorFaultStage actuator_faults_;
  AircraftControls actuator_target_;  // what the actuators aim for (the faults' target())
  struct ScriptEvent {
    std::uint64_t frame;
    std::size_t fault;
    bool clear;
  };
  std::vector<ScriptEvent> script_;   // by frame, then file order
  std::vector<int> script_targets_;   // per scripted fault: actuator channel or rotor index (-1)
  std::size_t next_script_event_ = 0;
  std::vector<bool> rotor_failed_;
  PowertrainFaults powertrain_faults_;  // besides rotor_failed_ (their rotor_stuck)
  std::unique_ptr<SensorSuite> sensors_;
  std::int64_t step_ns_ = 0;
  std::uint64_t frame_ = 0;
  int step_ = 0;
  std::uint64_t sensors_frame_ = ~0ULL;
  bool truth_valid_ = false;
  bool stage_held_ = false;  // ws_ holds the last stage of a step that ended at x_
  VehicleTruth truth_;
};

}  // namespace evtol
