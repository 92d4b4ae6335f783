#include "flight_control_stub/flight_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "sim_core/math/interpolation.h"
#include "sim_core/math/units.h"

namespace evtol::fcs {
namespace {

// How much the tail's damping is trusted at an airspeed: none below 20 m/s, all from 40.
double fw_surface_weight(double airspeed_mps) { return std::clamp((airspeed_mps - 20.0) / 20.0, 0.0, 1.0); }

double toward(double value, double target, double max_step) {
  return value + std::clamp(target - value, -max_step, max_step);
}

// PI with a clamped integral (no wind-up past the output limit); `weight` scales the
// integration (a phase with no weight does not integrate), `hold` stops it.
double pi(const PiGains& g, double error, double& integral, double dt, double weight, bool hold) {
  if (!hold && g.ki > 0.0) {
    integral += error * dt * weight;
    const double lim = g.output_limit / g.ki;
    integral = std::clamp(integral, -lim, lim);
  }
  return std::clamp(g.kp * error + g.ki * integral, -g.output_limit, g.output_limit);
}

}  // namespace

const char* to_string(Mode m) {
  switch (m) {
    case Mode::kOnGround: return "on_ground";
    case Mode::kTakeoff: return "takeoff";
    case Mode::kClimb: return "climb";
    case Mode::kHover: return "hover";
    case Mode::kTransition: return "transition";
    case Mode::kFixedWing: return "fixed_wing";
    case Mode::kDeceleration: return "deceleration";
    case Mode::kBackTransition: return "back_transition";
    case Mode::kDescent: return "descent";
    case Mode::kLanding: return "landing";
  }
  return "?";
}

FlightController::FlightController(ControllerConfig config, Mission mission)
    : c_(std::move(config)),
      mission_(std::move(mission)),
      est_(c_.estimator, mission_.start_height_m, mission_.home_altitude_msl_m) {
  validate_mission(mission_, c_);
  out_.controls.rotor_speed_radps.assign(static_cast<std::size_t>(c_.rotor_count()), 0.0);
  out_.controls.rotor_collective_rad.assign(static_cast<std::size_t>(c_.rotor_count()), c_.landing.idle_collective_rad);
  out_.controls.tilt_cmd_rad.assign(static_cast<std::size_t>(c_.rotor_count()), 0.0);
  out_.controls.deflection_rad.assign(static_cast<std::size_t>(c_.surface_count()), 0.0);
  airborne_ = !mission_.starts_on_ground;
  out_.mode = airborne_ ? Mode::kFixedWing : Mode::kOnGround;
}

double FlightController::ff(const std::vector<double>& table, double speed) const {
  return interp_linear(c_.feedforward.speed_mps, table, std::clamp(speed, 0.0, c_.envelope.max_speed_mps));
}

void FlightController::abort(const std::string& reason) {
  if (aborted_ || landed_) return;
  aborted_ = true;
  tel_.abort_reason = reason;
  const Estimate& e = est_.estimate();
  Leg hover;
  hover.kind = LegKind::kFly;
  hover.speed_mps = 0.0;
  hover.height_m = std::max(e.height_m, c_.envelope.min_height_m);
  hover.heading_rad = wrap_pi(e.euler.yaw_rad);
  if (hover.heading_rad < 0.0) hover.heading_rad += 2.0 * kPi;
  hover.hold_s = std::numeric_limits<double>::infinity();
  mission_.legs.resize(leg_);
  mission_.legs.push_back(hover);
  leg_time_s_ = hold_time_s_ = 0.0;
  reached_ = false;
  leg_entered_ = false;
}

namespace {

// Distance of `v` from the interval between a and b.
double outside(double v, double a, double b) { return std::max({0.0, std::min(a, b) - v, v - std::max(a, b)}); }

// Distance of heading `psi` from the turn the ramp makes from `from` to `to` (the shorter way).
double outside_turn(double psi, double from, double to) {
  const double turn = wrap_pi(to - from), off = wrap_pi(psi - from);
  if (turn >= 0.0 ? (off >= 0.0 && off <= turn) : (off <= 0.0 && off >= turn)) return 0.0;
  return std::min(std::abs(wrap_pi(psi - from)), std::abs(wrap_pi(psi - to)));
}

// The order in which a leg passes through its modes (the mode manager never steps back
// within a leg; equal ranks do not replace each other): a take-off climbs; a fly leg starts
// in the mode of its intent (transition, deceleration, climb or descent), may pass the
// back-transition, and ends in the mode it holds (fixed-wing flight or hover); a landing
// decelerates (or holds the hover until its drift allows a landing), descends, lands and is
// on the ground.
int mode_rank(LegKind kind, Mode m) {
  switch (kind) {
    case LegKind::kTakeoff: return m == Mode::kTakeoff ? 0 : 1;
    case LegKind::kFly:
      if (m == Mode::kBackTransition) return 1;
      return m == Mode::kFixedWing || m == Mode::kHover ? 2 : 0;
    case LegKind::kLand:
      switch (m) {
        case Mode::kDeceleration:
        case Mode::kHover: return 0;
        case Mode::kDescent: return 1;
        case Mode::kLanding: return 2;
        case Mode::kOnGround: return 3;
        default: return 0;
      }
  }
  return 0;
}

std::string fixed(double v, int digits) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(digits);
  o << v;
  return o.str();
}

}  // namespace

