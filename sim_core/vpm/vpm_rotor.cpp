#include "sim_core/vpm/vpm_rotor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim_core/math/units.h"

namespace evtol::vpm {

namespace {
// Fixed-point iterations between the bound circulation and the newest wake row
// (its trailing vortices are the classic lifting-line downwash); relaxed.
constexpr int kNearWakeIterations = 6;
constexpr double kNearWakeRelaxation = 0.6;
}  // namespace

VpmRotor::VpmRotor(const RotorParams& rotor, const VpmNumerics& num, const VpmCondition& c)
    : rotor_(rotor), num_(num), cond_(c), stepper_(StepperScheme{num.viscosity_m2ps, num.stretching, num.reformulated,
                                                             num.relaxation_kind, num.relaxation, num.threads}) {
  if (rotor_.hinges.flap.enabled || rotor_.hinges.lag.enabled || rotor_.hinges.pitch.enabled) {
    throw std::invalid_argument("vpm: rotor '" + rotor_.name + "' has blade hinges; the VPM tool models rigid hubs only");
  }
  if (!(num.azimuth_step_rad > 0.0 && num.azimuth_step_rad <= kPi / 4.0)) {
    throw std::invalid_argument("vpm: azimuth step must lie in (0, 45] deg");
  }
  if (num.revolutions < 1 || num.average_revolutions < 1 || num.average_revolutions > num.revolutions) {
    throw std::invalid_argument("vpm: need revolutions >= average_revolutions >= 1");
  }
  if (!(num.relaxation >= 0.0 && num.relaxation < 1.0) || !(num.start_revolutions >= 0.0) ||
      num.start_revolutions > num.revolutions - num.average_revolutions) {
    throw std::invalid_argument(
        "vpm: relaxation must lie in [0, 1), start_revolutions in [0, revolutions - average_revolutions]");
  }
  if (!(num.core_overlap > 0.0) || !(num.wake_length_over_r > 0.0) || !(num.viscosity_m2ps >= 0.0)) {
    throw std::invalid_argument("vpm: core_overlap and wake_length_over_r must be > 0, viscosity >= 0");
  }
  if (!(c.omega_radps > 0.0) || !(c.density_kgpm3 > 0.0) || !(c.speed_of_sound_mps > 0.0) ||
      !(c.viscosity_pas > 0.0)) {
    throw std::invalid_argument("vpm: rotor speed, density, speed of sound and viscosity must be > 0");
  }
  s_ = static_cast<double>(static_cast<int>(rotor_.direction));
  dt_s_ = num.azimuth_step_rad / c.omega_radps;
  sigma_m_ = num.core_overlap * c.omega_radps * rotor_.radius_m * dt_s_;
  const int steps_per_rev = static_cast<int>(std::lround(2.0 * kPi / num.azimuth_step_rad));
  steps_total_ = steps_per_rev * num.revolutions;
  average_from_ = steps_total_ - steps_per_rev * num.average_revolutions;
  const int ne = static_cast<int>(rotor_.elements.size());
  for (int j = 0; j < ne; ++j) node_r_m_.push_back(rotor_.elements[static_cast<std::size_t>(j)].r_m - 0.5 * rotor_.elements[static_cast<std::size_t>(j)].dr_m);
  node_r_m_.push_back(rotor_.elements.back().r_m + 0.5 * rotor_.elements.back().dr_m);
  gamma_.assign(static_cast<std::size_t>(rotor_.blades * ne), 0.0);
  gamma_prev_ = gamma_;
}

void VpmRotor::set_probes(std::vector<Vec3> points) {
  probes_ = std::move(points);
  sum_probe_.assign(probes_.size(), Vec3::Zero());
}

double VpmRotor::circulation(int blade, int element) const {
  return gamma_[static_cast<std::size_t>(blade * static_cast<int>(rotor_.elements.size()) + element)];
}

Vec3 VpmRotor::element_point(int blade, int element, double azimuth) const {
  const double psi = azimuth + 2.0 * kPi * blade / rotor_.blades;
  const double r = rotor_.elements[static_cast<std::size_t>(element)].r_m;
  return {r * std::cos(psi), -s_ * r * std::sin(psi), 0.0};
}

Vec3 VpmRotor::node_point(int blade, int node, double azimuth) const {
  const double psi = azimuth + 2.0 * kPi * blade / rotor_.blades;
  const double r = node_r_m_[static_cast<std::size_t>(node)];
  return {r * std::cos(psi), -s_ * r * std::sin(psi), 0.0};
}

void VpmRotor::bound_particles(double azimuth, const std::vector<double>& gamma, ParticleField& out,
                               int skip_blade) const {
  out.clear();
  const int ne = static_cast<int>(rotor_.elements.size());
  for (int k = 0; k < rotor_.blades; ++k) {
    if (k == skip_blade) continue;
    const double psi = azimuth + 2.0 * kPi * k / rotor_.blades;
    const Vec3 e_r(std::cos(psi), -s_ * std::sin(psi), 0.0);
    for (int j = 0; j < ne; ++j) {
      const BladeElement& el = rotor_.elements[static_cast<std::size_t>(j)];
      out.add(element_point(k, j, azimuth), gamma[static_cast<std::size_t>(k * ne + j)] * el.dr_m * s_ * e_r,
              sigma_m_);
    }
  }
}

void VpmRotor::step() {
  const int b = rotor_.blades;
  const int ne = static_cast<int>(rotor_.elements.size());
  const double R = rotor_.radius_m;
  const double omega = cond_.omega_radps;
  const Vec3 u_inf = -cond_.vel_hub_mps;
  const double psi_old = omega * time_s_;

  // a. Convect the wake over the step: free stream plus the bound vortices where the
  // blades are at its start (explicit), plus the field itself (ParticleStepper).
  if (field_.size() > 0) {
    bound_particles(psi_old, gamma_, bound_, -1);
    const std::size_t n = field_.size();
    targets_.resize(n);
    vel_.resize(n);
    dir_.resize(n);
    stretch_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      targets_[i] = field_.position(i);
      dir_[i] = field_.alpha(i);
    }
    induced_velocity(bound_, targets_, vel_, dir_, stretch_, num_.threads, {}, num_.stretching);
    for (Vec3& v : vel_) v += u_inf;
    stepper_.step(field_, dt_s_, vel_, stretch_);
    interactions_ += static_cast<double>(n) * static_cast<double>(bound_.size());
    // Drop what left the wake's reach.
    const double L2 = std::pow(num_.wake_length_over_r * R, 2);
    std::vector<char> keep(field_.size());
    bool drop = false;
    for (std::size_t i = 0; i < field_.size(); ++i) {
      keep[i] = field_.position(i).squaredNorm() <= L2;
      drop |= !keep[i];
    }
    if (drop) {
      field_.compact(keep);
      stepper_.compact(keep);
    }
  }
  time_s_ += dt_s_;
  ++step_;
  const double psi = omega * time_s_;

