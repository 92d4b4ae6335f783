#pragma once
// Rotor / propeller: every blade individually, rigid blades, N blade elements each
// (paper 3.1), quasi-steady 2-D section aerodynamics from airfoil tables at each
// element's Mach and Reynolds numbers, and a dynamic inflow: radially resolved
// (annular_inflow.h, one momentum balance per element annulus plus Pitt-Peters'
// harmonics) or the Pitt-Peters 3-state model (pitt_peters_inflow.h), chosen per rotor.
// Rotors and propellers use the same model (paper 3.1: "modelled using an identical
// approach").
//
// Reads (RotorInput): rotor speed and collective pitch (both change in flight), the
//   hub's velocity relative to the air mass and its angular velocity (hub frame),
//   air density and speed of sound, and an external velocity per blade element
//   (the interference hook: slipstreams of upstream rotors, hub frame).
// Writes (RotorOutput): force and moment on the hub (hub frame, about the hub
//   centre), thrust, torque, power and their coefficients, the inflow loads.
// Internal states (state_size() values in the global state vector):
//   azimuth_rad (blade 0, advancing in the rotation direction), l0, lx, ly, then per
//   blade, for each enabled hinge in the order flap, lag, pitch: angle and rate, then
//   (annular inflow only) lambda_j of each element's annulus, then each annulus's swirl
//   sigma_j; l0 is then the lambda_j's area-weighted mean.
//
// Hinges (optional, paper Fig. 1; off for the paper's rigid hub): flap, lag and
// pitch hinges stacked at one offset e from the shaft, each with a spring and a
// damper. Rigid blade beyond the hinge; the element kinematics are exact in the
// hinge angles (lag, then flap, then pitch), the hinge equations are those of a
// rigid articulated blade in a hub frame rotating at constant Omega (Leishman,
// Principles of Helicopter Aerodynamics, 2nd ed., 4.4 and 4.13; Johnson,
// Rotorcraft Aeromechanics, ch. 16):
//   I_b beta''  = M_beta - (I_b + e S_b) Omega^2 sin(beta) cos(beta) - K_beta beta - C_beta beta'
//   I_b zeta''  = M_zeta - e S_b Omega^2 sin(zeta) cos(zeta) - 2 Omega I_b beta beta'
//                 - K_zeta zeta - C_zeta zeta'      (zeta positive lagging)
//   I_f theta'' = M_theta - I_f Omega^2 sin(Theta) cos(Theta) - K_theta theta - C_theta theta'
//                 (Theta = collective + built-in pitch at 0.75 R + theta: the whole
//                 pitch to the rotor plane, on which the propeller moment acts)
//   with S_b = int (r - e) m dr, I_b = int (r - e)^2 m dr from the blade's mass per
//   length, I_f its feathering inertia, M the aerodynamic moments about each hinge
//   axis. Limits (documented, not hidden): hub angular rates do not enter the
//   inertial terms (gyroscopic flap excitation by body rates is neglected; their
//   aerodynamic effect is included). The hub receives at each hinge the blade's
//   aerodynamic and centrifugal forces, and its aerodynamic moment about the hinge
//   except about the free hinge axes, where only the spring and damper moments pass
//   (the flap and lag axes are orthogonal; the pitch axis is taken as the flapped
//   blade's span axis). The blade's other inertial loads (flap and lag
//   accelerations, Coriolis) are neglected.
//
// Blade element (hub frame, see math/frames.h; z_hub downstream, thrust along -z):
//   position p = r e_r(psi_k),  e_r = cos psi x_hub - s sin psi y_hub, s = +1 for
//   counter-clockwise seen from the side the thrust points to (from above for a
//   lifting rotor, from ahead for a tractor propeller), -1 clockwise.
//   Air velocity relative to the element
//     U = -v_hub - omega_hub x p - Omega_vec x p + lambda_i(p) Omega R z_hub + u_ext
//   U_T = -U.e_t (tangential, toward the leading edge), U_P = U.z_hub (through the
//   disc), phi = atan2(U_P, U_T), alpha = theta - phi,
//   theta = collective + pitch(r) (blade pitch about the span axis, nose up).
//   Lift and drag per unit span from the tables at (alpha, Mach = |U_TP| / a):
//   dL = 1/2 rho (U_T^2 + U_P^2) c cl F,  dD = 1/2 rho (U_T^2 + U_P^2) c cd.
//   The radial component U_R is ignored (independence principle for yawed flow).
//   F: Prandtl tip-loss factor, F = 2/pi acos(exp(-b (1 - r/R) / (2 (r/R) |sin phi|)))
//   when tip_loss is prandtl, 1 when none.
//   Annular inflow: F enters each annulus's momentum balance only (blade-element
//   momentum theory, Leishman, Principles of Helicopter Aerodynamics, 2nd ed., 3.3.8,
//   eq. 3.127): the raised inflow near the tip unloads the blade there, dL has no F.
//   Pitt-Peters inflow (radially uniform): the tip loss acts twice, as a thrust
//   deficiency near the tip (F on lift) and in the momentum balance, where the
//   inflow equations see the loads over the F-weighted disc area
//   B^2 = int_0^1 2 F x dx (hover lambda_0 = sqrt(CT / (2 B^2)), induced power
//   factor kappa = 1/B). With tip_loss none, B = 1 and the steady inflow is plain
//   momentum theory. Both models take the harmonic loads over B^2.
//
//   Ground effect: lambda_i in U is (1 - k) lambda_i with RotorInput's
//   ground_inflow_factor k (ground_effect.h); the inflow states are the wake's own.
//
//   Reynolds number of an element Re = rho W c / mu_air (RotorInput's viscosity).
//
// Config keys (YAML, see config/rotor_config.h and config/rotors/*.yaml): radius_m,
// hub_radius_m, blades, direction, elements, tip_loss, inflow, chord, pitch,
// airfoils, hub.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sim_core/aero/airfoil_table.h"
#include "sim_core/aero/packed_section_tables.h"
#include "sim_core/components/blade_row.h"
#include "sim_core/components/pitt_peters_inflow.h"
#include "sim_core/math/frames.h"

