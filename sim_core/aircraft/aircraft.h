#pragma once
// The whole aircraft assembled from components (paper 5.1): a 6-DOF rigid body with
// rotors on tilt joints, vortex-lattice lifting surfaces, a table fuselage and
// landing gear, all in one state vector advanced by RK4 (dynamics/rk4.h).
//
// State layout (StateLayout): rigid body (13), then per rotor its own states and its
// tilt joint's (2), then, when the aircraft has an electric powertrain
// (components/powertrain.h), its states (per rotor its drive's: rotor speed, speed-loop
// integral; the pack's; the energy delivered). No code here knows how many rotors or
// surfaces there are: the params hold lists and the builder (aircraft_config.h) fills them
// from YAML.
//
// Rotor speed: without a powertrain each rotor turns at its commanded speed. With one, the
// rotor's speed is its drive's state (the command is the drive's speed reference, or its
// throttle), driven by the motor's torque against the rotor's aerodynamic torque, and the
// body feels the reaction of the rotor's spin-up, s J dOmega/dt about +z_hub (the rotor's
// angular velocity is -s Omega z_hub; its gyroscopic moment omega_body x h is neglected, as
// without a powertrain). Workspace::ideal_governor (the default, for trim, modes and the
// analysis tools) holds every rotor at its commanded speed even then: a governor with no
// lag and no limit, the powertrain's states frozen (zero rate). The simulation turns it off.
//
// Reads (AircraftControls): per rotor speed and collective, per tilt joint its
// command, per control surface its deflection. Environment: wind (NED), ground
// height, ISA temperature offset.
// Interference (interference/interference.h): the upstream rotors' slipstreams act on
// the lifting surfaces and on the other rotors through their external-velocity hooks.
// Ground effect (components/ground_effect.h): each rotor's inflow factor from its hub's
// height above the ground, its shaft's tilt from the vertical and its in-plane speed, in
// every derivative() (pure); the lattice's ground image only in the simulation's steps
// (prepare_step: from the circulations of the last derivative(), held like the wake
// field), so the analysis (trim, modes: free flight) sees no wing ground effect.

#include <memory>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "idl/contract/actuator_layout.h"
#include "idl/contract/aircraft_controls.h"
#include "idl/contract/loads.h"
#include "sim_core/components/fuselage.h"
#include "sim_core/components/ground_effect.h"
#include "sim_core/components/landing_gear.h"
#include "sim_core/components/rotor.h"
#include "sim_core/components/tilt_joint.h"
#include "sim_core/components/vortex_lattice.h"
#include "sim_core/components/powertrain.h"
#include "sim_core/dynamics/rigid_body.h"
#include "sim_core/dynamics/state_layout.h"
#include "sim_core/math/cpu_features.h"
#include "sim_core/environment/turbulence_field.h"
#include "sim_core/interference/interference.h"

namespace evtol {

struct RotorMount {
  std::string name;
  RotorParams rotor;   // hub pose = the pose at zero tilt
  TiltJointParams joint;
};

struct AircraftParams {
  std::string name;
  RigidBodyParams body;
  std::vector<RotorMount> rotors;
  std::vector<LiftingSurfaceParams> surfaces;
  std::vector<FuselageParams> fuselages;  // zero or one in practice
  LandingGearParams gear;
  // Tilt versus true airspeed for trim and the controller (linear between points,
  // held beyond the ends).
  std::vector<double> tilt_schedule_speed_mps, tilt_schedule_rad;
  double scheduled_tilt_rad(double airspeed_mps) const;
  InterferenceParams interference;  // all classes off unless the config says otherwise
  // Ground effect (components/ground_effect.h): the rotors' inflow and the lattice's
  // image near the ground plane (Environment::ground_z_ned_m). Off unless the config says.
  GroundEffectParams ground_effect;
  std::optional<PowertrainParams> powertrain;  // none: every rotor at its commanded speed
  // What a command may ask (idl/contract/command_limits.h): `command_limits`, and each
  // rotor's tilt joint range.
  CommandLimits command_limits;
  // How fast the actuators follow their commands (`actuator_rates`, per second; infinity:
  // at once): collective and surfaces; rotor speed only for an aircraft without a powertrain
  // (with one, the drives' dynamics set it); tilt by each joint's rate_limit_deg_s.
  struct ActuatorRates {
    double collective_radps = std::numeric_limits<double>::infinity();
    double deflection_radps = std::numeric_limits<double>::infinity();
    double rotor_speed_radps2 = std::numeric_limits<double>::infinity();
  } actuator_rates;
};

// The built aircraft's actuators (the contract's ActuatorLayout), in the file's order.
ActuatorLayout actuator_layout(const AircraftParams& params);

// Optional timing hook for the per-part compute breakdown of the paper's Table 5.
// The library has no clocks (DESIGN.md, layer 1): a node that wants the figures
// implements this with its clock and sets Workspace::profiler.
enum class ModelPart { kRotorAero, kInterference, kLattice, kModelSolution };
class DerivativeProfiler {
 public:
  virtual ~DerivativeProfiler() = default;
  virtual void enter(ModelPart part) = 0;  // the time from here to the next enter() is `part`'s
};

struct Environment {
  Vec3 wind_ned_mps = Vec3::Zero();  // at the centre of gravity
  // The wind's gradient over the airframe (turbulence's angular components,
  // environment/airframe_turbulence.h): the wind at r from the centre of gravity, NED, is
  // wind_ned_mps + wind_gradient_ned_per_s r. Each rotor's blade elements and each lattice
  // control point read it where they are; the fuselage reads the centre of gravity's.
  Mat3 wind_gradient_ned_per_s = Mat3::Zero();
  // A frozen turbulence field (environment/turbulence_field.h), when set: each blade element
  // (read every half cell along the blade, at most 64 reads, linear between), each lattice control point, each
  // hub and the centre of gravity read it where they are at the stage's state, adding
  // wind(p) - the view's reference (which wind_ned_mps already holds).
  TurbulenceFieldView turbulence_field;
  double ground_z_ned_m = 0.0;
  double temperature_offset_k = 0.0;
  double origin_altitude_m = 0.0;  // ISA altitude of the NED origin (the atmosphere uses origin - z)
};

class Aircraft {
 public:
  explicit Aircraft(AircraftParams p);