void FlightController::first_sample(const Estimate& e) {
  const std::string name = "mission " + mission_.name;
  if (!e.joined_in_air) {
    if (!mission_.home_altitude_msl_m) {
      tel_.join_message = name + " states no home_altitude_msl_m: heights are above this first sample, which is "
                                 "taken to be on the ground (a controller started in the air cannot tell a hover from "
                                 "the ground without it)";
    }
    return;
  }
  airborne_ = true;
  double psi = wrap_pi(e.euler.yaw_rad);
  if (psi < 0.0) psi += 2.0 * kPi;
  const double w0 = c_.max_tilt_rad > 0.0 ? c_.scheduled_tilt_rad(e.airspeed_mps) / c_.max_tilt_rad : 0.0;
  const double v_fwd = e.vel_ned_mps.x() * std::cos(psi) + e.vel_ned_mps.y() * std::sin(psi);
  const double speed = (1.0 - w0) * v_fwd + w0 * e.airspeed_mps;
  const std::string state = "joined in the air at " + fixed(e.height_m, 1) + " m above home (+-" +
                            fixed(e.height_reference_sigma_m, 1) + " m), " + fixed(speed, 1) + " m/s, heading " +
                            fixed(std::fmod(std::round(rad_to_deg(psi)), 360.0), 0) + " deg";
  // The leg that fits: the one whose ramp, from the previous leg's targets to its own, passes
  // closest to the state (in units of twice the profile's tolerances); the later one of equals,
  // as the mission moves forward. Never a take-off.
  const Profile& p = c_.profile;
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_leg = mission_.legs.size();
  double prev_speed = 0.0, prev_height = 0.0, prev_heading = psi;
  for (std::size_t i = 0; i < mission_.legs.size(); ++i) {
    const Leg& l = mission_.legs[i];
    const double to_speed = l.kind == LegKind::kLand ? 0.0 : l.speed_mps;
    const double to_height = l.kind == LegKind::kLand ? 0.0 : l.height_m;
    const double to_heading = l.kind == LegKind::kLand ? prev_heading : l.heading_rad;
    if (l.kind != LegKind::kTakeoff) {
      const double ds = outside(speed, prev_speed, to_speed) / (2.0 * p.speed_tolerance_mps);
      const double dh = outside(e.height_m, prev_height, to_height) / (2.0 * p.height_tolerance_m);
      const double dpsi = outside_turn(psi, i == 0 ? to_heading : prev_heading, to_heading) / (2.0 * p.heading_tolerance_rad);
      const double d = std::sqrt(ds * ds + dh * dh + dpsi * dpsi);
      if (d <= best + 1e-9) best = d, best_leg = i;
    }
    prev_speed = to_speed, prev_height = to_height, prev_heading = to_heading;
  }
  speed_ref_ = std::max(speed, 0.0);
  height_ref_ = e.height_m;
  heading_ref_ = wrap_pi(psi);
  tilt_cmd_ = c_.scheduled_tilt_rad(speed_ref_);
  if (best_leg < mission_.legs.size() && best <= 3.0) {
    leg_ = best_leg;
    const Leg& l = mission_.legs[leg_];
    tel_.join_message = state + ": resuming " + name + " at leg " + std::to_string(leg_) + " (" + to_string(l.kind) +
                        ", line " + std::to_string(l.line) + ")";
  } else {
    tel_.join_message = state + ": no leg of " + name + " fits the state";
    abort(state + ", no leg of the mission fits");
  }
}

