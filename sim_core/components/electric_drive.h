#pragma once
// An electric rotor drive: a permanent-magnet motor (DC-equivalent model of a brushless
// machine with sinusoidal or trapezoidal back-EMF: Hanselman, Brushless Permanent Magnet
// Motor Design, 2nd ed., 2006, ch. 7; Krishnan, Permanent Magnet Synchronous and Brushless
// DC Motor Drives, 2010), its inverter (the drive) and an optional gearbox, turning one rotor.
//   motor:   torque  T_m = k_t (i - i_0(w_m)),   back-EMF  e = k_t w_m   (SI: k_e = k_t)
//            terminal voltage v = e + R i;  i_0 models iron and friction losses as a
//            no-load current that grows with speed: i_0 = i_0,ref (w_m / w_ref)
//            (k_t, R, i_0,ref at w_ref from the motor's datasheet)
//            The quantities are the DC equivalent of the three-phase machine: e the peak
//            line-to-line back-EMF, i = sqrt(3/2) I_rms (so that v i = 3 V_ph I_ph), R the
//            line-to-line resistance 2 R_ph (config/motors/*.yaml convert a datasheet).
//            i_0 is signed with w_m: its torque k_t i_0 always opposes the rotation.
//   gearbox: w_m = n w_rotor,  T_rotor = n eta_g T_m while the motor drives the rotor
//            (T_m w_m >= 0); T_rotor = n T_m / eta_g while the rotor drives the motor
//            (braking, windmilling, a failed motor's drag): the loss always leaves the
//            power that flows, P_gear = T_m w_m - T_rotor w_rotor >= 0.
//   drive:   input power P_bus = v i / eta_d while it motors (v i >= 0), v i eta_d while
//            it regenerates; the phase voltage is limited to m_max V_bus (the modulation
//            limit) and the current to the lower of the motor's and the drive's limits (a
//            fault may reduce the drive's), >= 0 unless the drive is regenerative. With a
//            bus the back-EMF alone exceeds (overspeed) the drive holds the current at the
//            voltage bound, or at 0 if it is not regenerative.
//   shaft:   (J_rotor + n^2 J_motor) dw/dt = T_rotor - Q_aero   (rotor side)
// Powers (DriveOutput), closing exactly: P_bus = T_rotor w_rotor + R i^2 + k_t i_0 w_m
//   + P_gear + P_drive, where T_rotor w_rotor = Q_aero w + J w dw/dt (shaft power includes
//   the rotating parts' kinetic energy rate).
// The winding's electrical time constant (L / R, about a millisecond) is far below the
// 5 ms step: the current follows its command at once (quasi-static). Its steady reactance
// voltage (w_e L i, in quadrature with e) is neglected too: with the EMRAX 268 HV at hover
// (172 Nm at 2865 rpm; Lq 273 uH, 10 pole pairs) it would add 5 % to the voltage magnitude,
// which the drive's field weakening covers.
// Two ways to command it (per aircraft):
//   speed:    the command is the rotor speed; the drive's PI speed loop sets the current,
//             with the loop's bandwidth from the config (kp = J w_bw / (n eta_g k_t),
//             ki = kp w_bw / 4), anti-windup by conditional integration when saturated.
//             i = kp e + ki x[1] + i_ff: with torque_feedforward, i_ff = T_m(load) / k_t + i_0
//             is the current that holds the input load torque through the gearbox at this
//             speed (a real governor estimates it, e.g. from the collective pitch; here it
//             is exact: the speed then holds unless a limit cuts the current); without it
//             i_ff = 0 and the integral carries the load (the speed droops when the load
//             changes, as a plain PI governor's does). With the feed-forward the integral
//             starts at 0 in trim and only the speed error
//             e = command - w drives the loop: unsaturated, dw/dt = w_bw e + (w_bw^2 / 4) x,
//             dx/dt = e, a double pole at w_bw / 2 and a zero at w_bw / 4: the response to
//             a step starts at the rate w_bw x step (as a first-order lag of time constant
//             1 / w_bw would), w / step = 1 - exp(-w_bw t / 2) (1 - w_bw t / 2): 63 % at
//             0.865 / w_bw, 13.5 % overshoot at 4 / w_bw, no steady error.
//             The paper's constant-speed, variable-pitch rotors (a governor).
//   throttle: the command 0..1 is the duty: phase voltage = command m_max V_bus, the
//             current (v - e) / R within the limits (no regeneration unless configured).
//             Fixed-pitch rotors, as PX4 drives them.
// States (state_size() values in the global state vector): rotor speed [rad/s], then the
// speed loop's integral of the speed error [rad] (kept, zero rate, in throttle mode, while
// the motor has failed or the bus is dead).
// Failed motor (DriveInput::motor_failed): no current and no electromagnetic torque; the
// magnets still turn in the stator iron and the bearings still run, so the iron/friction
// drag k_t i_0 remains (T_m = -k_t i_0, through the gearbox as the rotor drives it).
// Pure, allocation-free: no DDS, no clocks.