namespace evtol {

enum class RotationDirection { kCounterClockwise = 1, kClockwise = -1 };
enum class TipLossModel { kNone, kPrandtl };
enum class InflowModel { kAnnular, kPittPeters };
// The rigid hub's blade loop: the scalar reference or the AVX2 row (blade_row.h), equal to
// rounding. A rotor runs AVX2 where the CPU has it.
enum class BladeLoop { kScalar, kAvx2 };

inline constexpr double kSeaLevelViscosity_pas = 1.7894e-5;

struct BladeElement {
  double r_m = 0.0;       // radius of the element's midpoint
  double dr_m = 0.0;      // radial width
  double chord_m = 0.0;
  double pitch_rad = 0.0;  // built-in pitch (twist) at zero collective
  int airfoil_a = 0;       // index into RotorParams::airfoils
  int airfoil_b = 0;
  double airfoil_weight_b = 0.0;  // linear blend between the two sections
};

struct HingeParams {
  bool enabled = false;
  double spring_nm_per_rad = 0.0;
  double damping_nms_per_rad = 0.0;
};

struct BladeHinges {
  double offset_m = 0.0;          // e, shaft axis to the hinges
  double mass_kg = 0.0;           // M_b outboard of the hinge
  double first_moment_kgm = 0.0;  // S_b about the hinge
  double inertia_kgm2 = 0.0;      // I_b about the hinge
  double feathering_inertia_kgm2 = 0.0;
  HingeParams flap, lag, pitch;
  int states_per_blade() const { return 2 * (flap.enabled + lag.enabled + pitch.enabled); }
};

struct RotorParams {
  std::string name;
  double radius_m = 0.0;
  double hub_radius_m = 0.0;  // where the lifting blade starts
  int blades = 0;
  RotationDirection direction = RotationDirection::kCounterClockwise;
  TipLossModel tip_loss = TipLossModel::kPrandtl;
  InflowModel inflow = InflowModel::kAnnular;
  std::vector<BladeElement> elements;  // the same for every blade
  std::vector<std::shared_ptr<const AirfoilTable>> airfoils;
  Vec3 hub_pos_body_m = Vec3::Zero();
  Quat q_body_hub = Quat::Identity();
  BladeHinges hinges;  // all disabled: rigid hub