  // b. Induced velocity of the existing wake at the lifting lines (once per step).
  std::vector<Vec3> pts(static_cast<std::size_t>(b * ne)), u_wake(pts.size());
  for (int k = 0; k < b; ++k) {
    for (int j = 0; j < ne; ++j) pts[static_cast<std::size_t>(k * ne + j)] = element_point(k, j, psi);
  }
  induced_velocity(field_, pts, u_wake, {}, {}, num_.threads);
  interactions_ += static_cast<double>(pts.size() * field_.size());

  // c. Bound circulation and the newest wake row, iterated to agree.
  const double t_ramp = num_.start_revolutions * 2.0 * kPi / omega;
  const double ramp = time_s_ < t_ramp ? 0.5 * (1.0 - std::cos(kPi * time_s_ / t_ramp)) : 1.0;
  ParticleField near;
  auto build_near = [&](const std::vector<double>& gamma) {
    near.clear();
    for (int k = 0; k < b; ++k) {
      const double psi_k_old = psi_old + 2.0 * kPi * k / b;
      const Vec3 e_r_old(std::cos(psi_k_old), -s_ * std::sin(psi_k_old), 0.0);
      for (int j = 0; j <= ne; ++j) {
        const Vec3 x_old = node_point(k, j, psi_old), x_new = node_point(k, j, psi);
        const double g_in = j > 0 ? gamma[static_cast<std::size_t>(k * ne + j - 1)] : 0.0;
        const double g_out = j < ne ? gamma[static_cast<std::size_t>(k * ne + j)] : 0.0;
        Vec3 a = (g_in - g_out) * (x_old - x_new);
        for (int e : {j - 1, j}) {
          if (e < 0 || e >= ne) continue;
          const std::size_t i = static_cast<std::size_t>(k * ne + e);
          a += 0.5 * (gamma_prev_[i] - gamma[i]) * rotor_.elements[static_cast<std::size_t>(e)].dr_m * s_ * e_r_old;
        }
        near.add(0.5 * (x_old + x_new), a, sigma_m_);
      }
    }
  };
  std::vector<Vec3> u_total(pts.size());
  std::vector<double> gamma_new(gamma_.size());
  double thrust = 0.0, torque = 0.0, disc = 0.0, disc_w = 0.0;
  std::vector<Vec3> u_near(pts.size()), u_other(static_cast<std::size_t>(ne));
  for (int it = 0; it < kNearWakeIterations; ++it) {
    build_near(gamma_);
    induced_velocity(near, pts, u_near, {}, {}, 1);
    for (std::size_t i = 0; i < pts.size(); ++i) u_total[i] = u_wake[i] + u_near[i];
    for (int k = 0; k < b; ++k) {
      bound_particles(psi, gamma_, bound_, k);
      induced_velocity(bound_, std::span<const Vec3>(pts).subspan(static_cast<std::size_t>(k * ne), static_cast<std::size_t>(ne)),
                       u_other, {}, {}, 1);
      for (int j = 0; j < ne; ++j) u_total[static_cast<std::size_t>(k * ne + j)] += u_other[static_cast<std::size_t>(j)];
    }
    // Section loads (rotor.h conventions, no tip-loss factor).
    const bool last = it + 1 == kNearWakeIterations;
    thrust = torque = disc = disc_w = 0.0;
    for (int k = 0; k < b; ++k) {
      const double psi_k = psi + 2.0 * kPi * k / b;
      const double cp = std::cos(psi_k), sp = std::sin(psi_k);
      const Vec3 e_t(-sp, -s_ * cp, 0.0);
      for (int j = 0; j < ne; ++j) {
        const std::size_t i = static_cast<std::size_t>(k * ne + j);
        const BladeElement& el = rotor_.elements[static_cast<std::size_t>(j)];
        const Vec3 p = pts[i];
        const Vec3 U = u_inf - (-s_ * omega * Vec3::UnitZ()).cross(p) + u_total[i];
        const double ut = -U.dot(e_t), up = U.z();
        const double w2 = ut * ut + up * up;
        if (w2 <= 0.0) {
          gamma_new[i] = 0.0;
          continue;
        }
        const double w = std::sqrt(w2);
        const double alpha = cond_.collective_rad + el.pitch_rad - std::atan2(up, ut);
        const double mach = w / cond_.speed_of_sound_mps;
        const double reynolds = cond_.density_kgpm3 * w * el.chord_m / cond_.viscosity_pas;
        SectionCoefficients c = rotor_.airfoils[static_cast<std::size_t>(el.airfoil_a)]->lookup(alpha, mach, reynolds);
        if (el.airfoil_weight_b > 0.0) {
          const SectionCoefficients cb =
              rotor_.airfoils[static_cast<std::size_t>(el.airfoil_b)]->lookup(alpha, mach, reynolds);
          const double t = el.airfoil_weight_b;
          c = {c.cl + t * (cb.cl - c.cl), c.cd + t * (cb.cd - c.cd), c.cm + t * (cb.cm - c.cm)};
        }
        gamma_new[i] = ramp * 0.5 * w * el.chord_m * c.cl;
        if (last) {
          const double q_dr = 0.5 * cond_.density_kgpm3 * w2 * el.chord_m * el.dr_m;
          const double dL = q_dr * c.cl, dD = q_dr * c.cd;
          const Vec3 dF = ((-dL * up - dD * ut) / w) * e_t + ((-dL * ut + dD * up) / w) * Vec3::UnitZ();
          thrust += -dF.z();
          torque += s_ * p.cross(dF).z();
          disc += u_total[i].z() * el.r_m * el.dr_m;
          disc_w += el.r_m * el.dr_m;
        }
      }
    }
    if (last) {
      gamma_ = gamma_new;
    } else {
      for (std::size_t i = 0; i < gamma_.size(); ++i) {
        gamma_[i] += kNearWakeRelaxation * (gamma_new[i] - gamma_[i]);
      }
    }
  }
  interactions_ += kNearWakeIterations * static_cast<double>(pts.size()) * static_cast<double>(near.size() + bound_.size());

