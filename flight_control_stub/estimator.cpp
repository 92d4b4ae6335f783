#include "flight_control_stub/estimator.h"

#include <algorithm>
#include <cmath>

#include "sim_core/math/units.h"

namespace evtol::fcs {
namespace {

// Heading of the horizontal part of a body-axes field, NED, given the attitude.
double horizontal_heading(const Quat& q_ned_body, const Vec3& field_body) {
  const Vec3 n = q_ned_body * field_body;
  return std::atan2(n.y(), n.x());
}

}  // namespace

Estimator::Estimator(const EstimatorParams& p, double initial_height_m, std::optional<double> home_altitude_msl_m)
    : p_(p), initial_height_m_(initial_height_m), home_altitude_msl_m_(home_altitude_msl_m) {}

double Estimator::gnss_height_above_home(const SensorFrame& s) const {
  return s.gnss.position.altitude_msl_m - *home_altitude_msl_m_ - p_.gnss_height_on_ground_m;
}

void Estimator::initialise(const SensorFrame& s) {
  // Level from the specific force (steady at the first sample: on the ground or in
  // trimmed flight), heading from the magnetometer.
  const Vec3 f = s.imu.specific_force_body_mps2;
  const double roll = std::atan2(-f.y(), -f.z());
  const double pitch = std::atan2(f.x(), std::hypot(f.y(), f.z()));
  Quat q = quat_from_euler({roll, pitch, 0.0});
  const double ref = std::atan2(p_.magnetic_field_ned_gauss.y(), p_.magnetic_field_ned_gauss.x());
  const double yaw = horizontal_heading(q, s.magnetic_field_body_gauss) - ref;
  q = quat_from_euler({roll, pitch, -yaw});
  e_.q_ned_body = q.normalized();
  baro_reference_m_ = s.baro.pressure_altitude_m;
  e_.height_m = initial_height_m_;
  e_.climb_rate_mps = 0.0;
  e_.vel_ned_mps = Vec3::Zero();
  if (s.gnss.fix_type >= 3) {
    e_.vel_ned_mps = s.gnss.vel_ned_mps;
    last_gnss_vel_ = s.gnss.vel_ned_mps;
    last_fix_ns_ = s.gnss.fix_time_ns;
    have_gnss_ = true;
    e_.climb_rate_mps = -s.gnss.vel_ned_mps.z();
  }
  vel_history_.fill(e_.vel_ned_mps);
  history_count_ = kHistory;
  if (home_altitude_msl_m_ && s.gnss.fix_type >= 3) {
    const double h = gnss_height_above_home(s);
    if (h > kJoinHeight_m || s.gnss.vel_ned_mps.head<2>().norm() > kJoinSpeed_mps) {
      e_.joined_in_air = true;
      e_.height_m = h;
      baro_reference_m_ = s.baro.pressure_altitude_m - h;
      reference_sum_m_ = baro_reference_m_;
      reference_fixes_ = 1;
      gnss_vertical_sigma_m_ = s.gnss.vertical_accuracy_m;
      e_.height_reference_sigma_m = gnss_vertical_sigma_m_;
    }
  }
  initialised_ = true;
}

void Estimator::update(const SensorFrame& s) {
  const bool first_update = !initialised_;
  if (first_update) {
    last_time_ns_ = s.time_ns;
    initialise(s);
  }
  const double dt = std::clamp(static_cast<double>(s.time_ns - last_time_ns_) * 1e-9, 0.0, 0.1);
  last_time_ns_ = s.time_ns;
  e_.time_s = static_cast<double>(s.time_ns) * 1e-9;

  // GNSS: acceleration from successive fixes, filtered.
  const bool new_fix = s.gnss.fix_type >= 3 && (!have_gnss_ || s.gnss.fix_time_ns != last_fix_ns_);
  double fix_interval_s = dt;
  if (new_fix) {
    if (have_gnss_) {
      const double dfix = static_cast<double>(s.gnss.fix_time_ns - last_fix_ns_) * 1e-9;
      if (dfix > 0.0) {
        fix_interval_s = std::min(dfix, 1.0);
        const Vec3 a = (s.gnss.vel_ned_mps - last_gnss_vel_) / dfix;
        const double k = std::min(1.0, dfix / std::max(p_.acceleration_filter_s, dfix));
        e_.accel_ned_mps2 += k * (a - e_.accel_ned_mps2);
      }
    }
    last_gnss_vel_ = s.gnss.vel_ned_mps;
    last_fix_ns_ = s.gnss.fix_time_ns;
    have_gnss_ = true;
  }

  // Attitude (Mahony): gravity direction measured vs predicted, heading.
  const Vec3 gyro = s.imu.angular_rate_body_radps;
  const Vec3 f = s.imu.specific_force_body_mps2;
  const Quat& q = e_.q_ned_body;
  const Vec3 g_meas = q.conjugate() * e_.accel_ned_mps2 - f;  // gravity in body axes, measured
  const Vec3 down_pred = q.conjugate() * Vec3(0.0, 0.0, 1.0);
  Vec3 err = Vec3::Zero();
  if (g_meas.norm() > 0.5 * kGravity_mps2 && g_meas.norm() < 1.5 * kGravity_mps2) {
    err = g_meas.normalized().cross(down_pred);
  }
  Vec3 err_heading = Vec3::Zero();
  if (s.magnetic_field_body_gauss.norm() > 0.0) {
    const double ref = std::atan2(p_.magnetic_field_ned_gauss.y(), p_.magnetic_field_ned_gauss.x());
    const double dpsi = wrap_pi(ref - horizontal_heading(q, s.magnetic_field_body_gauss));
    // A heading error is a rotation about NED down, expressed in body axes.
    err_heading = q.conjugate() * Vec3(0.0, 0.0, dpsi);
  }
  gyro_bias_ -= p_.gyro_bias_gain_radps2 * (err + err_heading) * dt;
  const Vec3 omega = gyro - gyro_bias_;
  const Vec3 omega_corr = omega + p_.attitude_gain_radps * err + p_.heading_gain_radps * err_heading;
  const double angle = omega_corr.norm() * dt;
  Quat dq = Quat::Identity();
  if (angle > 0.0) dq = Quat(Eigen::AngleAxisd(angle, omega_corr.normalized()));
  e_.q_ned_body = (e_.q_ned_body * dq).normalized();
  e_.omega_body_radps = omega;
  e_.euler = euler_from_quat(e_.q_ned_body);

  // Velocity: inertial prediction, GNSS correction against the delayed estimate.
  const Vec3 a_ned = e_.q_ned_body * f + Vec3(0.0, 0.0, kGravity_mps2);
  e_.vel_ned_mps += a_ned * dt;
  if (new_fix) {
    const int lag = std::clamp(static_cast<int>(std::lround(p_.gnss_latency_s / std::max(dt, 1e-3))), 0, kHistory - 1);
    const Vec3& past = vel_history_[static_cast<std::size_t>((history_head_ - lag + kHistory) % kHistory)];
    const Vec3 innovation = s.gnss.vel_ned_mps - past;
    // One correction per fix, worth velocity_gain over the fix interval.
    const double k = std::min(1.0, p_.velocity_gain_per_s * fix_interval_s);
    e_.vel_ned_mps += k * innovation;
    for (auto& v : vel_history_) v += k * innovation;
  }
  history_head_ = (history_head_ + 1) % kHistory;
  vel_history_[static_cast<std::size_t>(history_head_)] = e_.vel_ned_mps;

  // Joined in the air: each fix refines the barometer's reference (see the header).
  if (e_.joined_in_air && new_fix && !first_update) {
    const double h_now = gnss_height_above_home(s) + e_.climb_rate_mps * p_.gnss_latency_s;
    reference_sum_m_ += s.baro.pressure_altitude_m - h_now;
    ++reference_fixes_;
    baro_reference_m_ = reference_sum_m_ / reference_fixes_;
    e_.height_reference_sigma_m = gnss_vertical_sigma_m_ / std::sqrt(static_cast<double>(reference_fixes_));
  }

  // Height and climb rate: vertical acceleration, baro height, GNSS climb rate (in vel).
  const double h_baro = s.baro.pressure_altitude_m - baro_reference_m_ + initial_height_m_;
  e_.climb_rate_mps += -a_ned.z() * dt;
  e_.height_m += e_.climb_rate_mps * dt;
  const double dh = h_baro - e_.height_m;
  e_.height_m += p_.height_gain_per_s * dh * dt;
  e_.climb_rate_mps += p_.climb_gain_per_s2 * dh * dt;
  // The GNSS-corrected vertical velocity keeps the climb rate unbiased.
  e_.climb_rate_mps += std::min(1.0, p_.velocity_gain_per_s * dt) * (-e_.vel_ned_mps.z() - e_.climb_rate_mps);

  e_.airspeed_mps = s.air.true_airspeed_mps;
  e_.angle_of_attack_rad = s.air.angle_of_attack_rad;
  e_.sideslip_from_vane = s.vanes_present;
  if (s.vanes_present) {
    e_.sideslip_rad = s.air.sideslip_rad;
  } else {
    // No vanes (e.g. behind a MAVLink link, whose HIL_SENSOR has no fields for them):
    // the sideslip of the inertial velocity in body axes, exact in still air and off
    // by about crosswind / airspeed in wind.
    const Vec3 v_body = e_.q_ned_body.conjugate() * e_.vel_ned_mps;
    const double v = v_body.norm();
    e_.sideslip_rad = v > 5.0 ? std::asin(std::clamp(v_body.y() / v, -1.0, 1.0)) : 0.0;
  }
  e_.valid = true;
}

}  // namespace evtol::fcs