  double disc_area_m2() const { return 3.14159265358979323846 * radius_m * radius_m; }
  // Thrust-weighted solidity sigma = b c_e / (pi R) with the equivalent chord
  // c_e = int c r^2 dr / int r^2 dr over the lifting span.
  double solidity() const;
};

struct RotorInput {
  double omega_radps = 0.0;     // rotor speed, >= 0; direction from params
  double collective_rad = 0.0;  // added to every element's built-in pitch
  Vec3 vel_hub_mps = Vec3::Zero();        // hub velocity relative to the air mass, hub frame
  Vec3 omega_hub_radps = Vec3::Zero();    // angular velocity of the hub frame, hub axes
  double density_kgpm3 = 0.0;
  double speed_of_sound_mps = 0.0;
  // Dynamic viscosity of the air, for the elements' Reynolds numbers. Default: ISA sea
  // level (Sutherland's law at 288.15 K); the aircraft passes its atmosphere's.
  double viscosity_pas = kSeaLevelViscosity_pas;
  // Interference hook: air velocity added at each element, hub frame, indexed
  // [blade * elements + element]. Empty means none; any other size than
  // blades x elements is a programming error (std::invalid_argument).
  std::span<const Vec3> vel_external_hub_mps;
  // Ground effect (ground_effect.h): the fraction k of the rotor's own induced velocity
  // that the ground's image cancels at the disc; the elements see (1 - k) lambda_i, the
  // momentum balance keeps lambda_i. 0: out of ground effect. 0 <= k < 1.
  double ground_inflow_factor = 0.0;
};

struct RotorState {
  double azimuth_rad = 0.0;
  InflowState inflow;
};

struct RotorOutput {
  Vec3 force_hub_n = Vec3::Zero();
  Vec3 moment_hub_nm = Vec3::Zero();  // about the hub centre
  double thrust_n = 0.0;              // along -z_hub
  double torque_nm = 0.0;             // aerodynamic torque the shaft must supply
  double power_w = 0.0;
  InflowLoads loads;                  // what the inflow sees: CT/B^2, C1/B^2
  double tip_loss_area_fraction = 1.0;  // B^2
  InflowFlow flow;
  double ct = 0.0, cq = 0.0, cp = 0.0;  // rotor convention, Omega R based
  double mu = 0.0, lambda = 0.0;        // advance ratio, mean total inflow ratio
};

class Rotor {
 public:
  // The tip speed below which the inflow is normalised by this speed and evolves on its
  // time scale (R / this): a rotor stopped or starting (a throttle-driven rotor at rest,
  // rotor_stand.h's spin-up) keeps a bounded inflow; its loads there are of the order
  // rho A (1 m/s)^2 CT, a fraction of a newton. Every flying rotor turns far faster.
  static constexpr double kMinTipSpeed_mps = 1.0;
  static constexpr int kRigidHubStateSize = 4;
  // Elements per blade at most (the annular inflow's per-evaluation sums live on the
  // stack: evaluate() allocates nothing).
  static constexpr int kMaxElements = 128;

  explicit Rotor(RotorParams params);

  const RotorParams& params() const { return params_; }
  int element_count() const { return static_cast<int>(params_.elements.size()); }

  int state_size() const { return annulus_offset() + 2 * annulus_count(); }
  // Where the annulus inflow states start in this rotor's state slice, and how many
  // annuli (0 for the Pitt-Peters inflow); their swirl states follow them.
  int annulus_offset() const { return kRigidHubStateSize + params_.blades * params_.hinges.states_per_blade(); }
  int annulus_count() const { return params_.inflow == InflowModel::kAnnular ? element_count() : 0; }
  int swirl_offset() const { return annulus_offset() + annulus_count(); }
  // Area weights of the annuli in the mean l0 (sum 1).
  std::span<const double> annulus_weights() const { return annulus_weight_; }