const ControllerOutput& FlightController::step(const SensorFrame& s) {
  est_.update(s);
  const Estimate& e = est_.estimate();
  double dt = 0.0;
  if (last_time_s_ < 0.0) {
    speed_ref_ = mission_.starts_on_ground ? 0.0 : mission_.start_speed_mps;
    height_ref_ = e.height_m;
    heading_ref_ = mission_.starts_on_ground ? e.euler.yaw_rad : mission_.start_heading_rad;
    tilt_cmd_ = c_.scheduled_tilt_rad(speed_ref_);
    if (mission_.starts_on_ground) first_sample(e);
  } else {
    dt = std::clamp(e.time_s - last_time_s_, 0.0, 0.1);
  }
  last_time_s_ = e.time_s;
  advance_leg(e, dt);
  compute_controls(e, dt);
  return out_;
}

void FlightController::advance_leg(const Estimate& e, double dt) {
  const double w = c_.max_tilt_rad > 0.0 ? tilt_cmd_ / c_.max_tilt_rad : 0.0;
  const double psi = e.euler.yaw_rad;
  const double v_fwd = e.vel_ned_mps.x() * std::cos(psi) + e.vel_ned_mps.y() * std::sin(psi);
  const double speed = (1.0 - w) * v_fwd + w * e.airspeed_mps;
  tel_.speed_mps = speed;
  if (!landed_ && leg_ >= mission_.legs.size()) tel_.finished = true;  // the last leg held; keep holding it
  if (landed_ || leg_ >= mission_.legs.size()) return;

  // Envelope checks (airborne only).
  if (airborne_ && !aborted_) {
    if (std::abs(e.euler.roll_rad) > c_.envelope.abort_roll_rad) {
      abort("roll " + std::to_string(rad_to_deg(e.euler.roll_rad)) + " deg beyond the envelope");
    } else if (std::abs(e.euler.pitch_rad) > c_.envelope.abort_pitch_rad) {
      abort("pitch " + std::to_string(rad_to_deg(e.euler.pitch_rad)) + " deg beyond the envelope");
    } else if (leg_time_s_ > c_.envelope.max_leg_s) {
      std::ostringstream os;
      os << "leg " << leg_ << " (" << to_string(mission_.legs[leg_].kind) << ") not done in " << c_.envelope.max_leg_s
         << " s";
      abort(os.str());
    }
  }
  const Leg& leg = mission_.legs[leg_];
  if (!leg_entered_) {
    // The leg's intent: its targets against the ramped targets it starts from.
    leg_start_speed_ = speed_ref_;
    leg_start_height_ = height_ref_;
    leg_entered_ = true;
    leg_mode_set_ = false;
  }
  leg_time_s_ += dt;
  const Profile& p = c_.profile;
  const double climb_max = (1.0 - w) * p.max_climb_mps + w * p.fixed_wing_max_climb_mps;
  const double descent_max = (1.0 - w) * p.max_descent_mps + w * p.fixed_wing_max_descent_mps;
  bool done = false;
  Mode raw = out_.mode;
  heading_rate_ref_ = 0.0;  // the fly legs turn the target

  switch (leg.kind) {
    case LegKind::kTakeoff: {
      height_ref_ = toward(height_ref_, leg.height_m, c_.landing.takeoff_climb_mps * dt);
      speed_ref_ = 0.0;
      if (e.height_m > 1.0) airborne_ = true;
      raw = e.height_m < 0.5 * leg.height_m ? Mode::kTakeoff : Mode::kClimb;
      done = std::abs(e.height_m - leg.height_m) < p.height_tolerance_m && height_ref_ == leg.height_m;
      break;
    }
    case LegKind::kFly: {
      // The speed target waits while the aircraft lags it by more than 2 tolerances.
      const bool accelerating = leg.speed_mps >= speed_ref_;
      const double dv = accelerating ? p.acceleration_mps2 * dt : p.deceleration_mps2 * dt;
      const double lag = accelerating ? speed_ref_ - speed : speed - speed_ref_;
      if (lag < 2.0 * p.speed_tolerance_mps) speed_ref_ = toward(speed_ref_, leg.speed_mps, dv);
      const double dh = leg.height_m - height_ref_;
      height_ref_ += std::clamp(dh, -descent_max * dt, climb_max * dt);
      // In wing-borne flight the heading target turns no faster than a coordinated turn at
      // 80 % of the law's bank limit (tan(phi) = V psi' / g): a target that runs ahead of what
      // the bank can follow winds the heading error up and the turn overshoots.
      const double fw_turn = kGravity_mps2 * std::tan(0.8 * c_.fixed_wing.max_roll_rad) / std::max(e.airspeed_mps, 20.0);
      const double turn_max = (1.0 - w) * p.turn_rate_radps + w * std::min(p.turn_rate_radps, fw_turn);
      const double dpsi = std::clamp(wrap_pi(leg.heading_rad - heading_ref_), -turn_max * dt, turn_max * dt);
      heading_ref_ = wrap_pi(heading_ref_ + dpsi);
      heading_rate_ref_ = dt > 0.0 ? dpsi / dt : 0.0;
      const bool refs = speed_ref_ == leg.speed_mps && height_ref_ == leg.height_m &&
                        std::abs(wrap_pi(leg.heading_rad - heading_ref_)) < 1e-9;
      const bool close = std::abs(speed - leg.speed_mps) < p.speed_tolerance_mps &&
                         std::abs(e.height_m - leg.height_m) < p.height_tolerance_m &&
                         std::abs(wrap_pi(leg.heading_rad - psi)) < p.heading_tolerance_rad;
      if (refs && close) reached_ = true;
      if (reached_) hold_time_s_ += dt;
      done = reached_ && hold_time_s_ >= leg.hold_s;
      // The mode by the leg's intent and the tilt's phase, never by the estimate against the
      // ramped targets alone (that chattered while a target waited for the aircraft); a
      // target counts as reached with the leg's own test (ramp there, estimate within
      // tolerance), and mode_rank() keeps the mode from stepping back.
      const bool speed_done = speed_ref_ == leg.speed_mps && std::abs(speed - leg.speed_mps) < p.speed_tolerance_mps;
      const bool height_done =
          height_ref_ == leg.height_m && std::abs(e.height_m - leg.height_m) < p.height_tolerance_m;
      if (leg.speed_mps > leg_start_speed_) {
        raw = w >= 0.999 ? Mode::kFixedWing : speed_done ? Mode::kHover : Mode::kTransition;
      } else if (leg.speed_mps < leg_start_speed_) {
        raw = w >= 0.999   ? (speed_done ? Mode::kFixedWing : Mode::kDeceleration)
              : w > 0.001 ? Mode::kBackTransition
              : speed_done ? Mode::kHover
                           : Mode::kDeceleration;
      } else if (w >= 0.999) {
        raw = Mode::kFixedWing;
      } else if (w > 0.001) {
        raw = Mode::kTransition;  // a hold between the tilt's ends
      } else if (!height_done && leg.height_m != leg_start_height_) {
        raw = leg.height_m > leg_start_height_ ? Mode::kClimb : Mode::kDescent;
      } else {
        raw = Mode::kHover;
      }
      break;
    }
    case LegKind::kLand: {
      speed_ref_ = toward(speed_ref_, 0.0, p.deceleration_mps2 * dt);
      heading_ref_ = wrap_pi(heading_ref_);
      if (speed_ref_ == 0.0 && std::abs(speed) < c_.landing.max_hover_speed_for_landing_mps) {
        const double rate = e.height_m > c_.landing.final_height_m ? c_.landing.descent_mps : c_.landing.final_descent_mps;
        height_ref_ = std::max(height_ref_ - rate * dt, e.height_m - 2.0 * rate);
        raw = e.height_m > c_.landing.final_height_m ? Mode::kDescent : Mode::kLanding;
      } else {
        // Slowing to the hover, or holding it until the drift is under the landing limit.
        raw = speed_ref_ > 0.0 ? Mode::kDeceleration : Mode::kHover;
      }
      // Joined in the air, the height above home carries the GNSS reference's error: 3 sigma more.
      const double touchdown_m = c_.landing.touchdown_height_m + 3.0 * e.height_reference_sigma_m;
      if (e.height_m < touchdown_m && std::abs(e.climb_rate_mps) < 0.3) {
        touchdown_time_s_ += dt;
      } else {
        touchdown_time_s_ = 0.0;
      }
      if (touchdown_time_s_ >= c_.landing.touchdown_s) {
        landed_ = true;
        airborne_ = false;
        raw = Mode::kOnGround;
      }
      break;
    }
  }
  if (!leg_mode_set_ || mode_rank(leg.kind, raw) > mode_rank(leg.kind, out_.mode)) out_.mode = raw;
  leg_mode_set_ = true;
  if (done) {
    ++leg_;
    leg_time_s_ = hold_time_s_ = 0.0;
    reached_ = false;
    leg_entered_ = false;
  }
  tel_.leg = static_cast<int>(leg_);
}

