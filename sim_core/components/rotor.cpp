#include "sim_core/components/rotor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim_core/aero/prandtl_tip_loss.h"
#include "sim_core/components/annular_inflow.h"
#include "sim_core/math/fast_atan2.h"
#include "sim_core/math/units.h"

namespace evtol {

double RotorParams::solidity() const {
  double num = 0.0, den = 0.0;
  for (const BladeElement& e : elements) {
    num += e.chord_m * e.r_m * e.r_m * e.dr_m;
    den += e.r_m * e.r_m * e.dr_m;
  }
  return blades * (num / den) / (kPi * radius_m);
}

Rotor::Rotor(RotorParams params) : params_(std::move(params)) {
  if (params_.blades <= 0 || params_.elements.empty() || params_.airfoils.empty() ||
      !(params_.radius_m > 0.0)) {
    throw std::invalid_argument("rotor '" + params_.name + "': incomplete parameters");
  }
  // Built-in pitch at 0.75 R, interpolated between element midpoints.
  const double r75 = 0.75 * params_.radius_m;
  pitch_ref_rad_ = params_.elements.front().pitch_rad;
  for (std::size_t j = 1; j < params_.elements.size(); ++j) {
    const BladeElement& a = params_.elements[j - 1];
    const BladeElement& b = params_.elements[j];
    if (r75 >= a.r_m && r75 <= b.r_m) {
      pitch_ref_rad_ = a.pitch_rad + (b.pitch_rad - a.pitch_rad) * (r75 - a.r_m) / (b.r_m - a.r_m);
    } else if (r75 > b.r_m) {
      pitch_ref_rad_ = b.pitch_rad;
    }
  }
  for (int k = 0; k < params_.blades; ++k) {
    const double a = 2.0 * kPi * k / params_.blades;
    cos_blade_.push_back(std::cos(a));
    sin_blade_.push_back(std::sin(a));
  }
  for (const BladeElement& el : params_.elements) {
    const auto& a = params_.airfoils.at(static_cast<std::size_t>(el.airfoil_a));
    if (el.airfoil_weight_b > 0.0) {
      const auto& b = params_.airfoils.at(static_cast<std::size_t>(el.airfoil_b));
      element_tables_.push_back(std::make_shared<const AirfoilTable>(AirfoilTable::blended(*a, *b, el.airfoil_weight_b)));
    } else {
      element_tables_.push_back(a);
    }
    const double rr = el.r_m / params_.radius_m;
    tip_exponent_.push_back(0.5 * params_.blades * (1.0 - rr) / rr);
    annulus_area_.push_back(2.0 * rr * el.dr_m / params_.radius_m);
    annulus_x_.push_back(rr);
  }
  if (element_count() > kMaxElements) {
    throw std::invalid_argument("rotor '" + params_.name + "': " + std::to_string(element_count()) +
                                " elements, at most " + std::to_string(kMaxElements));
  }
  double area = 0.0;
  for (double a : annulus_area_) area += a;
  for (double a : annulus_area_) annulus_weight_.push_back(a / area);

  // The vectorised row's element arrays and the sections on one grid (blade_row.h).
  std::vector<const AirfoilTable*> distinct;
  std::vector<int> table_of_element;
  for (const auto& t : element_tables_) {
    const auto it = std::find(distinct.begin(), distinct.end(), t.get());
    table_of_element.push_back(static_cast<int>(it - distinct.begin()));
    if (it == distinct.end()) distinct.push_back(t.get());
  }
  packed_tables_ = PackedSectionTables(distinct);
  row_grid_ = blade_row_grid(packed_tables_);
  const int ne = element_count();
  row_.padded = (ne + kBladeRowLanes - 1) / kBladeRowLanes * kBladeRowLanes;
  row_.blocks.assign(static_cast<std::size_t>(row_.padded / kBladeRowLanes), BladeRowBlock{});
  for (int j = 0; j < ne; ++j) {
    const BladeElement& el = params_.elements[static_cast<std::size_t>(j)];
    BladeRowBlock& blk = row_.blocks[static_cast<std::size_t>(j / kBladeRowLanes)];
    const int l = j % kBladeRowLanes;
    blk.r_m[l] = el.r_m;
    blk.chord_m[l] = el.chord_m;
    blk.dr_m[l] = el.dr_m;
    blk.pitch_rad[l] = el.pitch_rad;
    blk.tip_exponent[l] = tip_exponent_[static_cast<std::size_t>(j)];
    blk.annulus_area[l] = annulus_area_[static_cast<std::size_t>(j)];
    blk.lane_real[l] = 1.0;
    blk.table_node[l] = table_of_element[static_cast<std::size_t>(j)] * packed_tables_.table_stride();
  }
  blade_loop_ = blade_row_avx2_available() ? BladeLoop::kAvx2 : BladeLoop::kScalar;
}

bool Rotor::blade_row_avx2_available() const {
  return blade_row_avx2_supported() && params_.hinges.states_per_blade() == 0;
}

void Rotor::use_blade_loop(BladeLoop loop) {
  if (loop == BladeLoop::kAvx2 && !blade_row_avx2_available()) {
    throw std::invalid_argument("rotor '" + params_.name +
                                "': no vectorised blade loop: the CPU has no AVX2 and FMA, or the blades are hinged");
  }
  blade_loop_ = loop;
}

void Rotor::write_uniform_inflow(const InflowState& s, double* x) const {
  x[1] = s.l0;
  x[2] = s.lx;
  x[3] = s.ly;
  for (int j = 0; j < annulus_count(); ++j) {
    x[annulus_offset() + j] = s.l0;
    x[swirl_offset() + j] = 0.0;
  }
}

void Rotor::copy_inflow(const double* from, double* to) const {
  for (int i = 1; i < kRigidHubStateSize; ++i) to[i] = from[i];
  for (int j = 0; j < 2 * annulus_count(); ++j) to[annulus_offset() + j] = from[annulus_offset() + j];
}

double Rotor::tip_factor(std::size_t j, double abs_up, double w) const {
  if (params_.tip_loss != TipLossModel::kPrandtl) return 1.0;
  // f = b (1 - r/R) / (2 r/R |sin phi|), |sin phi| = |U_P| / W held at >= 1e-3.
  return PrandtlTipLoss::factor(tip_exponent_[j] * w, std::max(abs_up, 1e-3 * w));
}

void Rotor::rigid_blade_loads(const RotorInput& in, const RotorState& st, double cpsi0, double spsi0,
                              const AnnulusSums& ann, Vec3& force, Vec3& moment, double& thrust,
                              double& c1x, double& c1y, double& area_fraction) const {
  // Rigid hub: element j of blade k sits at p = r_j e_r(psi_k) in the disc plane,
  // so with Omega_t = omega_hub - s Omega z_hub the air velocity
  //   U = u_air - Omega_t x p + lambda_i(p) Omega R z_hub + u_ext
  // is U0 + r U1 + u_ext per blade, U0 = u_air + l0 Omega R z_hub,
  //   U1 = -Omega_t x e_r + (lx e_r.x + ly e_r.y) / R Omega R z_hub;
  // U_T = -U.e_t, U_P = U.z_hub (n_down = z_hub). The element force
  // dF = F_t e_t + F_n z_hub sums per blade to scalars, and its moment
  // p x dF = r F_t (e_r x e_t) + r F_n (e_r x z_hub).
  const double R = params_.radius_m;
  const double s = static_cast<double>(static_cast<int>(params_.direction));
  const double omega = in.omega_radps;
  const double tip_speed = std::max(std::abs(omega) * R, kMinTipSpeed_mps);
  const Vec3 z_hub = Vec3::UnitZ();
  const Vec3 u_air = -in.vel_hub_mps;
  const Vec3 omega_t = in.omega_hub_radps - s * omega * z_hub;
  // The ground's image cancels a fraction of the rotor's own inflow at the disc (rotor.h).
  const double own = 1.0 - in.ground_inflow_factor;
  const Vec3 u0 = u_air + (own * st.inflow.l0 * tip_speed) * z_hub;
  const bool has_ext = !in.vel_external_hub_mps.empty();
  const int ne = element_count();
  const double b = params_.blades;
  const double inv_a = 1.0 / in.speed_of_sound_mps;
  const double rho_over_mu = in.density_kgpm3 / in.viscosity_pas;
  const double half_rho = 0.5 * in.density_kgpm3;
  const bool annular = ann.up_extra != nullptr;
  // Blade k's frame and its velocity's parts along e_t and z_hub (U_T = ut0 + r ut1, ...).
  struct BladeFrame {
    Vec3 e_r, e_t;
    double ut0, ut1, up0, up1;
  };
  const auto frame_of = [&](int k) {
    const double cpsi = cpsi0 * cos_blade_[static_cast<std::size_t>(k)] - spsi0 * sin_blade_[static_cast<std::size_t>(k)];
    const double spsi = spsi0 * cos_blade_[static_cast<std::size_t>(k)] + cpsi0 * sin_blade_[static_cast<std::size_t>(k)];
    const Vec3 e_r(cpsi, -s * spsi, 0.0);
    const Vec3 e_t(-spsi, -s * cpsi, 0.0);
    const Vec3 u1 = -omega_t.cross(e_r) + (own * (st.inflow.lx * e_r.x() + st.inflow.ly * e_r.y()) / R * tip_speed) * z_hub;
    return BladeFrame{e_r, e_t, -u0.dot(e_t), -u1.dot(e_t), u0.z(), u1.z()};
  };
  // A blade's sums onto the hub.
  const auto add_blade = [&](const BladeFrame& f, double sum_ft, double sum_fn, double sum_rft, double sum_rfn,
                             double sum_m) {
    force += sum_ft * f.e_t + sum_fn * z_hub;
    moment += sum_rft * f.e_r.cross(f.e_t) + sum_rfn * f.e_r.cross(z_hub) + sum_m * z_hub.cross(f.e_t);
    thrust -= sum_fn;
    c1x -= sum_rfn * f.e_r.x();
    c1y -= sum_rfn * f.e_r.y();
  };
  if (blade_loop_ == BladeLoop::kAvx2) {
    // The same loop, four elements per instruction, up to kBladeRowMaxBlades blades a call
    // (blade_row.h).
    for (int k0 = 0; k0 < params_.blades; k0 += kBladeRowMaxBlades) {
      const int nb = std::min(kBladeRowMaxBlades, params_.blades - k0);
      BladeFrame frames[kBladeRowMaxBlades];
      alignas(32) double ext_t[kBladeRowMaxBlades * kMaxElements], ext_z[kBladeRowMaxBlades * kMaxElements];
      BladeRowInput row;
      row.blades = nb;
      for (int i = 0; i < nb; ++i) {
        const int k = k0 + i;
        const BladeFrame& f = frames[i] = frame_of(k);
        row.ut0[i] = f.ut0;
        row.ut1[i] = f.ut1;
        row.up0[i] = f.up0;
        row.up1[i] = f.up1;
        if (has_ext) {
          const Vec3* e = &in.vel_external_hub_mps[static_cast<std::size_t>(k * ne)];
          double* t = ext_t + i * row_.padded;
          double* z = ext_z + i * row_.padded;
          const double etx = f.e_t.x(), ety = f.e_t.y();
          for (int j = 0; j < ne; ++j) {
            t[j] = e[j].x() * etx + e[j].y() * ety;
            z[j] = e[j].z();
          }
          for (int j = ne; j < row_.padded; ++j) t[j] = z[j] = 0.0;
        }
      }
      if (annular) {
        row.up_extra = ann.up_extra;
        row.ut_extra = ann.ut_extra;
      }
      if (has_ext) {
        row.ext_t = ext_t;
        row.ext_z = ext_z;
      }
      row.collective_rad = in.collective_rad;
      row.inv_speed_of_sound = inv_a;
      row.rho_over_mu = rho_over_mu;
      row.half_rho = half_rho;
      row.inv_blades = 1.0 / b;
      row.prandtl = params_.tip_loss == TipLossModel::kPrandtl;
      const AnnulusRow ann_row = annular ? AnnulusRow{ann.thrust, ann.torque, ann.tip} : AnnulusRow{};
      BladeRowSums sums[kBladeRowMaxBlades];
      blade_row_avx2(row_, packed_tables_, row_grid_, row, ann_row, sums);
      for (int i = 0; i < nb; ++i) {
        area_fraction += sums[i].area;
        add_blade(frames[i], sums[i].ft, sums[i].fn, sums[i].rft, sums[i].rfn, sums[i].m);
      }
    }
    return;
  }
  for (int k = 0; k < params_.blades; ++k) {
    const BladeFrame f = frame_of(k);
    const Vec3& e_t = f.e_t;
    const double ut0 = f.ut0, ut1 = f.ut1, up0 = f.up0, up1 = f.up1;
    double sum_ft = 0.0, sum_fn = 0.0, sum_rft = 0.0, sum_rfn = 0.0, sum_m = 0.0;
    for (int j = 0; j < ne; ++j) {
      const std::size_t ju = static_cast<std::size_t>(j);
      const BladeElement& el = params_.elements[ju];
      double ut = ut0 + el.r_m * ut1, up = up0 + el.r_m * up1;
      if (annular) {
        up += ann.up_extra[ju];
        ut -= ann.ut_extra[ju];
      }
      if (has_ext) {
        const Vec3& e = in.vel_external_hub_mps[static_cast<std::size_t>(k * ne + j)];
        ut -= e.x() * e_t.x() + e.y() * e_t.y();
        up += e.z();
      }
      const double w2 = ut * ut + up * up;
      if (w2 <= 0.0) {
        if (annular) ann.tip[ju] += 1.0;
        continue;
      }
      const double w = std::sqrt(w2);
      const double phi = fast_atan2(up, ut);
      const double alpha = in.collective_rad + el.pitch_rad - phi;
      const SectionCoefficients c =
          element_tables_[ju]->lookup(alpha, w * inv_a, w * el.chord_m * rho_over_mu);
      const double tip = tip_factor(ju, std::abs(up), w);
      area_fraction += tip * annulus_area_[ju] / b;
      const double q_dr = half_rho * w2 * el.chord_m * el.dr_m;
      const double dL = q_dr * c.cl * (annular ? 1.0 : tip);
      const double dD = q_dr * c.cd;
      // Lift normal to the section's relative wind, drag along it (see header).
      const double ft = (-dL * up - dD * ut) / w;
      const double fn = (-dL * ut + dD * up) / w;
      if (annular) {
        ann.thrust[ju] -= fn;
        ann.torque[ju] -= el.r_m * ft;
        ann.tip[ju] += tip;
      }
      sum_ft += ft;
      sum_fn += fn;
      sum_rft += el.r_m * ft;
      sum_rfn += el.r_m * fn;
      sum_m += q_dr * el.chord_m * c.cm;
    }
    add_blade(f, sum_ft, sum_fn, sum_rft, sum_rfn, sum_m);
  }
}

RotorState Rotor::read(const double* x) { return {x[0], {x[1], x[2], x[3]}}; }

void Rotor::write(const RotorState& s, double* x) {
  x[0] = s.azimuth_rad;
  x[1] = s.inflow.l0;
  x[2] = s.inflow.lx;
  x[3] = s.inflow.ly;
}

Vec3 Rotor::element_position_hub(int blade, int element, double azimuth_rad) const {
  const double s = static_cast<double>(static_cast<int>(params_.direction));
  const double psi = azimuth_rad + 2.0 * kPi * blade / params_.blades;
  const double r = params_.elements[static_cast<std::size_t>(element)].r_m;
  return {r * std::cos(psi), -s * r * std::sin(psi), 0.0};
}

double Rotor::induced_velocity_mps(const RotorState& st, double omega_radps, double x_hub_m,
                                   double y_hub_m) const {
  const double R = params_.radius_m;
  return (st.inflow.l0 + (st.inflow.lx * x_hub_m + st.inflow.ly * y_hub_m) / R) * omega_radps *
         R;
}

void Rotor::evaluate(const RotorInput& in, const double* x, RotorOutput& out,
                     double* xdot) const {
  const RotorState st = read(x);
  const double R = params_.radius_m;
  const double s = static_cast<double>(static_cast<int>(params_.direction));
  const double omega = in.omega_radps;
  // Guard the normalisation: a stopped rotor has no Omega R. Below kMinTipSpeed_mps the
  // inflow is normalised by that speed and evolves on its time scale (rotor.h), so that a
  // rotor at rest keeps a bounded inflow (the loads themselves are dimensional and exact).
  // |Omega|: a rotor coasting to rest may turn back a little (a drive's braking).
  const double tip_speed = std::max(std::abs(omega) * R, kMinTipSpeed_mps);
  const Vec3 z_hub = Vec3::UnitZ();
  const Vec3 u_air = -in.vel_hub_mps;  // air relative to the hub, hub frame
  const Vec3 omega_vec = -s * omega * z_hub;
  const bool has_ext = !in.vel_external_hub_mps.empty();
  const int ne = element_count();
  if (has_ext && in.vel_external_hub_mps.size() != static_cast<std::size_t>(params_.blades * ne)) {
    throw std::invalid_argument("rotor '" + params_.name + "': vel_external_hub_mps needs " +
                                std::to_string(params_.blades * ne) + " entries (blades x elements)");
  }
  const double b = params_.blades;

  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  double thrust = 0.0, c1x = 0.0, c1y = 0.0;
  // F-weighted disc area fraction B^2 = int 2 F x dx (hub disc counted whole).
  const double x_hub = params_.hub_radius_m / R;
  double area_fraction = x_hub * x_hub;
  const double cpsi0 = std::cos(st.azimuth_rad), spsi0 = std::sin(st.azimuth_rad);

  const BladeHinges& hg = params_.hinges;
  const int nh = hg.states_per_blade();
  const double e_hinge = hg.offset_m;

  // Annular inflow: each element's inflow above the mean, and the per-annulus sums.
  const int n_ann = annulus_count();
  const double* lambda_ann = x + annulus_offset();
  const double* swirl_ann = x + swirl_offset();
  alignas(32) double up_extra[kMaxElements], ut_extra[kMaxElements], ann_thrust[kMaxElements],
      ann_torque[kMaxElements], ann_tip[kMaxElements];
  AnnulusSums ann;
  if (n_ann > 0) {
    // Up to the vectorised row's padded length: its padding reads zeros and adds nothing.
    for (int j = 0; j < row_.padded; ++j) {
      up_extra[j] = j < n_ann ? (1.0 - in.ground_inflow_factor) * (lambda_ann[j] - st.inflow.l0) * tip_speed : 0.0;
      ut_extra[j] = j < n_ann ? swirl_ann[j] * tip_speed : 0.0;
      ann_thrust[j] = 0.0;
      ann_torque[j] = 0.0;
      ann_tip[j] = 0.0;
    }
    ann = {up_extra, ut_extra, ann_thrust, ann_torque, ann_tip};
  }
  const bool annular = n_ann > 0;
  const double rho_over_mu = in.density_kgpm3 / in.viscosity_pas;

  // A rigid hub has its own loop; what follows is the hinged blade.
  if (nh == 0) rigid_blade_loads(in, st, cpsi0, spsi0, ann, force, moment, thrust, c1x, c1y, area_fraction);
  for (int k = 0; k < params_.blades && nh > 0; ++k) {
    // psi_k = psi_0 + 2 pi k / b by the angle-sum identities (no trig per blade).
    const double cpsi = cpsi0 * cos_blade_[static_cast<std::size_t>(k)] -
                        spsi0 * sin_blade_[static_cast<std::size_t>(k)];
    const double spsi = spsi0 * cos_blade_[static_cast<std::size_t>(k)] +
                        cpsi0 * sin_blade_[static_cast<std::size_t>(k)];
    const Vec3 e_r0(cpsi, -s * spsi, 0.0);
    const Vec3 e_t0(-spsi, -s * cpsi, 0.0);  // direction of blade motion

    // Hinge angles and rates of this blade (zero where a hinge is absent).
    double beta = 0.0, beta_dot = 0.0, zeta = 0.0, zeta_dot = 0.0, theta_e = 0.0, theta_e_dot = 0.0;
    const double* hx = x + kRigidHubStateSize + k * nh;
    {
      int i = 0;
      if (hg.flap.enabled) { beta = hx[i]; beta_dot = hx[i + 1]; i += 2; }
      if (hg.lag.enabled) { zeta = hx[i]; zeta_dot = hx[i + 1]; i += 2; }
      if (hg.pitch.enabled) { theta_e = hx[i]; theta_e_dot = hx[i + 1]; }
    }
    // Blade axes after lag (about a_zeta, toward -e_t) and flap (about a_beta, up = -z).
    const Vec3 a_zeta = e_t0.cross(e_r0);
    const double cz = std::cos(zeta), sz = std::sin(zeta);
    const Vec3 e_r1 = cz * e_r0 - sz * e_t0;
    const Vec3 e_t = sz * e_r0 + cz * e_t0;
    const Vec3 a_beta = z_hub.cross(e_r1);
    const double cb = std::cos(beta), sb = std::sin(beta);
    const Vec3 e_r = cb * e_r1 - sb * z_hub;
    const Vec3 n_down = cb * z_hub + sb * e_r1;  // minus the blade's upper normal
    const Vec3 hinge = e_hinge * e_r0;
    // Section pitching moments act about the nose-up axis n_down x e_t.
    const Vec3 pitch_axis = n_down.cross(e_t);
    double m_beta = 0.0, m_zeta = 0.0, m_theta = 0.0;
    Vec3 blade_force = Vec3::Zero(), blade_moment = Vec3::Zero();  // moment about the hinge

    for (int j = 0; j < ne; ++j) {
      const BladeElement& el = params_.elements[static_cast<std::size_t>(j)];
      const Vec3 arm = (el.r_m - e_hinge) * e_r;  // from the hinge
      const Vec3 p = hinge + arm;
      const double lambda_i = (1.0 - in.ground_inflow_factor) *
                              (st.inflow.l0 + (st.inflow.lx * p.x() + st.inflow.ly * p.y()) / R);
      Vec3 U = u_air - (omega_vec + in.omega_hub_radps).cross(p) + (lambda_i * tip_speed) * z_hub;
      if (annular) U += up_extra[j] * z_hub + ut_extra[j] * e_t0;
      U -= zeta_dot * a_zeta.cross(arm) + beta_dot * a_beta.cross(arm);
      if (has_ext) U += in.vel_external_hub_mps[static_cast<std::size_t>(k * ne + j)];
      const double ut = -U.dot(e_t);
      const double up = U.dot(n_down);
      const double w2 = ut * ut + up * up;
      if (w2 <= 0.0) {
        if (annular) ann_tip[j] += 1.0;
        continue;
      }
      const double w = std::sqrt(w2);
      const double phi = fast_atan2(up, ut);
      const double alpha = in.collective_rad + el.pitch_rad + theta_e - phi;
      const double mach = w / in.speed_of_sound_mps;
      const SectionCoefficients c =
          element_tables_[static_cast<std::size_t>(j)]->lookup(alpha, mach, w * el.chord_m * rho_over_mu);
      const double tip_factor = this->tip_factor(static_cast<std::size_t>(j), std::abs(up), w);
      area_fraction += tip_factor * annulus_area_[static_cast<std::size_t>(j)] / b;
      const double q_dr = 0.5 * in.density_kgpm3 * w2 * el.chord_m * el.dr_m;
      const double dL = q_dr * c.cl * (annular ? 1.0 : tip_factor);
      const double dD = q_dr * c.cd;
      // Lift normal to the section's relative wind, drag along it (see header).
      const Vec3 dF = ((-dL * up - dD * ut) / w) * e_t + ((-dL * ut + dD * up) / w) * n_down;
      const double dM_pitch = q_dr * el.chord_m * c.cm;
      blade_force += dF;
      const Vec3 arm_x_f = arm.cross(dF);
      blade_moment += arm_x_f;
      m_beta += arm_x_f.dot(a_beta);
      m_zeta += arm_x_f.dot(a_zeta);
      m_theta += dM_pitch;
      if (!hg.pitch.enabled) moment += dM_pitch * pitch_axis;
      const double dT = -dF.z();
      if (annular) {
        ann_thrust[j] += dT;
        ann_torque[j] -= p.cross(dF).dot(-s * z_hub);  // the shaft's share (torque_nm below)
        ann_tip[j] += tip_factor;
      }
      thrust += dT;
      c1x += dT * p.x();
      c1y += dT * p.y();
    }
    // What the hinges pass to the hub: the blade's aerodynamic and centrifugal
    // force at the hinge point, and the spring/damper moments (the aerodynamic
    // hinge moments themselves go into the blade's motion). The centrifugal force
    // of a lagged blade is what carries the shaft torque through a lag hinge.
    blade_force += (omega * omega) * (hg.mass_kg * e_hinge * e_r0 +
                                      hg.first_moment_kgm * std::cos(beta) * e_r1);
    const double spring_beta = hg.flap.spring_nm_per_rad * beta + hg.flap.damping_nms_per_rad * beta_dot;
    const double spring_zeta = hg.lag.spring_nm_per_rad * zeta + hg.lag.damping_nms_per_rad * zeta_dot;
    const double spring_theta =
        hg.pitch.spring_nm_per_rad * theta_e + hg.pitch.damping_nms_per_rad * theta_e_dot;
    // About a free hinge axis only the spring and damper pass; about every other
    // axis (a hinge that is absent is rigid) the aerodynamic moment passes whole.
    if (hg.flap.enabled) blade_moment += (spring_beta - m_beta) * a_beta;
    if (hg.lag.enabled) blade_moment += (spring_zeta - m_zeta) * a_zeta;
    if (hg.pitch.enabled) blade_moment += spring_theta * pitch_axis;
    force += blade_force;
    moment += hinge.cross(blade_force) + blade_moment;
    if (xdot != nullptr) {
      double* hd = xdot + kRigidHubStateSize + k * nh;
      const double om2 = omega * omega;
      const double Ib = hg.inertia_kgm2, Sb = hg.first_moment_kgm;
      int i = 0;
      if (hg.flap.enabled) {
        hd[i] = beta_dot;
        hd[i + 1] = (m_beta - (Ib + e_hinge * Sb) * om2 * std::sin(beta) * std::cos(beta) - spring_beta) / Ib;
        i += 2;
      }
      if (hg.lag.enabled) {
        hd[i] = zeta_dot;
        hd[i + 1] = (m_zeta - e_hinge * Sb * om2 * std::sin(zeta) * std::cos(zeta) -
                     2.0 * omega * Ib * beta * beta_dot - spring_zeta) / Ib;
        i += 2;
      }
      if (hg.pitch.enabled) {
        const double If = hg.feathering_inertia_kgm2;
        hd[i] = theta_e_dot;
        // The propeller moment acts on the whole pitch angle to the rotor plane,
        // taken at the 0.75 R reference station.
        const double theta_total = in.collective_rad + pitch_ref_rad_ + theta_e;
        hd[i + 1] = (m_theta - If * om2 * std::sin(theta_total) * std::cos(theta_total) - spring_theta) / If;
      }
    }
  }

  // Coefficients of a rotor in vacuum (no density) are zero, not 0/0.
  const double rho_a_vt2 =
      std::max(in.density_kgpm3, 1e-12) * params_.disc_area_m2() * tip_speed * tip_speed;
  out.force_hub_n = force;
  out.moment_hub_nm = moment;
  out.thrust_n = thrust;
  // Torque the shaft must supply = -(aerodynamic moment about the spin vector).
  out.torque_nm = -moment.dot(-s * z_hub);
  out.power_w = out.torque_nm * omega;
  out.ct = thrust / rho_a_vt2;
  out.tip_loss_area_fraction = area_fraction;
  out.loads = {out.ct / area_fraction, c1x / (rho_a_vt2 * R * area_fraction),
               c1y / (rho_a_vt2 * R * area_fraction)};
  out.cq = out.torque_nm / (rho_a_vt2 * R);
  out.cp = out.cq;  // CP = P / (rho A (Omega R)^3) = CQ

  const double mu_ip = std::hypot(u_air.x(), u_air.y());
  InflowFlow flow;
  flow.mu = mu_ip / tip_speed;
  flow.mu_z = u_air.z() / tip_speed;
  if (mu_ip > 1e-9) {
    flow.wind_x = u_air.x() / mu_ip;
    flow.wind_y = u_air.y() / mu_ip;
  }
  out.flow = flow;
  out.mu = flow.mu;
  out.lambda = flow.mu_z + st.inflow.l0;

  if (xdot != nullptr) {
    // The inflow's time is the rotor's azimuth, which runs either way round: |Omega|, and
    // no slower than the minimum tip speed's.
    const double rate = std::abs(omega) * R >= kMinTipSpeed_mps ? std::abs(omega) : kMinTipSpeed_mps / R;
    InflowState d;
    if (annular) {
      AnnulusLoads loads[kMaxElements];
      for (int j = 0; j < n_ann; ++j) {
        const auto ju = static_cast<std::size_t>(j);
        loads[j] = {ann_thrust[j] / (rho_a_vt2 * annulus_area_[ju]),
                    ann_torque[j] / (rho_a_vt2 * R * annulus_area_[ju]),
                    params_.tip_loss == TipLossModel::kPrandtl ? ann_tip[j] / b : 1.0};
      }
      const auto nu = static_cast<std::size_t>(n_ann);
      double* dlambda = xdot + annulus_offset();
      double* dswirl = xdot + swirl_offset();
      AnnularInflow::derivative_tau(st.inflow, std::span<const double>(lambda_ann, nu),
                                    std::span<const double>(swirl_ann, nu), annulus_weight_, annulus_x_, flow,
                                    out.loads, std::span<const AnnulusLoads>(loads, nu),
                                    std::span<double>(dlambda, nu), std::span<double>(dswirl, nu), d);
      for (int j = 0; j < 2 * n_ann; ++j) dlambda[j] *= rate;
    } else {
      d = PittPetersInflow::derivative_tau(st.inflow, flow, out.loads);
    }
    xdot[0] = omega;
    xdot[1] = rate * d.l0;
    xdot[2] = rate * d.lx;
    xdot[3] = rate * d.ly;
  }
}

}  // namespace evtol