  // The azimuth and the states l0, lx, ly (the first four); hinge states follow them.
  static RotorState read(const double* x);
  static void write(const RotorState& s, double* x);
  // Sets the inflow states of `x` to a uniform l0 (every annulus), no swirl, and lx, ly.
  void write_uniform_inflow(const InflowState& s, double* x) const;
  // Copies every inflow state (l0, lx, ly, the annuli and their swirl) from one state
  // slice to another.
  void copy_inflow(const double* from, double* to) const;

  // Loads for the given state and input; writes d/dt of the state into xdot when it
  // is not null. Const and allocation-free: RK4 calls it four times per step.
  void evaluate(const RotorInput& in, const double* x, RotorOutput& out, double* xdot) const;

  BladeLoop blade_loop() const { return blade_loop_; }
  // Throws std::invalid_argument for kAvx2 on a CPU without AVX2 and FMA or for hinged
  // blades (they run the scalar loop).
  void use_blade_loop(BladeLoop loop);
  bool blade_row_avx2_available() const;

  // Blade-element position in the hub frame (for the interference model).
  Vec3 element_position_hub(int blade, int element, double azimuth_rad) const;

  // Induced velocity of the inflow states l0, lx, ly at a hub-frame disc point, +z_hub
  // (with the annular inflow, l0 is the disc's mean).
  double induced_velocity_mps(const RotorState& s, double omega_radps, double x_hub_m,
                              double y_hub_m) const;

 private:
  // Loads of a rigid hub (no hinge states): the element kinematics are linear in
  // the radius along each blade, so the loop is scalar (see rotor.cpp).
  // With the annular inflow, `annulus_up` holds each element's inflow above l0
  // ((lambda_j - l0) Omega R) and the element thrust and tip factor of every blade are
  // summed into annulus_thrust and annulus_tip.
  // and `ut_extra` the swirl (sigma_j Omega R); element thrust, torque about the shaft
  // and tip factor of every blade are summed per annulus.
  struct AnnulusSums {
    const double* up_extra = nullptr;  // null: Pitt-Peters inflow
    const double* ut_extra = nullptr;
    double* thrust = nullptr;
    double* torque = nullptr;
    double* tip = nullptr;
  };
  void rigid_blade_loads(const RotorInput& in, const RotorState& st, double cpsi0, double spsi0,
                         const AnnulusSums& ann, Vec3& force, Vec3& moment, double& thrust,
                         double& c1x, double& c1y, double& area_fraction) const;
  // Prandtl's tip-loss factor of element j at |U_P| and W = |U_TP| (1 when
  // tip_loss is none).
  double tip_factor(std::size_t j, double abs_up, double w) const;

  RotorParams params_;
  std::vector<double> cos_blade_, sin_blade_;  // blade azimuth offsets 2 pi k / b
  // Per element: its section table (the blend of two sections precomputed as one,
  // AirfoilTable::blended) and the constant part of the tip-loss exponent,
  // b (1 - r/R) / (2 r/R).
  std::vector<std::shared_ptr<const AirfoilTable>> element_tables_;
  std::vector<double> tip_exponent_;
  std::vector<double> annulus_weight_;  // a_j / sum a_j, a_j = 2 x_j dx_j
  std::vector<double> annulus_area_;    // a_j
  std::vector<double> annulus_x_;       // r_j / R
  double pitch_ref_rad_ = 0.0;                 // built-in pitch at 0.75 R
  // The vectorised row's element blocks, the rotor's sections on one grid and that grid's
  // levels as the row reads them (blade_row.h).
  BladeRowElements row_;
  PackedSectionTables packed_tables_;
  BladeRowGrid row_grid_;
  BladeLoop blade_loop_ = BladeLoop::kScalar;
};

}  // namespace evtol