  const AircraftParams& params() const { return params_; }
  const StateLayout& layout() const { return layout_; }
  int state_size() const { return layout_.size(); }
  int rotor_count() const { return static_cast<int>(rotors_.size()); }
  int control_surface_count() const { return lattice_ ? lattice_->control_count() : 0; }
  const Rotor& rotor(int i) const { return rotors_[static_cast<std::size_t>(i)]; }
  // The vectorised kernels or the scalar reference (the benchmarks compare the two): the
  // rotors' blade loop (Rotor::use_blade_loop; kAvx2 for each rotor that can run it) and the
  // lattice's dense products (VortexLattice::use_avx2_products), where the CPU has
  // AVX2 and FMA.
  void use_blade_loop(BladeLoop loop) {
    for (Rotor& r : rotors_) {
      if (loop == BladeLoop::kScalar || r.blade_row_avx2_available()) r.use_blade_loop(loop);
    }
    if (lattice_) lattice_->use_avx2_products(loop == BladeLoop::kAvx2 && cpu_has_avx2_fma());
  }
  StateSlice body_slice() const { return body_slice_; }
  StateSlice rotor_slice(int i) const { return rotor_slices_[static_cast<std::size_t>(i)]; }
  StateSlice joint_slice(int i) const { return joint_slices_[static_cast<std::size_t>(i)]; }
  const Powertrain* powertrain() const { return powertrain_ ? &*powertrain_ : nullptr; }
  StateSlice powertrain_slice() const { return powertrain_slice_; }
  // Rotor i's speed at state x under controls c (the state with a powertrain, else the command).
  double rotor_speed_radps(const AircraftControls& c, const StateVector& x, int i) const;

  // Scratch the derivative needs (lattice workspace and outputs, per-rotor buffers);
  // owned by the caller so derivative() stays const and allocation-free.
  struct Workspace {
    VortexLattice::Workspace lattice;
    VortexLatticeOutput lattice_out;
    std::vector<Vec3> no_external;  // empty span for the interference hook
    std::vector<double> rotor_thrust_n;  // per rotor, along -z hub, from the last derivative()
    DerivativeProfiler* profiler = nullptr;
    // Interference scratch: each rotor's joint output and wake, the velocities the wakes
    // add at the lattice's control points and at every rotor's blade elements.
    std::vector<TiltJointOutput> joints;
    std::vector<Slipstream> slipstreams;
    std::vector<Vec3> lattice_external;
    std::vector<Vec3> lattice_air;  // lattice_external plus a frozen field's part
    // A frozen field's wind at each control point relative to the centre of gravity's, body
    // axes, read at the step's start (prepare_turbulence_step) and held over its stages.
    bool lattice_field_held = false;
    std::vector<Vec3> lattice_field;
    std::vector<std::vector<Vec3>> rotor_external;
    std::vector<Vec3> element_pos;  // one rotor's blade elements, body axes
    // The per-step interference field (prepare_step): wakes frozen over one RK4 step,
    // their velocities at the lattice and on a polar grid over each disc (hub axes).
    bool step_field_valid = false;
    std::vector<TiltJointOutput> step_joints;
    std::vector<std::vector<Vec3>> rotor_grid;
    std::vector<std::vector<double>> grid_radius;
    std::vector<std::vector<int>> grid_index;      // per rotor, per element: grid radius below it
    std::vector<std::vector<double>> grid_weight;  // and the weight of the one above
    // per rotor, [azimuth][element]: the grid at each element's radius (rotor_grid_used only)
    std::vector<std::vector<Vec3>> rotor_grid_at_elements;
    std::vector<bool> rotor_grid_used;
    // The powertrain (when the aircraft has one): see "Rotor speed" above.
    bool ideal_governor = true;
    PowertrainFaults powertrain_faults;
    std::vector<double> rotor_torque_nm;  // per rotor, the aerodynamic shaft torque, from the last derivative()
    PowertrainOutput powertrain_out;      // from the last derivative()
    AircraftLoads loads;                  // from the last derivative() (what it also writes to loads_out)
    // Ground effect: each rotor's ground_inflow_factor in the last derivative(), and the
    // lattice image's weight (0: none) and velocities of the last prepare_step.
    std::vector<double> rotor_ground_factor;
    double wing_image_weight = 0.0;
    std::vector<Vec3> lattice_ground;
  };
  Workspace make_workspace() const;