void FlightController::compute_controls(const Estimate& e, double dt) {
  const std::size_t nr = static_cast<std::size_t>(c_.rotor_count());
  const std::size_t ns = static_cast<std::size_t>(c_.surface_count());
  AircraftControls& u = out_.controls;
  if (landed_) {
    // Spool down on the gear, then disarm.
    spool_time_s_ += dt;
    for (std::size_t i = 0; i < nr; ++i) {
      u.rotor_collective_rad[i] = toward(u.rotor_collective_rad[i], c_.landing.idle_collective_rad,
                                         std::abs(u.rotor_collective_rad[i] - c_.landing.idle_collective_rad) *
                                             dt / std::max(c_.landing.spool_down_s - spool_time_s_ + dt, dt));
      u.tilt_cmd_rad[i] = 0.0;
    }
    std::fill(u.deflection_rad.begin(), u.deflection_rad.end(), 0.0);
    if (spool_time_s_ >= c_.landing.spool_down_s) {
      out_.armed = false;
      std::fill(u.rotor_speed_radps.begin(), u.rotor_speed_radps.end(), 0.0);
      tel_.finished = true;
    }
    return;
  }
  out_.armed = true;
  const MultirotorLaw& mr = c_.multirotor;
  const FixedWingLaw& fw = c_.fixed_wing;
  const bool hold = !airborne_;  // integrators wait for lift-off

  // Tilt from the speed target (the schedule's conversion corridor), rate-limited; it
  // sets the blend. Scheduling on the measured airspeed would close a loop (faster ->
  // more tilt -> more thrust -> faster) that the speed holds would have to fight.
  const double tilt_target = c_.scheduled_tilt_rad(speed_ref_);
  tilt_cmd_ = toward(tilt_cmd_, airborne_ ? tilt_target : 0.0, c_.profile.tilt_rate_radps * dt);
  const double w = c_.max_tilt_rad > 0.0 ? tilt_cmd_ / c_.max_tilt_rad : 0.0;
  const double wm = 1.0 - w;

  const double psi = e.euler.yaw_rad, theta = e.euler.pitch_rad, phi = e.euler.roll_rad;
  // Ground velocity along and across the target heading: the multi-rotor law holds the
  // track, so a yaw error (weak torque authority) does not feed the bank.
  const double v_fwd = e.vel_ned_mps.x() * std::cos(heading_ref_) + e.vel_ned_mps.y() * std::sin(heading_ref_);
  const double v_lat = -e.vel_ned_mps.x() * std::sin(heading_ref_) + e.vel_ned_mps.y() * std::cos(heading_ref_);
  const double airspeed = e.airspeed_mps;
  // The trim feedforward is taken at the speed target, where the tilt is scheduled: at
  // the measured speed it would close the same loop as an airspeed-scheduled tilt.
  const double s_ff = std::max(speed_ref_, 0.0);
  const double heading_err = wrap_pi(heading_ref_ - psi);

  // Multi-rotor outer loops.
  const double ev_mr = speed_ref_ - v_fwd;
  if (!hold) {
    i_.mr_speed = std::clamp(i_.mr_speed + ev_mr * dt * wm, -mr.max_pitch_down_rad / std::max(mr.speed_integral_rad_per_m, 1e-9),
                             mr.max_pitch_up_rad / std::max(mr.speed_integral_rad_per_m, 1e-9));
  }
  const double pitch_mr = std::clamp(ff(c_.feedforward.pitch_rad, s_ff) - mr.speed_to_pitch_rad_per_mps * ev_mr -
                                         mr.speed_integral_rad_per_m * i_.mr_speed,
                                     -mr.max_pitch_down_rad, mr.max_pitch_up_rad);
  const double roll_mr = std::clamp(-mr.lateral_to_roll_rad_per_mps * v_lat, -mr.max_roll_rad, mr.max_roll_rad);
  const double climb_cmd_mr = std::clamp(mr.height_to_climb_per_s * (height_ref_ - e.height_m),
                                         -c_.profile.max_descent_mps, c_.profile.max_climb_mps);
  const double coll_mr = pi(mr.climb_to_collective, climb_cmd_mr - e.climb_rate_mps, i_.mr_climb, dt, wm, hold);
  const double yaw_rate_mr = std::clamp(mr.heading_to_rate_per_s * heading_err, -mr.max_yaw_rate_radps, mr.max_yaw_rate_radps);

  // Fixed-wing outer loops.
  const double coll_fw = pi(fw.speed_to_collective, speed_ref_ - airspeed, i_.fw_speed, dt, w, hold);
  const double climb_cmd_fw = std::clamp(fw.height_to_climb_per_s * (height_ref_ - e.height_m),
                                         -c_.profile.fixed_wing_max_descent_mps, c_.profile.fixed_wing_max_climb_mps);
  const double pitch_fw = std::clamp(ff(c_.feedforward.pitch_rad, s_ff) +
                                         pi(fw.climb_to_pitch, climb_cmd_fw - e.climb_rate_mps, i_.fw_climb, dt, w, hold),
                                     -fw.max_pitch_down_rad, fw.max_pitch_up_rad);
  // The bank of a coordinated turn at the target's turn rate, plus the heading error's.
  const double roll_fw = std::clamp(std::atan(std::max(airspeed, 20.0) * heading_rate_ref_ / kGravity_mps2) +
                                        fw.heading_to_roll * heading_err,
                                    -fw.max_roll_rad, fw.max_roll_rad);
  // Body yaw rate of a coordinated level turn at this bank: psi' = g tan(phi) / V, r = psi'
  // cos(theta) cos(phi) (Etkin & Reid, Dynamics of Flight, 4.9).
  const double yaw_rate_fw = kGravity_mps2 * std::sin(phi) * std::cos(theta) / std::max(airspeed, 20.0);

  // Blended attitude targets, rate targets.
  const double pitch_cmd = wm * pitch_mr + w * pitch_fw;
  const double roll_cmd = wm * roll_mr + w * roll_fw;
  const double yaw_rate_cmd = wm * yaw_rate_mr + w * yaw_rate_fw;
  const double k_att_pitch = wm * mr.attitude_to_rate_per_s + w * fw.attitude_to_rate_per_s;
  const double q_cmd = k_att_pitch * (pitch_cmd - theta);
  const double p_cmd = k_att_pitch * (roll_cmd - phi);
  const Vec3& om = e.omega_body_radps;

  // Rate loops: multi-rotor on differential collective, fixed-wing on the surfaces.
  const double pitch_axis_mr = pi(mr.pitch_rate, q_cmd - om.y(), i_.mr_pitch, dt, wm, hold);
  const double roll_axis_mr = pi(mr.roll_rate, p_cmd - om.x(), i_.mr_roll, dt, wm, hold);
  const double yaw_axis_mr = pi(mr.yaw_rate, yaw_rate_cmd - om.z(), i_.mr_yaw, dt, wm, hold);
  const double v_scale = fw.reference_speed_mps / std::max(airspeed, 0.5 * fw.reference_speed_mps);
  const double q_scale = v_scale * v_scale;
  // The tail's pitch-rate damping acts at every tilt (its integrator with the fixed-wing
  // weight): in the last part of the back-transition the rotors' differential
  // collective alone leaves the short period of a winged aircraft at 30 m/s underdamped.
  const double pitch_axis_fw = q_scale * pi(fw.pitch_rate, q_cmd - om.y(), i_.fw_pitch, dt, w, hold);
  const double pitch_weight_fw = std::max(w, fw_surface_weight(airspeed));
  const double roll_axis_fw = q_scale * pi(fw.roll_rate, p_cmd - om.x(), i_.fw_roll, dt, w, hold);
  // The sideslip's integral integrates with the fixed-wing weight, as the tail's other loops,
  // and only on a vane's sideslip: the inertial estimate (no vanes behind MAVLink or CAN)
  // lags with the GNSS velocity and carries the heading estimate's error, and integrating it
  // makes the turn overshoot (45 deg of bank in the paper profile); there the law stays
  // proportional, as it was.
  PiGains sideslip_gains = fw.sideslip_to_yaw;
  if (!e.sideslip_from_vane) sideslip_gains.ki = 0.0;
  const double yaw_axis_fw = q_scale * (fw.yaw_damper_rad_per_radps * (yaw_rate_cmd - om.z()) +
                                        pi(sideslip_gains, e.sideslip_rad, i_.fw_sideslip, dt, w, hold));

  // Trim feedforward at this speed and tilt (analysis/trim.h), plus the blended feedback.
  const double coll = ff(c_.feedforward.collective_rad, s_ff) + wm * coll_mr + w * coll_fw;
  const double p_trim = ff(c_.feedforward.pitch_control_rad, s_ff);
  for (std::size_t i = 0; i < nr; ++i) {
    const MixerAxes& m = c_.rotor_mix[i];
    const double diff = (c_.rotor_x_m[i] > 0.0 ? p_trim : -p_trim) * std::cos(tilt_cmd_) +
                        wm * (m.pitch * pitch_axis_mr + m.roll * roll_axis_mr + m.yaw * yaw_axis_mr);
    u.rotor_collective_rad[i] = std::clamp(coll + diff, c_.envelope.collective_min_rad, c_.envelope.collective_max_rad);
    u.rotor_speed_radps[i] = c_.rotor_speed_radps;
    u.tilt_cmd_rad[i] = tilt_cmd_ + wm * mr.yaw_differential_tilt * c_.rotor_yaw_tilt[i] * yaw_axis_mr;
  }
  for (std::size_t k = 0; k < ns; ++k) {
    const MixerAxes& m = c_.surface_mix[k];
    // The yaw damper acts at every tilt (the tail has some dynamic pressure from 20 m/s
    // on and the paper layout's weathercock stability is marginal).
    const double d = m.pitch * (p_trim + pitch_weight_fw * pitch_axis_fw) + w * m.roll * roll_axis_fw + m.yaw * yaw_axis_fw;
    u.deflection_rad[k] = std::clamp(d, -c_.envelope.surface_limit_rad, c_.envelope.surface_limit_rad);
  }

  tel_.target_speed_mps = speed_ref_;
  tel_.target_height_m = height_ref_;
  tel_.target_heading_rad = heading_ref_;
  tel_.pitch_cmd_rad = pitch_cmd;
  tel_.roll_cmd_rad = roll_cmd;
  tel_.tilt_cmd_rad = tilt_cmd_;
  tel_.blend = w;
}

}  // namespace evtol::fcs