  // d. The newest row joins the wake.
  build_near(gamma_);
  for (std::size_t i = 0; i < near.size(); ++i) field_.add(near.position(i), near.alpha(i), near.sigma[i]);
  gamma_prev_ = gamma_;

  thrust_n_ = thrust;

  // e. Averages over the last revolutions.
  if (step_ > average_from_) {
    ++averaged_;
    sum_thrust_ += thrust;
    sum_torque_ += torque;
    sum_disc_ += disc / disc_w;
    if (!probes_.empty()) {
      std::vector<Vec3> u_p(probes_.size()), u_b(probes_.size());
      induced_velocity(field_, probes_, u_p, {}, {}, num_.threads);
      bound_particles(psi, gamma_, bound_, -1);
      induced_velocity(bound_, probes_, u_b, {}, {}, 1);
      for (std::size_t i = 0; i < probes_.size(); ++i) sum_probe_[i] += u_p[i] + u_b[i];
      interactions_ += static_cast<double>(probes_.size() * (field_.size() + bound_.size()));
    }
  }
}

VpmResult VpmRotor::run(const std::function<void(int, int)>& progress) {
  while (step_ < steps_total_) {
    step();
    if (progress) progress(step_, steps_total_);
  }
  VpmResult r;
  const double n = std::max(1, averaged_);
  r.thrust_n = sum_thrust_ / n;
  r.torque_nm = sum_torque_ / n;
  r.power_w = r.torque_nm * cond_.omega_radps;
  const double vt = cond_.omega_radps * rotor_.radius_m;
  const double rho_a = cond_.density_kgpm3 * rotor_.disc_area_m2();
  r.ct = r.thrust_n / (rho_a * vt * vt);
  r.cp = r.power_w / (rho_a * vt * vt * vt);
  r.disc_induced_mps = sum_disc_ / n;
  r.probe_induced_mps.resize(probes_.size());
  for (std::size_t i = 0; i < probes_.size(); ++i) r.probe_induced_mps[i] = sum_probe_[i] / n;
  r.steps = step_;
  r.particles = field_.size();
  r.interactions = interactions_ + stepper_.interactions();
  return r;
}

}  // namespace evtol::vpm