  AircraftControls make_controls() const;  // sized, zero

  // Without prepare_step (analysis: trim, modes) every call computes the rotors' wakes
  // from its own state: exact and pure. The simulation's RK4 calls prepare_step at each
  // step's start (AircraftSystem::pre_step): the wakes and their velocities at the
  // lattice and on each disc are then held over the step ("found from geometry each
  // step"), and derivative() only reads them, which costs a quarter as much. Any
  // derivative() call after a prepare_step uses that field until clear_step().
  void derivative(const AircraftControls& c, const Environment& env, const StateVector& x,
                  StateVector& xdot, Workspace& ws, AircraftLoads* loads = nullptr) const;
  void prepare_step(const AircraftControls& c, const Environment& env, const StateVector& x, Workspace& ws) const;
  static void clear_step(Workspace& ws) {
    ws.step_field_valid = false;
    ws.lattice_field_held = false;
  }
  // At each RK4 step's start (AircraftSystem::pre_step, whatever the interference's
  // field_update): a frozen field's wind at the lattice's control points at x, held over
  // the step, so the lattice's external part is solved once a step, not at every stage (the
  // blade elements still read the field at each stage: they move by a blade's chord or
  // more within a step). Without it (analysis) every derivative reads its own.
  void prepare_turbulence_step(const Environment& env, const StateVector& x, Workspace& ws) const;
  // Every rotor's wake at this state, whichever interference classes are on: fills
  // ws.joints and ws.slipstreams (each wake keeps its SlipstreamInput). For tools.
  void wakes(const AircraftControls& c, const Environment& env, const StateVector& x, Workspace& ws) const;
  // Whether rotor `source`'s wake (as the last derivative/prepare_step left it in ws)
  // can reach any point of rotor `target`'s disc: the cheap test before per-element work.
  bool wake_reaches(std::size_t source, std::size_t target, const Workspace& ws) const;

 private:
  void compute_wakes(const AircraftControls& c, const StateVector& x, const RigidBodyState& s, const Vec3& wind_body,
                     double density, Workspace& ws) const;
  void lattice_wake_velocities(Workspace& ws) const;
  // The lattice's ground image (ground_effect.h) into ws.lattice_ground and ws.wing_image_weight.
  void ground_image(const Environment& env, const StateVector& x, Workspace& ws) const;

  AircraftParams params_;
  RigidBody body_;
  std::vector<Rotor> rotors_;
  std::vector<TiltJoint> joints_;
  std::unique_ptr<VortexLattice> lattice_;
  std::vector<Fuselage> fuselages_;
  LandingGear gear_;
  SlipstreamModel slipstream_model_;
  std::vector<bool> panel_is_tail_;
  std::vector<double> solidity_;
  double largest_span_m_ = 0.0;  // for the wing image's h/b
  StateLayout layout_;
  StateSlice body_slice_;
  std::vector<StateSlice> rotor_slices_, joint_slices_;
  std::optional<Powertrain> powertrain_;
  StateSlice powertrain_slice_;
};

// Aircraft + controls + environment as an OdeSystem for Rk4.
struct AircraftSystem {
  const Aircraft& aircraft;
  const AircraftControls& controls;
  Environment environment;
  Aircraft::Workspace& workspace;
  void derivative(double, const StateVector& x, StateVector& xdot) const {
    aircraft.derivative(controls, environment, x, xdot, workspace);
  }
  // The first step of a frame (the simulation sets it; a frame-held wake field is
  // refreshed only then, InterferenceParams::field_update).
  bool frame_start = true;
  void pre_step(const StateVector& x) const {
    const bool held = aircraft.params().interference.field_update == InterferenceParams::FieldUpdate::kFrame;
    if (frame_start || !held || !workspace.step_field_valid) aircraft.prepare_step(controls, environment, x, workspace);
    aircraft.prepare_turbulence_step(environment, x, workspace);
  }
  void post_step(StateVector& x) const { RigidBody::normalize(aircraft.body_slice().data(x)); }
};

}  // namespace evtol