#include <span>
#include <string>

namespace evtol {

enum class DriveCommandKind { kSpeed, kThrottle };

struct MotorParams {
  std::string name, source;           // the datasheet the numbers come from
  double kt_nm_per_a = 0.0;           // torque constant = back-EMF constant [V s/rad]
  double resistance_ohm = 0.0;        // terminal (line-to-line DC equivalent) resistance
  double no_load_current_a = 0.0;     // i_0 at no_load_speed_radps
  double no_load_speed_radps = 0.0;
  double max_current_a = 0.0;         // peak
  double inertia_kgm2 = 0.0;          // motor rotor
};

struct ElectricDriveParams {
  MotorParams motor;
  double gear_ratio = 1.0;            // motor speed / rotor speed
  double gear_efficiency = 1.0;
  double drive_efficiency = 1.0;      // inverter: bus power = phase power / efficiency
  double max_modulation = 1.0;        // peak phase (line-to-line) voltage / bus voltage
  double drive_max_current_a = 0.0;   // the inverter's limit
  double speed_bandwidth_radps = 0.0; // speed loop (speed mode)
  double rotor_inertia_kgm2 = 0.0;    // the rotor's own inertia about its shaft
  bool regenerative = false;          // may the current go negative (braking into the bus)
  bool torque_feedforward = true;     // speed mode: feed the load torque forward (see above)
  DriveCommandKind command = DriveCommandKind::kSpeed;
  static constexpr int kStateSize = 2;
};

struct DriveInput {
  double command = 0.0;          // rotor speed [rad/s] (speed mode) or duty 0..1 (throttle)
  double load_torque_nm = 0.0;   // the rotor's aerodynamic torque about its shaft (resisting: +)
  double bus_voltage_v = 0.0;
  double current_scale = 1.0;    // 0..1: the battery cannot give all the power (scales the
                                 // current while the drive draws from the bus)
  double max_current_scale = 1.0;  // 0..1: a fault's reduced current limit (of the drive's)
  bool motor_failed = false;     // no current, no electromagnetic torque (the drag remains)
};

struct DriveOutput {
  double rotor_speed_radps = 0.0;
  double motor_speed_radps = 0.0;
  double current_a = 0.0;
  double motor_torque_nm = 0.0;    // at the motor shaft
  double rotor_torque_nm = 0.0;    // at the rotor shaft, after the gearbox
  double phase_voltage_v = 0.0;    // e + R i (the back-EMF when no current flows)
  double shaft_power_w = 0.0;      // rotor side: rotor_torque x rotor speed (to load and inertia)
  double bus_power_w = 0.0;        // drawn from the bus
  double copper_loss_w = 0.0, iron_friction_loss_w = 0.0, gear_loss_w = 0.0, drive_loss_w = 0.0;
  // The current was cut by the modulation limit (throttle: duty 1), or by a current limit
  // or the battery's current_scale.
  bool voltage_limited = false, current_limited = false;
};

class ElectricDrive {
 public:
  explicit ElectricDrive(ElectricDriveParams p);  // throws std::invalid_argument naming the bad value
  const ElectricDriveParams& params() const { return p_; }
  static constexpr int state_size() { return ElectricDriveParams::kStateSize; }
  double shaft_inertia_kgm2() const;  // rotor side: J_rotor + n^2 J_motor
  void initial_state(double rotor_speed_radps, std::span<double> x) const;  // integral 0
  // The drive at state x: current, torques, powers; and, when xdot is not empty, the state
  // derivative (the rotor's acceleration from rotor torque minus load torque).
  void evaluate(const DriveInput& in, std::span<const double> x, DriveOutput& out, std::span<double> xdot) const;
  // Throttle mode: the bus power evaluate() gives at this rotor speed, with the battery's
  // current_scale taken as 1 (what the powertrain's bus solve needs, without the rest).
  double throttle_bus_power_w(const DriveInput& in, double rotor_speed_radps) const;

 private:
  // The gearbox both ways (see the header comment): rotor torque from motor torque, and the
  // motor torque that gives a rotor torque.
  double rotor_torque_nm(double motor_torque_nm, double motor_speed_radps) const;
  double motor_torque_for_nm(double rotor_torque, double rotor_speed_radps) const;

  ElectricDriveParams p_;
  double kp_ = 0.0, ki_ = 0.0;       // [A s/rad], [A/rad]
  double i0_per_radps_ = 0.0;        // i_0,ref / w_ref
};

}  // namespace evtol
